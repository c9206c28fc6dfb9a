# The commands a run follows: the hub angles of a tip path (its inverse kinematics), joint-space
# moves, sampled arrays, and any of them shaped, part by part, with shapers designed along the
# command's closed-loop modes.
flexarm_add_concern(command SOURCES commands.cpp shaped_command.cpp mode_schedule.cpp
                    DEPENDS flexarm_trajectory flexarm_shaping flexarm_modal flexarm_control)
