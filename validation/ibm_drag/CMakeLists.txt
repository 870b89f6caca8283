# Study programs (not tests): built with the project, run by hand, results committed beside them.
add_executable(drag_study drag_study.cpp)
target_link_libraries(drag_study PRIVATE cloglb_coupling cloglb_warnings)
target_link_libraries(drag_study PRIVATE cloglb_test_support)
add_executable(calibrate_retraction calibrate_retraction.cpp)
target_link_libraries(calibrate_retraction PRIVATE cloglb_coupling cloglb_warnings cloglb_test_support)
