set(CLOGLB_TEST_LIBS cloglb_kernels)
cloglb_test(test_ibm unit test_ibm.cpp)
set(CLOGLB_TEST_LIBS cloglb_dem_kernels)
cloglb_test(test_dem_pairs unit test_dem_pairs.cpp)
