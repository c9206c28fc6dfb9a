# Tests of the dynamics concern.
flexarm_add_tests(dynamics SOURCES dynamics_test.cpp literal_denoc_test.cpp
                  DEPENDS flexarm_dynamics flexarm_literal_denoc)
target_include_directories(flexarm_dynamics_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The allocation test replaces the global operator new and delete, which affects every test in its
# executable: it has one of its own.
flexarm_add_tests(dynamics_allocation SOURCES no_allocation_test.cpp DEPENDS flexarm_dynamics
                  flexarm_counting_allocator)
