# The arm model: parameters, validation, clamped-free modes and modal integrals.
flexarm_add_concern(model SOURCES beam_modes.cpp model.cpp DEPENDS flexarm_common)
