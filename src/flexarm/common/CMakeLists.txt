# What every concern may use: the error types, enum names, number formatting, capped file reading,
# Gauss–Legendre quadrature, a parallel for.
flexarm_add_concern(common SOURCES quadrature.cpp parallel_for.cpp format.cpp read_file.cpp DEPENDS Threads::Threads)
