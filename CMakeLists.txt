# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(mpsfsi VERSION 0.1.0 LANGUAGES CXX C
        DESCRIPTION "Moving Particle Semi-implicit fluid-structure interaction engine")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MPSFSI_BUILD_TESTS "Build the unit and validation tests" ON)
option(MPSFSI_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(MPSFSI_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MPSFSI_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only; see tools/fuzz.sh)" OFF)
# Precompiled Eigen / standard-library (and, for the tests, GoogleTest) headers per target: they
# make a cold build cheaper (the asan preset, run by CI); off elsewhere, where ccache does the job
# (ccache does not cache compilations that use a precompiled header without extra settings).
option(MPSFSI_PRECOMPILED_HEADERS "Precompile the common third-party headers of each target" OFF)
function(mpsfsi_precompile target)
  if(MPSFSI_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Dense> <algorithm> <cmath> <string> <vector> ${ARGN})
  endif()
endfunction()

include(GNUInstallDirs)

# ---- dependencies (all Debian packages, see tools/install-deps.sh) -------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nanoflann REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
# hypre (BoomerAMG PPE preconditioner, libhypre-dev): Debian ships neither a CMake config nor a
# pkg-config file, so find the header and library directly. Debian's hypre is built with MPI.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)

# ---- warnings -------------------------------------------------------------------------------------
add_library(mpsfsi_warnings INTERFACE)
target_compile_options(mpsfsi_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough>
  $<$<AND:$<BOOL:${MPSFSI_WARNINGS_AS_ERRORS}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)

# ---- libraries: dependencies point one way, core <- physics <- io/scene <- app ----------------------
# Each layer is its own target, so a physics file cannot even include HDF5, VTK or toml++.
function(mpsfsi_layer name)
  cmake_parse_arguments(L "" "" "DIRS;DEPS" ${ARGN})
  set(srcs)
  foreach(d IN LISTS L_DIRS)
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  if(NOT srcs)
    set(srcs ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mpsfsi>)
  target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE $<BUILD_INTERFACE:mpsfsi_warnings>)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  mpsfsi_precompile(${name})
endfunction()

mpsfsi_layer(mpsfsi_core DIRS core DEPS Eigen3::Eigen OpenMP::OpenMP_CXX nanoflann::nanoflann)
mpsfsi_layer(mpsfsi_physics DIRS fluid solid interface DEPS mpsfsi_core)
# hypre and MPI stay private: only src/fluid/ppe_amg_preconditioner.cpp includes them. The static
# library's export still lists them as link-only dependencies (mpsfsiConfig.cmake finds MPI).
target_include_directories(mpsfsi_physics SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(mpsfsi_physics PRIVATE ${HYPRE_LIBRARY} MPI::MPI_C)
target_compile_definitions(mpsfsi_physics PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
mpsfsi_layer(mpsfsi_io DIRS io DEPS mpsfsi_physics)
target_link_libraries(mpsfsi_io PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES}
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(mpsfsi_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(mpsfsi_io PRIVATE ${HDF5_DEFINITIONS})
mpsfsi_layer(mpsfsi_scene DIRS scene DEPS mpsfsi_physics)
target_link_libraries(mpsfsi_scene PRIVATE tomlplusplus::tomlplusplus)
mpsfsi_layer(mpsfsi_run DIRS run DEPS mpsfsi_io mpsfsi_scene)

add_library(mpsfsi INTERFACE)
target_link_libraries(mpsfsi INTERFACE mpsfsi_run mpsfsi_io mpsfsi_scene mpsfsi_physics mpsfsi_core)
add_library(mpsfsi::mpsfsi ALIAS mpsfsi)

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/mpsfsi_version.hpp @ONLY)
target_include_directories(mpsfsi_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# ---- executable ----------------------------------------------------------------------------------
add_executable(mpsfsi_app ${PROJECT_SOURCE_DIR}/src/app/main.cpp)
set_target_properties(mpsfsi_app PROPERTIES OUTPUT_NAME mpsfsi)
target_link_libraries(mpsfsi_app PRIVATE mpsfsi::mpsfsi CLI11::CLI11 mpsfsi_warnings)
mpsfsi_precompile(mpsfsi_app)

# ---- tests and benchmarks ------------------------------------------------------------------------
if(MPSFSI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MPSFSI_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(MPSFSI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# ---- install + package config so that find_package(mpsfsi) works ---------------------------------
install(TARGETS mpsfsi_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mpsfsi mpsfsi_run mpsfsi_io mpsfsi_scene mpsfsi_physics mpsfsi_core
        EXPORT mpsfsiTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mpsfsi FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/mpsfsi_version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mpsfsi)
install(EXPORT mpsfsiTargets NAMESPACE mpsfsi:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpsfsi)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mpsfsiConfig.cmake.in ${PROJECT_BINARY_DIR}/mpsfsiConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpsfsi)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mpsfsiConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mpsfsiConfig.cmake ${PROJECT_BINARY_DIR}/mpsfsiConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mpsfsi)
