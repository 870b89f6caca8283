# Ranks of a distributed run (MPI when the build found it) and the decomposition of the grid.
add_library(cloglb_parallel STATIC comm.cpp decomposition.cpp block_map.cpp)
target_include_directories(cloglb_parallel PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_parallel PUBLIC cloglb_core PRIVATE cloglb_warnings)
if(CLOGLB_HAVE_MPI)
  target_link_libraries(cloglb_parallel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(cloglb_parallel PRIVATE CLOGLB_HAVE_MPI=1)
endif()
