# SPDX-License-Identifier: MIT
# libFuzzer target on the scene parser/validator (MPSFSI_BUILD_FUZZERS=ON, clang only; run it
# with tools/fuzz.sh). The whole tree is built with -fsanitize=fuzzer-no-link,address,undefined
# (set by tools/fuzz.sh in CMAKE_CXX_FLAGS); this target links the libFuzzer driver.
#
# The scene sources are compiled into the target together with toml++ in header-only mode, so
# that the TOML lexer and parser are instrumented too: Debian's libtomlplusplus.so is not, which
# would hide both its coverage from libFuzzer and its memory errors from AddressSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MPSFSI_BUILD_FUZZERS needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
endif()

file(GLOB fuzz_scene_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/scene/*.cpp)
get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
# The STL checks of shape = "stl" (check_closed_surface) are the one core source the parser calls.
add_executable(fuzz_scene_parser fuzz_scene_parser.cpp ${fuzz_scene_sources} ${PROJECT_SOURCE_DIR}/src/core/triangle_mesh.cpp)
# Only the scene layer (and that file): its physics includes are parameter headers, so no other library is built.
target_include_directories(fuzz_scene_parser PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
target_include_directories(fuzz_scene_parser SYSTEM PRIVATE ${toml_include})
target_compile_definitions(fuzz_scene_parser PRIVATE TOML_HEADER_ONLY=1)
target_link_libraries(fuzz_scene_parser PRIVATE Eigen3::Eigen nanoflann::nanoflann mpsfsi_warnings)
# Known defects of dependencies that the sanitizers must not stop on (each justified in the file).
target_compile_options(fuzz_scene_parser PRIVATE -fsanitize=fuzzer,address,undefined
  -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignorelist.txt)
target_link_options(fuzz_scene_parser PRIVATE -fsanitize=fuzzer,address,undefined)
