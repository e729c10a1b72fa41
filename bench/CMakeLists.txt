# bench/: the benchmark suite and the code that reads its results, one
# library per concept; the programs built from them are in apps/. The layers
# and the data flow between them are in docs/architecture.md.

# Not installed: this folder's own headers are included from the source
# root ("bench/...", "apps/...", "tests/..."), the public ones as
# <herdbench/...>.
include_directories(${PROJECT_SOURCE_DIR})

# Starting helper programs and waiting for them (the gate's valgrind and
# herdbench-bench, the report's plotting script).
add_library(herdbench_process STATIC process/child_process.cc)
target_link_libraries(herdbench_process PUBLIC herdbench_flags)

# The JSON-only analysis: the results-file reader, the raw JSON scanner, the
# comparison and its statistics. It needs no solver, no simulation and no
# suite (the metric schema's look-ups are a library of their own);
# tests/analysis/ proves it by linking against nothing else, and the
# check below refuses any other dependency at configure time.
file(GLOB HERDBENCH_ANALYSIS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/results/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cc)
add_library(herdbench_analysis STATIC ${HERDBENCH_ANALYSIS_SOURCES})
target_link_libraries(herdbench_analysis PUBLIC herdbench_flags herdbench_text
                      herdbench_metric_schema PRIVATE nlohmann_json::nlohmann_json)
include(${PROJECT_SOURCE_DIR}/cmake/herdbench_link_check.cmake)
herdbench_check_links_only(herdbench_analysis
  ALLOWED herdbench_flags herdbench_text herdbench_metric_schema
          nlohmann_json::nlohmann_json)

# Test sets of root problems (herd-v1): generator, runner, JSON export.
file(GLOB HERDBENCH_TESTSET_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/testset/*.cc)
add_library(herdbench_testset STATIC ${HERDBENCH_TESTSET_SOURCES})
target_link_libraries(herdbench_testset PUBLIC herdbench_sim
                      PRIVATE nlohmann_json::nlohmann_json)

# What `herdbench list` shows, as text entries and as JSON (the command line
# and the Python module).
add_library(herdbench_listing STATIC listing/listing.cc)
target_link_libraries(herdbench_listing PUBLIC herdbench_sim
                      PRIVATE nlohmann_json::nlohmann_json)

# REPORT.md and its figures from a results file (the figure trajectories
# are simulated, the test-set tables read the test set).
file(GLOB HERDBENCH_REPORT_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cc)
add_library(herdbench_report STATIC ${HERDBENCH_REPORT_SOURCES})
target_link_libraries(herdbench_report PUBLIC herdbench_analysis herdbench_testset
                      PRIVATE herdbench_process nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_report PRIVATE
  HERDBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The suite's shards: the plan, the costs, running one shard, the merge
# (which regenerates the report).
# Running one shard (suite_shard.cc) needs the suite; the plan, the costs and
# the merge do not.
file(GLOB HERDBENCH_SHARD_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/shard/*.cc)
list(REMOVE_ITEM HERDBENCH_SHARD_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/shard/suite_shard.cc)
add_library(herdbench_shard STATIC ${HERDBENCH_SHARD_SOURCES})
target_link_libraries(herdbench_shard PUBLIC herdbench_analysis
                      PRIVATE herdbench_report nlohmann_json::nlohmann_json)

# `herdbench history`: the results history as a static site. The page's own
# files (history/site/) are embedded in the library when it is built.
file(GLOB HERDBENCH_HISTORY_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/history/*.cc)
file(GLOB HERDBENCH_HISTORY_SITE CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/history/site/*)
set(_herdbench_site_assets ${CMAKE_CURRENT_BINARY_DIR}/history_site_assets.cc)
string(REPLACE ";" "|" _herdbench_site_inputs "${HERDBENCH_HISTORY_SITE}")
add_custom_command(
  OUTPUT ${_herdbench_site_assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_herdbench_site_assets}
          "-DINPUTS=${_herdbench_site_inputs}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/history/embed_site_assets.cmake
  DEPENDS ${HERDBENCH_HISTORY_SITE}
          ${CMAKE_CURRENT_SOURCE_DIR}/history/embed_site_assets.cmake
  COMMENT "Embedding the history page's files" VERBATIM)
add_library(herdbench_history STATIC ${HERDBENCH_HISTORY_SOURCES}
            ${_herdbench_site_assets})
target_link_libraries(herdbench_history PUBLIC herdbench_analysis herdbench_sim
                      PRIVATE nlohmann_json::nlohmann_json)

# ---- The suite: only with HERDBENCH_BUILD_BENCHMARKS ------------------------
# Everything below needs Google Benchmark; a build with the option OFF never
# looks for it.
if(NOT HERDBENCH_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)

# The Google Benchmark families; `herdbench run` runs them in-process,
# herdbench-bench as a plain Google Benchmark program.
file(GLOB HERDBENCH_SUITE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cc)
add_library(herdbench_suite STATIC ${HERDBENCH_SUITE_SOURCES})
target_link_libraries(herdbench_suite PUBLIC herdbench_sim herdbench_testset
                      herdbench_analysis benchmark::benchmark)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _herdbench_build_type)
target_compile_definitions(herdbench_suite PRIVATE
  HERDBENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  HERDBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_herdbench_build_type}}"
  HERDBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  HERDBENCH_BENCHMARK_VERSION="${benchmark_VERSION}")
# The direct-call family calls each library through the direct solvers in
# herdbench_solvers (solvers/direct_solver.h): the suite links no solver
# library itself.

# The regression gate: the instruction workload, callgrind's output, the
# baseline file (`herdbench baseline` runs the suite and the workload).
file(GLOB HERDBENCH_GATE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/gate/*.cc)
add_library(herdbench_gate STATIC ${HERDBENCH_GATE_SOURCES})
target_link_libraries(herdbench_gate PUBLIC herdbench_analysis herdbench_suite
                      PRIVATE herdbench_process nlohmann_json::nlohmann_json)

target_sources(herdbench_shard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shard/suite_shard.cc)
target_link_libraries(herdbench_shard PRIVATE herdbench_suite benchmark::benchmark)
