# The laws (contact, DLVO) and the box: what the pair kernel
# (kernels/dem_pairs.hpp) calls; the system (particles, neighbours, walls, integrator) above them.
add_library(cloglb_dem_laws STATIC dlvo.cpp contact_models.cpp)
target_include_directories(cloglb_dem_laws PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_dem_laws PUBLIC cloglb_core Eigen3::Eigen PRIVATE cloglb_warnings)

add_library(cloglb_dem STATIC particles.cpp neighbours.cpp dem_system.cpp dem_resistance.cpp dem_state.cpp
            inserter.cpp)
target_include_directories(cloglb_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_dem PUBLIC cloglb_dem_kernels cloglb_dem_laws cloglb_geometry cloglb_core OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)
# errno is never read: without it std::sqrt is one instruction and loops over the particle
# columns that take roots vectorise (a correctly rounded root either way, so no result changes).
set_source_files_properties(dem_system.cpp neighbours.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
