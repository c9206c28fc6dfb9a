# Tests of the command concern.
flexarm_add_tests(command SOURCES command_test.cpp DEPENDS flexarm_command)
