add_library(cloglb_geometry STATIC primitives.cpp devices.cpp voxelize.cpp)
target_include_directories(cloglb_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_geometry PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)
