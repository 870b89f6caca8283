# Tests of whole runs through app::Simulation (cases, devices, outputs, restart).
set(CLOGLB_TEST_LIBS cloglb_app)
cloglb_test(test_straight_duct validation test_straight_duct.cpp)
cloglb_test(test_restart validation test_restart.cpp)
target_compile_definitions(test_straight_duct PRIVATE CLOGLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_restart PRIVATE CLOGLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cloglb_test(test_switches unit test_switches.cpp)
target_compile_definitions(test_switches PRIVATE CLOGLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
