# A project outside the herdbench tree that uses the installed package
# (tools/install_test.sh configures it against an install prefix).
cmake_minimum_required(VERSION 3.25)
project(herdbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(herdbench 0.1 CONFIG REQUIRED)

add_executable(planted_root planted_root.cc)
target_link_libraries(planted_root PRIVATE herdbench::control)
