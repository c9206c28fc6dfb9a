# What every concern may use: the error types, Gauss–Legendre quadrature, a parallel for.
flexarm_add_concern(common SOURCES quadrature.cpp parallel_for.cpp DEPENDS Threads::Threads)
