# Fluid-particle coupling: depends on lbm and dem, never the other way round (docs/style.md rule 5).
add_library(cloglb_coupling STATIC coupling.cpp lubrication.cpp markers.cpp marker_ranks.cpp immersed_spheres.cpp internal_fluid.cpp substep_drag.cpp resolved_coupling.cpp drag_correlations.cpp unresolved_coupling.cpp domain_cells.cpp)
target_include_directories(cloglb_coupling PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_coupling PUBLIC cloglb_lbm cloglb_dem Eigen3::Eigen PRIVATE cloglb_warnings)
# The control volume's corner distances are computed once per grid node and shared by the eight
# cells around it; built without contraction, so that each distance has the same bits wherever
# the compiler inlines its evaluation.
set_source_files_properties(internal_fluid.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
