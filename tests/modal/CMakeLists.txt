# Tests of the modal concern.
flexarm_add_tests(modal SOURCES modal_test.cpp beyond_paper_test.cpp DEPENDS flexarm_modal)
