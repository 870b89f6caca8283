set(CLOGLB_TEST_LIBS cloglb_coupling)
cloglb_test(test_markers unit test_markers.cpp)
