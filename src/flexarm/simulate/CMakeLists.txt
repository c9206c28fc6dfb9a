# Time integration of the closed loop (SUNDIALS CVODE).
flexarm_add_concern(simulate SOURCES simulator.cpp newton_jacobian.cpp sundials_operations.cpp
                    DEPENDS flexarm_control
                    PRIVATE_DEPENDS SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense)
