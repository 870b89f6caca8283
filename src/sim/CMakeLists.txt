# The simulation layer: a case's Setup and its checks, scene assembly, the one time loop with its
# observers, the feed and drain, the fouling diagnostics, memory and cost estimates.
add_library(cloglb_sim STATIC setup.cpp checks.cpp particle_checks.cpp scene.cpp simulation.cpp
            outputs.cpp particle_flow.cpp fouling_diagnostics.cpp memory_report.cpp cost_model.cpp)
target_include_directories(cloglb_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_sim PUBLIC cloglb_io cloglb_lbm cloglb_dem cloglb_coupling
                      cloglb_analysis OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)
