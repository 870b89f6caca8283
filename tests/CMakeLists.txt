include(GoogleTest)

# cloglb_test(<name> <label> <sources...>): one gtest binary, registered with ctest under a label
# ("unit": seconds; "validation": coarse but real physics, minutes).
function(cloglb_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${CLOGLB_TEST_LIBS} cloglb_test_support GTest::gtest_main
                        cloglb_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(parallel)
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(analysis)
add_subdirectory(stability)
add_subdirectory(kernels)
add_subdirectory(coupling)
add_subdirectory(diagnostics)
add_subdirectory(io)
add_subdirectory(lbm)
add_subdirectory(app)
add_subdirectory(sim)
add_subdirectory(bench)
