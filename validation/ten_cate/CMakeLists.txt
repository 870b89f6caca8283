# Study program (not a test): run by validation/ten_cate/run.py, results committed beside it.
add_executable(ten_cate_study ten_cate_study.cpp)
target_link_libraries(ten_cate_study PRIVATE cloglb_test_support)
target_link_libraries(ten_cate_study PRIVATE cloglb_coupling cloglb_warnings)
