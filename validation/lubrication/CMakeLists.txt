# Study program (not a test): built with the project, run by hand, results committed beside it.
add_executable(calibrate_cutoff calibrate_cutoff.cpp)
target_link_libraries(calibrate_cutoff PRIVATE cloglb_coupling cloglb_warnings cloglb_test_support)
add_executable(slip_length_scan slip_length_scan.cpp)
target_link_libraries(slip_length_scan PRIVATE cloglb_coupling cloglb_warnings cloglb_test_support)
add_executable(calibrate_tangential calibrate_tangential.cpp)
target_link_libraries(calibrate_tangential PRIVATE cloglb_coupling cloglb_warnings cloglb_test_support)
target_compile_definitions(calibrate_tangential PRIVATE
  CLOGLB_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/validation/reference")
