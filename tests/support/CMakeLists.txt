# Scenes and helpers shared by the tests and the validation programs (a short ctest check and the
# full study run the same scene): included as "support/<name>.hpp".
add_library(cloglb_test_support INTERFACE)
target_include_directories(cloglb_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cloglb_test_support INTERFACE cloglb_coupling)
