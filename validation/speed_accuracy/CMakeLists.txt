# Study program (not a test): run by validation/speed_accuracy/run.py, results committed beside it.
add_executable(rungs rungs.cpp)
target_include_directories(rungs PRIVATE ${PROJECT_SOURCE_DIR}/validation
                                         ${PROJECT_SOURCE_DIR}/tests/dem)
target_link_libraries(rungs PRIVATE cloglb_coupling cloglb_warnings)
