# The Google Benchmark suite (bench/suite/, also built as `herdbench-bench`)
# and the `herdbench` command line, which runs the suite in-process.
find_package(benchmark REQUIRED)

# Test sets of root problems (herd-v1): generator, runner, JSON export.
file(GLOB HERDBENCH_TESTSET_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/testset/*.cc)
add_library(herdbench_testset STATIC ${HERDBENCH_TESTSET_SOURCES})
target_link_libraries(herdbench_testset PUBLIC herdbench_sim
                      PRIVATE nlohmann_json::nlohmann_json)

file(GLOB HERDBENCH_SUITE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cc)
add_library(herdbench_suite STATIC ${HERDBENCH_SUITE_SOURCES})
target_link_libraries(herdbench_suite PUBLIC herdbench_sim herdbench_testset
                      benchmark::benchmark)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _herdbench_build_type)
target_compile_definitions(herdbench_suite PRIVATE
  HERDBENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  HERDBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_herdbench_build_type}}"
  HERDBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  HERDBENCH_BENCHMARK_VERSION="${benchmark_VERSION}")
# The direct-call family talks to each library itself.
foreach(_lib CERES NLOPT IPOPT KINSOL)
  if(HERDBENCH_WITH_${_lib})
    target_compile_definitions(herdbench_suite PRIVATE HERDBENCH_HAVE_${_lib}=1)
  else()
    target_compile_definitions(herdbench_suite PRIVATE HERDBENCH_HAVE_${_lib}=0)
  endif()
endforeach()
if(HERDBENCH_WITH_CERES)
  target_link_libraries(herdbench_suite PRIVATE Ceres::ceres)
endif()
if(HERDBENCH_WITH_NLOPT)
  target_link_libraries(herdbench_suite PRIVATE NLopt::nlopt)
endif()
if(HERDBENCH_WITH_IPOPT)
  target_link_libraries(herdbench_suite PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(herdbench_suite PRIVATE HAVE_CSTDDEF)
endif()
if(HERDBENCH_WITH_KINSOL)
  target_link_libraries(herdbench_suite PRIVATE
    SUNDIALS::kinsol_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
endif()

# Results files, the report, the regression gate (one folder per concept).
file(GLOB HERDBENCH_TOOLS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/results/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/gate/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/shard/*.cc)
add_library(herdbench_tools STATIC ${HERDBENCH_TOOLS_SOURCES})
target_link_libraries(herdbench_tools PUBLIC herdbench_suite
                      PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_tools PRIVATE
  HERDBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(herdbench-bench benchmark_main.cc)
target_link_libraries(herdbench-bench PRIVATE herdbench_suite)

add_executable(herdbench
  cli_main.cc
  cli_simulate.cc
  cli_list.cc
  cli_run.cc
  cli_report.cc
  cli_compare.cc
  cli_baseline.cc
  cli_merge.cc
  cli_montecarlo.cc
  cli_scenario_flags.cc
  cli_testset.cc
)
target_link_libraries(herdbench PRIVATE herdbench_tools CLI11::CLI11)

# The regression gate's instruction workload, run under callgrind by
# `herdbench baseline` (which finds it next to itself). Without valgrind's
# headers it still builds, with no-op measurement toggles.
find_path(HERDBENCH_VALGRIND_INCLUDE_DIR valgrind/callgrind.h)
add_executable(herdbench-workload gate/workload/workload_main.cc)
target_link_libraries(herdbench-workload PRIVATE herdbench_tools)
target_compile_definitions(herdbench-workload PRIVATE
  HERDBENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  HERDBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(HERDBENCH_VALGRIND_INCLUDE_DIR)
  target_include_directories(herdbench-workload SYSTEM PRIVATE
                             ${HERDBENCH_VALGRIND_INCLUDE_DIR})
  target_compile_definitions(herdbench-workload PRIVATE HERDBENCH_HAVE_CALLGRIND=1)
else()
  target_compile_definitions(herdbench-workload PRIVATE HERDBENCH_HAVE_CALLGRIND=0)
endif()
add_dependencies(herdbench herdbench-workload herdbench-bench)
