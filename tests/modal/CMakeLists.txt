# Tests of the modal concern.
flexarm_add_tests(modal SOURCES modal_test.cpp beyond_paper_test.cpp exact_frame_test.cpp
                  modal_damping_test.cpp
                  held_arm_exact_test.cpp DEPENDS flexarm_modal flexarm_io flexarm_exact_frame)
