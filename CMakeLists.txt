cmake_minimum_required(VERSION 3.25)
project(herdbench VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# ---- Options ---------------------------------------------------------------
# The optional libraries, one HERDBENCH_WITH_<LIB> option each; the package
# config records this list's values (cmake/herdbenchConfig.cmake.in).
set(HERDBENCH_OPTIONAL_LIBRARIES CERES NLOPT IPOPT KINSOL DLIB)
option(HERDBENCH_WITH_CERES "Build the Ceres backends (ceres-tiny, ceres) and autodiff Jacobians" ON)
option(HERDBENCH_WITH_NLOPT "Build the NLopt backends (nlopt-slsqp, nlopt-lsq)" ON)
option(HERDBENCH_WITH_IPOPT "Build the Ipopt backend" ON)
option(HERDBENCH_WITH_KINSOL "Build the SUNDIALS KINSOL backend" ON)
option(HERDBENCH_WITH_DLIB "Build the dlib QP backend and the Hungarian target assignment" ON)
option(HERDBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
# OFF leaves out the benchmark suite and everything that needs Google
# Benchmark: herdbench-bench, herdbench-workload, the suite's tests, and the
# `run` / `baseline` commands of `herdbench` (which then refuse, exit code 2;
# docs/benchmarks.md).
option(HERDBENCH_BUILD_BENCHMARKS "Build the benchmark suite (needs Google Benchmark)" ON)
# The Python module (python/, docs/python.md): ON builds it when pybind11 and
# Python's headers are found (a message says when they are not).
option(HERDBENCH_WITH_PYTHON "Build the Python module herdbench (pybind11), when found" ON)
set(HERDBENCH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python package herdbench (relative to the prefix)")
option(HERDBENCH_WERROR "Treat warnings as errors" OFF)
option(HERDBENCH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# libFuzzer targets (tests/fuzz/, tools/fuzz.sh); needs clang.
option(HERDBENCH_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# Test only: the regression gate's self-test (tools/gate_selftest.sh) builds
# with this ON to get a deliberately slowed `lm` backend. Never for real use.
option(HERDBENCH_TEST_SLOWDOWN "Test only: add deterministic extra work to the lm backend's hot path" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Flags shared by every herdbench target (third-party headers come in as
# SYSTEM includes through imported targets, so they do not trip -Werror).
# Warnings apply to this build only, never to projects using the installed
# package.
add_library(herdbench_flags INTERFACE)
target_compile_options(herdbench_flags INTERFACE "$<BUILD_INTERFACE:-Wall;-Wextra>")
if(HERDBENCH_WERROR)
  target_compile_options(herdbench_flags INTERFACE "$<BUILD_INTERFACE:-Werror>")
endif()
if(HERDBENCH_SANITIZE)
  target_compile_options(herdbench_flags INTERFACE -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(herdbench_flags INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(herdbench_flags INTERFACE HERDBENCH_SANITIZED=1)
endif()
if(HERDBENCH_FUZZ)
  target_compile_options(herdbench_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
# The public folders' headers have one spelling, in the tree and installed:
# <herdbench/models/herd.h>, <herdbench/solvers/root_solver.h>, ... In the
# build tree, include/herdbench/<folder> is a link to the source folder, so
# the libraries of those folders see no other path (a quoted
# "solvers/root_solver.h" does not compile there); installed, the headers
# sit in <prefix>/include/herdbench/<folder>. bench/, apps/ and tests/, which
# are not installed, add the source root for their own quoted includes
# ("bench/...", "tests/support/..."); the include_spelling test keeps the
# public folders out of that spelling. tests/ is linked too for the two
# headers of the installed conformance library
# (<herdbench/tests/solvers/conformance/conformance.h>,
# <herdbench/tests/support/planted_problems.h>).
set(HERDBENCH_PUBLIC_FOLDERS models solvers control sim tests)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/herdbench)
foreach(_folder IN LISTS HERDBENCH_PUBLIC_FOLDERS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_folder}
       ${PROJECT_BINARY_DIR}/include/herdbench/${_folder} SYMBOLIC)
endforeach()
target_include_directories(herdbench_flags INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# ---- Dependencies (Debian 12 packages) -------------------------------------
include(FeatureSummary)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint
find_package(PkgConfig REQUIRED)

if(HERDBENCH_WITH_CERES)
  find_package(Ceres 2.1 REQUIRED)
endif()
if(HERDBENCH_WITH_NLOPT)
  find_package(NLopt REQUIRED)
endif()
if(HERDBENCH_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
if(HERDBENCH_WITH_KINSOL)
  find_package(SUNDIALS REQUIRED)
endif()
if(HERDBENCH_WITH_DLIB)
  find_package(dlib REQUIRED)
endif()
if(HERDBENCH_WITH_PYTHON)
  # Debian's interpreter (python3-dev, pybind11-dev; another python3 may come
  # first on PATH); the module's objects and every library it links are
  # compiled position independent.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG)
  if(Python_FOUND AND pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "Python module: not built (needs python3-dev and pybind11-dev)")
    set(HERDBENCH_WITH_PYTHON OFF)
  endif()
endif()
# Position-independent code (the Python module's build, or asked for, as the
# minimal preset does so that its objects are the release build's in the
# compiler cache) without symbol interposition: calls between herdbench's own
# functions stay direct and inlinable, as in the position-independent
# executables the compiler builds by default.
if(CMAKE_POSITION_INDEPENDENT_CODE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(herdbench_flags INTERFACE
                         "$<BUILD_INTERFACE:-fno-semantic-interposition>")
endif()
add_feature_info(ceres HERDBENCH_WITH_CERES "ceres-tiny and ceres backends, autodiff Jacobians")
add_feature_info(nlopt HERDBENCH_WITH_NLOPT "nlopt-slsqp and nlopt-lsq backends")
add_feature_info(ipopt HERDBENCH_WITH_IPOPT "ipopt backend")
add_feature_info(kinsol HERDBENCH_WITH_KINSOL "kinsol backend")
add_feature_info(dlib HERDBENCH_WITH_DLIB "dlib QP backend, Hungarian target assignment")
add_feature_info(python HERDBENCH_WITH_PYTHON "the Python module herdbench (pybind11)")

# Git commit recorded in outputs (with the version and compiler that
# `herdbench --version` prints): written at every build (not at configure
# time) into one generated source (sim/build_info.h), rewritten only when it
# changes, so a new commit recompiles one file and a rebuild after a commit
# never labels results with the old one.
set(HERDBENCH_BUILD_INFO_SOURCE ${PROJECT_BINARY_DIR}/generated/build_info.cc)
add_custom_target(herdbench_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DTEMPLATE=${PROJECT_SOURCE_DIR}/sim/build_info.cc.in
          -DOUTPUT=${HERDBENCH_BUILD_INFO_SOURCE}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${HERDBENCH_BUILD_INFO_SOURCE}
  COMMENT "Recording the git commit"
  VERBATIM)

# herdbench_internal_headers(<header>...): headers of the calling folder that
# are implementation details, left out of the installed package. Paths are
# relative to the folder; a listed header that does not exist is an error.
function(herdbench_internal_headers)
  file(RELATIVE_PATH _folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(_header IN LISTS ARGN)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_header})
      message(FATAL_ERROR "herdbench_internal_headers: ${_folder}/${_header} does not exist")
    endif()
    set_property(GLOBAL APPEND PROPERTY HERDBENCH_INTERNAL_HEADERS ${_folder}/${_header})
  endforeach()
endfunction()

add_subdirectory(models)
add_subdirectory(solvers)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(apps)
if(HERDBENCH_WITH_PYTHON)
  add_subdirectory(python)
endif()

# ---- Install: the libraries as the CMake package `herdbench` ----------------
# find_package(herdbench CONFIG REQUIRED) gives herdbench::models,
# herdbench::solvers, herdbench::control and herdbench::sim (docs/architecture.md).
include(CMakePackageConfigHelpers)
set(HERDBENCH_CONFIG_WITH "")
foreach(_lib IN LISTS HERDBENCH_OPTIONAL_LIBRARIES)
  if(NOT DEFINED HERDBENCH_WITH_${_lib})
    message(FATAL_ERROR "HERDBENCH_OPTIONAL_LIBRARIES names ${_lib} without an option")
  endif()
  string(APPEND HERDBENCH_CONFIG_WITH "set(herdbench_WITH_${_lib} ${HERDBENCH_WITH_${_lib}})\n")
endforeach()
# The conformance cases (herdbench::conformance) are installed with the tests.
set(HERDBENCH_CONFIG_CONFORMANCE ${HERDBENCH_BUILD_TESTS})
set(_herdbench_libraries herdbench_flags herdbench_models herdbench_solvers
                         herdbench_control herdbench_text herdbench_metric_schema
                         herdbench_sim)
foreach(_target IN LISTS _herdbench_libraries)
  string(REPLACE "herdbench_" "" _export_name "${_target}")
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${_export_name})
endforeach()
install(TARGETS ${_herdbench_libraries} EXPORT herdbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers: every header of models/, solvers/, control/ and sim/
# except those a library's CMakeLists.txt declares internal
# (herdbench_internal_headers: implementation details, third-party includes);
# no public header includes an internal one (tools/install_test.sh compiles
# every installed header against the installed package alone).
get_property(_herdbench_internal GLOBAL PROPERTY HERDBENCH_INTERNAL_HEADERS)
foreach(_dir models solvers control sim)
  file(GLOB_RECURSE _headers RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/${_dir}/*.h)
  foreach(_header IN LISTS _headers)
    if(NOT _header IN_LIST _herdbench_internal)
      get_filename_component(_header_dir ${_header} DIRECTORY)
      install(FILES ${_header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/herdbench/${_header_dir})
    endif()
  endforeach()
endforeach()
set(_herdbench_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/herdbench)
install(EXPORT herdbenchTargets NAMESPACE herdbench:: DESTINATION ${_herdbench_cmake_dir})
configure_package_config_file(cmake/herdbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/herdbenchConfig.cmake INSTALL_DESTINATION ${_herdbench_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/herdbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/herdbenchConfig.cmake
              ${PROJECT_BINARY_DIR}/herdbenchConfigVersion.cmake
        DESTINATION ${_herdbench_cmake_dir})

if(HERDBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HERDBENCH_FUZZ)
  foreach(_target scenario results compare merge)
    add_executable(${_target}_fuzzer tests/fuzz/${_target}_fuzzer.cc tests/fuzz/fuzz_entries.cc)
    # tests/ headers are quoted from the source root, as in tests/.
    target_include_directories(${_target}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${_target}_fuzzer PRIVATE herdbench_analysis herdbench_shard
                          herdbench_sim herdbench_flags)
    target_link_options(${_target}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES)
