# Hot loops as plain functions over plain arrays: no I/O, no allocation (docs/style.md rule 1).
add_library(cloglb_kernels STATIC stream_collide.cpp stream_collide_trt.cpp sweep_probes.cpp boundary_links.cpp triad.cpp ibm.cpp marker_forcing.cpp moments.cpp halo.cpp void_fraction.cpp drag_exchange.cpp)
target_include_directories(cloglb_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cloglb_kernels PUBLIC cloglb_core OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)
target_compile_options(cloglb_kernels PRIVATE -O3 -fno-math-errno)

# The DEM pair loop, over the contact laws, and the implicit resistance solve (src/dem's cloglb_dem_laws); compiled like the rest of
# the DEM (no -fno-math-errno), so that moving the loop here changed no result.
add_library(cloglb_dem_kernels STATIC dem_pairs.cpp resistance_solve.cpp)
target_include_directories(cloglb_dem_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cloglb_dem_kernels PUBLIC cloglb_dem_laws OpenMP::OpenMP_CXX PRIVATE cloglb_warnings)

# The vector TRT sweep reproduces its lane-by-lane reference bit for bit. That needs each
# multiply and add rounded as written: with contraction the compiler fuses some products into FMAs
# and not others, differently in the two codes (and between compilers and -march targets).
set_source_files_properties(stream_collide.cpp stream_collide_trt.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
