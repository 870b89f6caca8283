# Study program (not a test): run by validation/wet_collision/run.py, results committed beside it.
add_executable(wet_collision_study wet_collision_study.cpp)
target_link_libraries(wet_collision_study PRIVATE cloglb_test_support)
target_link_libraries(wet_collision_study PRIVATE cloglb_coupling cloglb_warnings)
