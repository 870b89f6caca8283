# Benchmarks: built with the tests, run by hand, never registered with ctest.
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE cloglb_lbm benchmark::benchmark cloglb_warnings)
add_executable(bench_drag_exchange bench_drag_exchange.cpp)
target_link_libraries(bench_drag_exchange PRIVATE cloglb_kernels cloglb_lbm benchmark::benchmark cloglb_warnings)
