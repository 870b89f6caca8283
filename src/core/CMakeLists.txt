add_library(cloglb_core STATIC quantity.cpp units.cpp exact_sum.cpp)
target_include_directories(cloglb_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_core PRIVATE cloglb_warnings)
