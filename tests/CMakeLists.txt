include(GoogleTest)
# One test executable per concern (tests/<concern> mirrors src/flexarm/<concern>), so that each
# links only what it tests and CTest sees every test by name.
function(flexarm_add_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(flexarm_${name}_tests ${ARG_SOURCES})
  target_link_libraries(flexarm_${name}_tests PRIVATE ${ARG_DEPENDS} flexarm_warnings
                        GTest::gtest_main)
  target_include_directories(flexarm_${name}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(flexarm_${name}_tests PRIVATE
    FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXARM_BINARY="$<TARGET_FILE:flexarm>")
  gtest_discover_tests(flexarm_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# The paper's equations written literally (tests/support/literal_denoc.hpp): the independent
# formulation the recursive dynamics are checked against, and the benchmarks' reference.
add_library(flexarm_literal_denoc STATIC support/literal_denoc.cpp)
target_link_libraries(flexarm_literal_denoc PUBLIC flexarm_model PRIVATE flexarm_warnings)

# Counting replacements of the global allocation functions (tests/support/counting_allocator.hpp),
# for the executables that check that code allocates nothing: an object library, so that its
# replacements are always linked in.
add_library(flexarm_counting_allocator OBJECT support/counting_allocator.cpp)
target_link_libraries(flexarm_counting_allocator PRIVATE flexarm_warnings)
target_include_directories(flexarm_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR}/tests)

# The exact frequencies of the held arm as a frame of Euler–Bernoulli members
# (tests/support/exact_frame.hpp): the reference of flexarm's held-arm frequencies.
add_library(flexarm_exact_frame STATIC support/exact_frame.cpp)
target_link_libraries(flexarm_exact_frame PUBLIC flexarm_model PRIVATE flexarm_warnings)
target_include_directories(flexarm_exact_frame PUBLIC ${PROJECT_SOURCE_DIR}/tests)

foreach(concern common model dynamics outputs modal shaping trajectory control command simulate io pipeline calibration optimize
                sweep studies cli)
  add_subdirectory(${concern})
endforeach()
