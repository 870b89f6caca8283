set(CLOGLB_TEST_LIBS cloglb_geometry)
cloglb_test(test_primitives unit test_primitives.cpp)
