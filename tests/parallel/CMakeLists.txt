set(CLOGLB_TEST_LIBS cloglb_parallel)
cloglb_test(test_decomposition unit test_decomposition.cpp)

# Tests of distributed runs: each binary runs under mpirun on 1 to 4 ranks and compares with the
# one-rank run itself. Open MPI's flags and variables let CI (root, 2 cores) start more ranks than
# cores, and keep its shared-memory transport off the cross-process copy a container may forbid.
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
                           ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none"
                           PROCESSORS 2 TIMEOUT 300)
    endforeach()
  endfunction()
  set(CLOGLB_TEST_LIBS cloglb_lbm)
  cloglb_mpi_test(fluid unit test_mpi_fluid.cpp)
endif()

# `cloglb run` on ranks against one rank (run_on_ranks.py): run.h5, checkpoint.h5, the particle
# files and the last VTK frame through ParaView's reader, bit for bit; and restarts on another
# rank count. Budget: the whole MPI set (these, mpi.fluid and mpi.app) within 5 minutes of CI's
# 2 cores; each test takes both (PROCESSORS 2), so they run one after another.
if(CLOGLB_HAVE_MPI)
  string(REPLACE ";" " " mpi_flags "${CLOGLB_MPIEXEC_FLAGS}")
  set(channel_sets --set run.end_time=20us --set output.vtk_interval=10us
                   --set output.checkpoint_interval=10us --set run.diagnostics_every=20)
  # 150 steps, frames and checkpoints every 80, diagnostics every 20
  set(device_sets --set run.end_time=40us --set output.vtk_interval=21.3us
                  --set output.checkpoint_interval=21.3us --set run.diagnostics_every=20)
  function(cloglb_run_on_ranks name np case)
    add_test(NAME mpi.run.${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_on_ranks.py
                     $<TARGET_FILE:cloglb> ${MPIEXEC_EXECUTABLE} "${mpi_flags}"
                     ${CMAKE_CURRENT_BINARY_DIR}/run-${name} ${np} ${PROJECT_SOURCE_DIR}/cases/${case}
                     ${ARGN})
    set_tests_properties(mpi.run.${name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "all passed"
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none"
                         PROCESSORS 2 TIMEOUT 300)
  endfunction()
  foreach(np 1 2 3 4)
    cloglb_run_on_ranks(channel.np${np} ${np} channel-demo.toml ${channel_sets})
  endforeach()
  foreach(np 2 3 4)
    cloglb_run_on_ranks(device.np${np} ${np} connected-flow.toml ${device_sets})
  endforeach()
  # blocks the case names: across the channel's width and depth, not along its flow
  cloglb_run_on_ranks(channel.blocks_2x1x2 4 channel-demo.toml --ranks-set domain.blocks=[2,1,2]
                      ${channel_sets})
  cloglb_run_on_ranks(channel.restart_2_on_3 2 channel-demo.toml --restart-on 3 --half 10us
                      ${channel_sets})
  # half-way at step 80, a frame and diagnostics step, so the two parts hold the one run's rows
  cloglb_run_on_ranks(device.restart_3_on_2 3 connected-flow.toml --restart-on 2 --half 21.3us
                      ${device_sets})
  # Resolved particles. The fouling demo for 0.2 ms (576 steps, its first five particles fed in);
  # a sphere settling across the cuts of the blocks (ten Cate's E2 scene); two spheres
  # that settle into contact with their centres, control volumes and gap on the cuts; a restart
  # of the fouling demo from 2 ranks on 3 with its particles; the DEM alone (every rank runs it).
  # (half-way at step 288, a diagnostics step, so the two parts hold the one run's rows)
  set(fouling_sets --set run.end_time=0.2ms --set output.vtk_interval=0.1ms
                   --set output.checkpoint_interval=0.1ms --set run.diagnostics_every=96)
  foreach(np 1 2 3 4)
    cloglb_run_on_ranks(fouling.np${np} ${np} connected-demo.toml ${fouling_sets})
  endforeach()
  cloglb_run_on_ranks(fouling.restart_2_on_3 2 connected-demo.toml --restart-on 3 --half 0.1ms
                      ${fouling_sets})
  # hybrid: 2 ranks of 2 threads against 1 rank of 2 threads
  cloglb_run_on_ranks(fouling.np2_threads2 2 connected-demo.toml --threads 2 ${fouling_sets})
  set(settling_sets --set run.end_time=0.4s --set output.checkpoint_interval=0.2s
                    --set output.vtk_interval=0.2s)
  foreach(np 2 3 4)
    cloglb_run_on_ranks(settling.np${np} ${np} settling-demo.toml ${settling_sets})
  endforeach()
  set(collision ../tests/parallel/cases/coupled-collision.toml --require contacts)
  cloglb_run_on_ranks(collision.np2 2 ${collision} --ranks-set domain.blocks=[2,1,1])
  cloglb_run_on_ranks(collision.np3 3 ${collision} --ranks-set domain.blocks=[3,1,1])
  cloglb_run_on_ranks(collision.np4 4 ${collision} --ranks-set domain.blocks=[2,2,1])
  # the same collision across the periodic x and y faces, split there: the stencils that wrap must
  # take the same (listed) form on every rank's box as on the whole grid
  set(across_faces [=[particles.positions=[["0.3 um", "14.8 um", "2.52 um"], ["0.4 um", "14.7 um", "7.9 um"]]]=])
  cloglb_run_on_ranks(collision_periodic.np2 2 ${collision} --set ${across_faces}
                      --ranks-set domain.blocks=[2,1,1])
  cloglb_run_on_ranks(collision_periodic.np4 4 ${collision} --set ${across_faces}
                      --ranks-set domain.blocks=[2,2,1])
  # the other forcing schemes: fixed multi-direct sweeps, and Peskin's 4-point kernel (whose
  # ghosts reach a cell further) across the periodic faces
  cloglb_run_on_ranks(collision.sweeps_np3 3 ${collision} --set coupling.forcing_iterations=3
                      --ranks-set domain.blocks=[3,1,1])
  cloglb_run_on_ranks(collision_periodic.peskin_np4 4 ${collision} --set ${across_faces}
                      --set coupling.kernel="peskin4" --set coupling.retraction=0.5
                      --ranks-set domain.blocks=[2,2,1])
  foreach(np 2 3 4)
    cloglb_run_on_ranks(dem_gas.np${np} ${np} dem-collisions.toml --set run.diagnostics_every=100
                        --require contacts)
  endforeach()
  # Unresolved particles (every rank runs the coupling over the domain's cells). The straight
  # compare device for 2.4 ms (2304 steps: the feed, its first contacts), cut along the flow and
  # across it; the connected one in four blocks; the sedimentation demo, whose particles are in
  # the fluid from the start (its rescaling to the void fraction), cut through them; and two
  # spheres that settle into contact on the corner of the periodic faces, split on both.
  set(unresolved_sets --set run.end_time=2.4ms --set output.vtk_interval=1.2ms
                      --set output.checkpoint_interval=1.2ms --set run.diagnostics_every=64
                      --require contacts)
  foreach(np 2 3 4)
    cloglb_run_on_ranks(unresolved_straight.np${np} ${np} compare/straight-unresolved.toml
                        ${unresolved_sets})
  endforeach()
  cloglb_run_on_ranks(unresolved_straight.blocks_2x1x1 2 compare/straight-unresolved.toml
                      --ranks-set domain.blocks=[2,1,1] ${unresolved_sets})
  cloglb_run_on_ranks(unresolved_connected.blocks_2x2x1 4 compare/connected-unresolved.toml
                      --ranks-set domain.blocks=[2,2,1] ${unresolved_sets})
  cloglb_run_on_ranks(unresolved_sedimentation.np2 2 sedimentation-unresolved-demo.toml
                      --set run.end_time=1ms --set output.vtk_interval=0.5ms
                      --set output.checkpoint_interval=0.5ms --ranks-set domain.blocks=[2,1,1])
  # restarts on another rank count, to the bit: the straight device from 2 ranks on 3, half-way
  # at step 768, just after the feed brought a particle (its fluid is displaced in the next step,
  # after the checkpoint); the sedimentation demo from 2 on 3, cut through its particles
  cloglb_run_on_ranks(unresolved_straight.restart_2_on_3 2 compare/straight-unresolved.toml
                      --restart-on 3 --half 0.8ms --set run.end_time=1.6ms
                      --set output.vtk_interval=0.8ms --set output.checkpoint_interval=0.8ms
                      --set run.diagnostics_every=64)
  cloglb_run_on_ranks(unresolved_sedimentation.restart_2_on_3 2 sedimentation-unresolved-demo.toml
                      --restart-on 3 --half 0.5ms --set run.end_time=1ms
                      --set output.vtk_interval=0.5ms --set output.checkpoint_interval=0.5ms
                      --set run.diagnostics_every=10 --ranks-set domain.blocks=[2,1,1])
  # the study-scale connected device (91,000 cells of 2 um) for 0.3 ms, its first particles fed
  cloglb_run_on_ranks(unresolved_full_connected.np2 2 compare/full/connected-unresolved.toml
                      --set run.end_time=0.3ms --set output.vtk_interval=0.15ms
                      --set output.checkpoint_interval=0.15ms --set run.diagnostics_every=625
                      --require particles)
  cloglb_run_on_ranks(unresolved_periodic.np4 4 ../tests/parallel/cases/unresolved-periodic.toml
                      --require contacts --ranks-set domain.blocks=[2,2,1])
endif()

# What runs on one rank only says so, with its exit code (core/error.hpp: 2, a usage error).
if(CLOGLB_HAVE_MPI)
  function(cloglb_mpi_expect name code regex)
    add_test(NAME mpi.app.${name}
             COMMAND ${CMAKE_COMMAND}
                     "-DCMD=${MPIEXEC_EXECUTABLE};${CLOGLB_MPIEXEC_FLAGS};${MPIEXEC_NUMPROC_FLAG};2;$<TARGET_FILE:cloglb>;${ARGN}"
                     -DCODE=${code} "-DMATCH=${regex}" -P ${PROJECT_SOURCE_DIR}/tests/app/expect_exit.cmake)
    set_tests_properties(mpi.app.${name} PROPERTIES LABELS unit
                         ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none"
                         PROCESSORS 2)
  endfunction()
  cloglb_mpi_expect(blocks_not_the_rank_count 3 "domain.blocks: blocks 3 x 1 x 1 make 3 blocks for 2 ranks; their product must equal the rank count"
                    run ${PROJECT_SOURCE_DIR}/cases/channel-demo.toml --set domain.blocks=[3,1,1]
                    --set run.end_time=1us --out ${CMAKE_CURRENT_BINARY_DIR}/out-blocks)
  cloglb_mpi_expect(check_on_two_ranks 2 "only `cloglb run` runs on several ranks"
                    check ${PROJECT_SOURCE_DIR}/cases/connected-flow.toml)
endif()
