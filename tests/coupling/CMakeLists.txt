set(CLOGLB_TEST_LIBS cloglb_coupling)
cloglb_test(test_markers unit test_markers.cpp)
cloglb_test(test_sphere_drag validation test_sphere_drag.cpp)
