cmake_minimum_required(VERSION 3.25)
project(optiwb VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(OWB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OWB_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OWB_BROWSER_TESTS "Build the replay page's headless-browser test (label browser)" ON)
option(OWB_WERROR "Treat warnings as errors" OFF)
# For benchmarks only: -march=native changes rounding (FMA contraction, Eigen's AVX packets), so
# plans may differ in the last bits from the baseline x86-64 build that the tests pin; measured on
# 2026-12-23, 4 of 328 tests fail there (a bit-for-bit kernel test, an IK branch count at huge
# coordinates, two Ipopt restart paths).
option(OWB_NATIVE "Tune for this machine (-march=native; benchmarks only)" OFF)
option(OWB_CCACHE "Compile through ccache when it is installed" ON)

# ccache only shortens rebuilds (several build trees of one checkout share its objects); the build
# never needs it.
if(OWB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(OWB_CCACHE_PROGRAM ccache)
  if(OWB_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${OWB_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${OWB_CCACHE_PROGRAM})
  endif()
endif()

# The paths every part of the build agrees on: the shared/ folder beside the checkout (spec,
# robot meshes) is only read by tests; the planner itself never needs it.
set(OWB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (tests only)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fcl REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(owb_warnings INTERFACE)
target_compile_options(owb_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wimplicit-fallthrough
  $<$<BOOL:${OWB_WERROR}>:-Werror>)
if(OWB_NATIVE)
  add_compile_options(-march=native)
  # With AVX-512, GCC 12 warns -Wmaybe-uninitialized inside its own intrinsics headers as Eigen
  # inlines them (a false positive), which -Werror would turn into a failed build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(owb_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(tools)

if(OWB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OWB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
