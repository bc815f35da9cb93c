# Google Benchmark programs (scripts/bench.sh runs them).
add_executable(bench_fe bench_fe.cpp bench_fe_surface.cpp bench_fe_rim.cpp)
target_link_libraries(bench_fe PRIVATE fe benchmark::benchmark benchmark::benchmark_main)
set_target_properties(bench_fe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
