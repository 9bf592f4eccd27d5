# SPDX-License-Identifier: BSD-3-Clause
# A program built against the installed libquartic (README, "The C++ library"):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr/local && cmake --build build
#   build/quartic-consumer 0.3 -2.1 -1
# quartic::core asks for C++20 at least (compile feature cxx_std_20); a later one also works.
cmake_minimum_required(VERSION 3.22)
project(quartic-consumer LANGUAGES CXX)

find_package(quartic CONFIG REQUIRED)

add_executable(quartic-consumer main.cpp)
target_link_libraries(quartic-consumer PRIVATE quartic::core)
