# Google Benchmark programs: build/<preset>/bench/flexarm_bench (see docs/performance.md).
add_executable(flexarm_bench control_bench.cpp dynamics_bench.cpp simulate_bench.cpp study2_bench.cpp
               calibration_bench.cpp optimize_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/literal_denoc.cpp)
target_include_directories(flexarm_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(flexarm_bench PRIVATE flexarm_pipeline flexarm_calibration flexarm_optimize benchmark::benchmark_main
                      flexarm_warnings)
# The study 2 benchmark reads scenarios/semicircle_flexible.yaml from the source tree.
target_compile_definitions(flexarm_bench PRIVATE FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
