# Google Benchmark programs (scripts/bench.sh runs them).
add_executable(bench_fe bench_fe.cpp bench_fe_surface.cpp bench_fe_rim.cpp)
target_link_libraries(bench_fe PRIVATE fe benchmark::benchmark benchmark::benchmark_main)
set_target_properties(bench_fe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# One coupling step of the default model's FE tyres, one step and subcycled.
add_executable(bench_fe_tyre bench_fe_tyre.cpp)
target_link_libraries(bench_fe_tyre PRIVATE model benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_fe_tyre PRIVATE CATAPULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_fe_tyre PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
