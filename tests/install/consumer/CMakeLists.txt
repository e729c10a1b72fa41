# A project outside the herdbench tree that uses the installed package
# (tools/install_test.sh configures it against an install prefix): it
# solves a planted root with built-in backends and with its own backend,
# registered at run time, and runs the installed conformance cases on it.
cmake_minimum_required(VERSION 3.25)
project(herdbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(herdbench 0.1 CONFIG REQUIRED)
find_package(GTest REQUIRED)
enable_testing()

add_library(consumer_backend STATIC damped_newton.cc)
target_link_libraries(consumer_backend PUBLIC herdbench::solvers)

add_executable(planted_root planted_root.cc)
target_link_libraries(planted_root PRIVATE consumer_backend herdbench::control)
add_test(NAME planted_root COMMAND planted_root)

add_executable(consumer_conformance consumer_conformance.cc)
target_link_libraries(consumer_conformance PRIVATE consumer_backend
                      herdbench::conformance GTest::gtest_main)
add_test(NAME consumer_conformance COMMAND consumer_conformance)
