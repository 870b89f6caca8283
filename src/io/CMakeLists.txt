add_library(cloglb_io STATIC case_reader.cpp case.cpp case_particles.cpp case_coupling.cpp case_fouling.cpp output_files.cpp output_lock.cpp vtk_output.cpp hdf5_output.cpp)
target_include_directories(cloglb_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_io PUBLIC cloglb_lbm cloglb_dem cloglb_geometry cloglb_core tomlplusplus::tomlplusplus PRIVATE ${VTK_LIBRARIES} hdf5::hdf5 PRIVATE cloglb_warnings)
