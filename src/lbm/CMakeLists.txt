add_library(cloglb_lbm STATIC collision.cpp fluid.cpp halo.cpp block_state.cpp diagnostics.cpp)
target_include_directories(cloglb_lbm PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cloglb_lbm PUBLIC cloglb_kernels cloglb_core cloglb_parallel PRIVATE cloglb_warnings)
# PUBLIC: every translation unit that includes fluid.hpp must see the same default
if(CLOGLB_DEFAULT_PRECISION STREQUAL "single")
  target_compile_definitions(cloglb_lbm PUBLIC CLOGLB_DEFAULT_SINGLE=1)
endif()
