# The command the controller follows: the hub-angle command of a tip path (its inverse
# kinematics), shaped as the scenario says.
flexarm_add_concern(command SOURCES command.cpp
                    DEPENDS flexarm_trajectory flexarm_shaping flexarm_modal flexarm_control)
