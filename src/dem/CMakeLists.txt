add_library(cloglb_dem STATIC dlvo.cpp pair_resistance.cpp contact_models.cpp particles.cpp neighbours.cpp dem_system.cpp dem_state.cpp inserter.cpp)
target_include_directories(cloglb_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_dem PUBLIC cloglb_geometry cloglb_core OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)
