# The command line: main, the subcommands and what they print.
add_library(cloglb_app STATIC check_report.cpp dlvo_command.cpp bench.cpp bench_coupling.cpp)
target_include_directories(cloglb_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_app PUBLIC cloglb_sim PRIVATE cloglb_warnings)

add_executable(cloglb main.cpp)
target_link_libraries(cloglb PRIVATE cloglb_app cloglb_warnings)
set_target_properties(cloglb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(cloglb_app PRIVATE CLOGLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
