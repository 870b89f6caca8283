add_library(cloglb_app STATIC case_checks.cpp particle_checks.cpp scene.cpp simulation.cpp dem_run.cpp dlvo_command.cpp bench.cpp bench_coupling.cpp particle_flow.cpp fouling_diagnostics.cpp memory_report.cpp cost_model.cpp)
target_include_directories(cloglb_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_app PUBLIC cloglb_io cloglb_lbm cloglb_dem cloglb_coupling cloglb_analysis PRIVATE cloglb_warnings)

add_executable(cloglb main.cpp)
target_link_libraries(cloglb PRIVATE cloglb_app cloglb_warnings)
set_target_properties(cloglb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(cloglb_app PRIVATE CLOGLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
