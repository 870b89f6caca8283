add_library(cloglb_io STATIC case_reader.cpp case.cpp output_files.cpp)
target_include_directories(cloglb_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_io PUBLIC cloglb_lbm cloglb_core tomlplusplus::tomlplusplus PRIVATE cloglb_warnings)
