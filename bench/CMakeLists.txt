# Google Benchmark programs: build/<preset>/bench/flexarm_bench (see docs/performance.md).
add_library(flexarm_literal_denoc STATIC literal_denoc.cpp)
target_include_directories(flexarm_literal_denoc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexarm_literal_denoc PUBLIC flexarm_model PRIVATE flexarm_warnings)

add_executable(flexarm_bench dynamics_bench.cpp simulate_bench.cpp study2_bench.cpp format_bench.cpp)
target_link_libraries(flexarm_bench PRIVATE flexarm_literal_denoc flexarm_dynamics flexarm_simulate
                      flexarm_control flexarm_pipeline flexarm_io flexarm_reference
                      benchmark::benchmark_main flexarm_warnings)
# The study 2 benchmark reads scenarios/semicircle_flexible.yaml from the source tree.
target_compile_definitions(flexarm_bench PRIVATE FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
