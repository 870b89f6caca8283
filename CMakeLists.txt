cmake_minimum_required(VERSION 3.21)
project(cloglb VERSION 0.1.0 LANGUAGES C CXX)

# cloglb: resolved-particle colloidal fouling (D3Q19 LBM + IBM + DEM).
# Module layout and dependency direction: ../shared/DESIGN.md section 2.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CLOGLB_NATIVE "Tune for the building machine's CPU (-march=native)" ON)
option(CLOGLB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CLOGLB_BUILD_TESTS "Build the test suite" ON)

add_library(cloglb_warnings INTERFACE)
target_compile_options(cloglb_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CLOGLB_NATIVE AND NOT CLOGLB_SANITIZE)
  target_compile_options(cloglb_warnings INTERFACE -march=native)
endif()
if(CLOGLB_SANITIZE)
  target_compile_options(cloglb_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(cloglb_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_subdirectory(kernels)
add_subdirectory(src/core)
add_subdirectory(src/geometry)
add_subdirectory(src/lbm)
add_subdirectory(src/dem)
add_subdirectory(src/coupling)
add_subdirectory(src/io)
add_subdirectory(src/app)

if(CLOGLB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
