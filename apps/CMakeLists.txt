# The programs: the `herdbench` command and, with HERDBENCH_BUILD_BENCHMARKS
# (default ON), the benchmark programs herdbench-bench (the suite as a plain
# Google Benchmark binary) and herdbench-workload (the gate's callgrind
# workload). With it OFF, nothing needs Google Benchmark and `herdbench run`
# / `herdbench baseline` refuse with exit code 2. Each is a main and its command-line parsing over the libraries
# of bench/ and sim/ (docs/architecture.md).

# Not installed: this folder's own headers are included from the source
# root ("bench/...", "apps/...", "tests/..."), the public ones as
# <herdbench/...>.
include_directories(${PROJECT_SOURCE_DIR})

# The stamp of the long commands' progress lines (its own library so the
# CLI tests can check it).
add_library(herdbench_progress_line STATIC progress_line.cc)
target_link_libraries(herdbench_progress_line PUBLIC herdbench_flags)

add_executable(herdbench
  cli_main.cc
  cli_simulate.cc
  cli_list.cc
  cli_report.cc
  cli_compare.cc
  cli_history.cc
  cli_merge.cc
  cli_montecarlo.cc
  cli_scenario_flags.cc
  cli_seed.cc
  cli_testset.cc
  cli_version.cc
  cli_plot.cc
  cli_animate.cc
  run_drawing.cc
)
target_link_libraries(herdbench PRIVATE herdbench_report herdbench_shard
                      herdbench_history
                      herdbench_analysis herdbench_testset herdbench_sim
                      herdbench_listing herdbench_progress_line herdbench_process
                      CLI11::CLI11)

if(NOT HERDBENCH_BUILD_BENCHMARKS)
  # No suite, no Google Benchmark: `run` and `baseline` say so (exit 2).
  target_sources(herdbench PRIVATE cli_without_benchmarks.cc)
  return()
endif()
target_sources(herdbench PRIVATE cli_run.cc cli_baseline.cc progress_reporter.cc)
target_link_libraries(herdbench PRIVATE herdbench_suite herdbench_gate)

add_executable(herdbench-bench benchmark_main.cc)
target_link_libraries(herdbench-bench PRIVATE herdbench_suite herdbench_shard)

# Run under callgrind by `herdbench baseline` (which finds it next to
# itself). Without valgrind's headers it still builds, with no-op
# measurement toggles.
find_path(HERDBENCH_VALGRIND_INCLUDE_DIR valgrind/callgrind.h)
add_executable(herdbench-workload workload_main.cc)
target_link_libraries(herdbench-workload PRIVATE herdbench_gate herdbench_sim)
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
# `herdbench baseline` starts these two programs.
add_dependencies(herdbench herdbench-workload herdbench-bench)
