set(CLOGLB_TEST_LIBS cloglb_parallel)
cloglb_test(test_decomposition unit test_decomposition.cpp)

# Tests of distributed runs: each binary runs under mpirun on 1 to 4 ranks and compares with the
# one-rank run itself. Open MPI's flags and variables let CI (root, 2 cores) start more ranks than
# cores.
if(CLOGLB_HAVE_MPI)
  set(CLOGLB_MPIEXEC_FLAGS "--oversubscribe;--bind-to;none" CACHE STRING "mpirun flags of the tests")
  function(cloglb_mpi_test name label)
    add_executable(test_mpi_${name} ${ARGN} mpi_test_main.cpp)
    target_link_libraries(test_mpi_${name} PRIVATE ${CLOGLB_TEST_LIBS} GTest::gtest cloglb_warnings)
    foreach(np 1 2 3 4)
      add_test(NAME mpi.${name}.np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${CLOGLB_MPIEXEC_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${np}
                       $<TARGET_FILE:test_mpi_${name}>)
      set_tests_properties(mpi.${name}.np${np} PROPERTIES LABELS ${label}
                           ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                           PROCESSORS 2 TIMEOUT 300)
    endforeach()
  endfunction()
  set(CLOGLB_TEST_LIBS cloglb_lbm)
  cloglb_mpi_test(fluid unit test_mpi_fluid.cpp)
endif()
