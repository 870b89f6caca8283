set(CLOGLB_TEST_LIBS cloglb_core)
cloglb_test(test_quantity unit test_quantity.cpp)
cloglb_test(test_units unit test_units.cpp)
cloglb_test(test_exact_sum unit test_exact_sum.cpp)
