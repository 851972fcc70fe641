# SPDX-License-Identifier: MIT
# A downstream project: find_package(mpsfsi) after cmake --install must configure, build and run.
cmake_minimum_required(VERSION 3.20)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mpsfsi REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mpsfsi::mpsfsi)
