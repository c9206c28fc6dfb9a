# Controllers (PD, PD with deflection feedback, state feedback and its LQR design) and the joint
# commands they follow.
flexarm_add_concern(control SOURCES controller.cpp lqr.cpp digital_controller.cpp
                    DEPENDS flexarm_dynamics flexarm_modal flexarm_outputs)
