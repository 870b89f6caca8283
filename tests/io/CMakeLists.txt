set(CLOGLB_TEST_LIBS cloglb_io)
cloglb_test(test_case unit test_case.cpp)
cloglb_test(test_positions_file unit test_positions_file.cpp)
cloglb_test(test_output_safety unit test_output_safety.cpp)

# The written files opened by real peers: ParaView (pvpython) for VTK, h5py for HDF5.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out-paraview)
  add_test(NAME outputs.run_connected_demo
           COMMAND cloglb run ${PROJECT_SOURCE_DIR}/cases/connected-flow.toml --out ${out})
  set_tests_properties(outputs.run_connected_demo PROPERTIES FIXTURES_SETUP paraview_outputs LABELS validation)
  add_test(NAME outputs.paraview_and_h5py
           COMMAND ${PVPYTHON} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py ${out} 4.5e-3)
  set_tests_properties(outputs.paraview_and_h5py PROPERTIES FIXTURES_REQUIRED paraview_outputs LABELS validation
                       PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
else()
  # registered anyway, failing: a build without the peer must not pass as if it had checked
  message(WARNING "pvpython not found: outputs.paraview_and_h5py will fail (install paraview)")
  add_test(NAME outputs.paraview_and_h5py
           COMMAND ${CMAKE_COMMAND} -E echo "pvpython not found at configure time: install paraview")
  set_tests_properties(outputs.paraview_and_h5py PROPERTIES LABELS validation
                       PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
endif()
