set(CLOGLB_TEST_LIBS cloglb_kernels)
cloglb_test(test_ibm unit test_ibm.cpp)
