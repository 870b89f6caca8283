# The command line: main, the subcommands and what they print.
add_library(cloglb_app STATIC check_report.cpp stop_signals.cpp dlvo_command.cpp bench.cpp bench_coupling.cpp)
target_include_directories(cloglb_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_app PUBLIC cloglb_sim PRIVATE cloglb_warnings)

add_executable(cloglb main.cpp)
target_link_libraries(cloglb PRIVATE cloglb_app cloglb_warnings)
set_target_properties(cloglb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# the DLVO figure's script travels with the binary: beside it in the build tree, in
# share/cloglb when installed
configure_file(${PROJECT_SOURCE_DIR}/tools/plot_dlvo.py ${PROJECT_BINARY_DIR}/plot_dlvo.py COPYONLY)
find_package(CLI11 REQUIRED)
target_link_libraries(cloglb PRIVATE CLI11::CLI11)

include(GNUInstallDirs)
install(TARGETS cloglb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot_dlvo.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cloglb)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cloglb/cases)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
