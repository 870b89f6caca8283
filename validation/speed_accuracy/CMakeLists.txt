# Study program (not a test): run by validation/speed_accuracy/run.py, results committed beside it.
add_executable(rungs rungs.cpp)
target_link_libraries(rungs PRIVATE cloglb_test_support)
target_link_libraries(rungs PRIVATE cloglb_coupling cloglb_warnings)
