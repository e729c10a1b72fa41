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

# Every installed header, included together in one source against the
# installed package alone: fails when an installed header includes one that
# is not installed (an internal header) or a library the package does not
# bring.
get_target_property(_herdbench_include herdbench::flags INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE _installed_headers RELATIVE ${_herdbench_include}
     ${_herdbench_include}/herdbench/models/*.h
     ${_herdbench_include}/herdbench/solvers/*.h
     ${_herdbench_include}/herdbench/control/*.h
     ${_herdbench_include}/herdbench/sim/*.h)
list(LENGTH _installed_headers _count)
if(_count LESS 50)
  message(FATAL_ERROR "only ${_count} headers installed under ${_herdbench_include}")
endif()
set(_all_headers_source "// Generated: every installed herdbench header.\n")
foreach(_header IN LISTS _installed_headers)
  string(APPEND _all_headers_source "#include <${_header}>\n")
endforeach()
string(APPEND _all_headers_source "int main() { return 0; }\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc "${_all_headers_source}")
add_executable(all_headers ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc)
target_link_libraries(all_headers PRIVATE herdbench::sim)
message(STATUS "all_headers: ${_count} installed headers")
