# Study programs (not tests): built with the project, run by hand, results committed beside them.
add_executable(drag_study drag_study.cpp)
target_link_libraries(drag_study PRIVATE cloglb_coupling cloglb_warnings)
target_link_libraries(drag_study PRIVATE cloglb_test_support)
