# Benchmarks: built with the tests, run by hand, never registered with ctest.
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE cloglb_lbm benchmark::benchmark cloglb_warnings)
