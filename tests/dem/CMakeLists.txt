set(CLOGLB_TEST_LIBS cloglb_dem)
cloglb_test(test_dlvo unit test_dlvo.cpp)
cloglb_test(test_contact unit test_contact.cpp)
cloglb_test(test_dem_system validation test_dem_system.cpp)
