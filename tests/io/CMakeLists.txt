set(CLOGLB_TEST_LIBS cloglb_io)
cloglb_test(test_case unit test_case.cpp)
