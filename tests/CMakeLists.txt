# Not installed: this folder's own headers are included from the source
# root ("bench/...", "apps/...", "tests/..."), the public ones as
# <herdbench/...>.
include_directories(${PROJECT_SOURCE_DIR})

find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (planted problems, allocation counting, ...).
file(GLOB HERDBENCH_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
list(REMOVE_ITEM HERDBENCH_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support/planted_problems.cc)

# The conformance cases as a library (installed as herdbench::conformance,
# see the top-level CMakeLists.txt): RootSolver and planted problems only.
add_library(herdbench_conformance STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/solvers/conformance/conformance_cases.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/support/planted_problems.cc)
target_link_libraries(herdbench_conformance PUBLIC herdbench_solvers GTest::gtest)
set_target_properties(herdbench_conformance PROPERTIES EXPORT_NAME conformance)

add_library(herdbench_test_support STATIC ${HERDBENCH_TEST_SUPPORT})
target_link_libraries(herdbench_test_support PUBLIC herdbench_sim herdbench_conformance GTest::gtest)
target_compile_definitions(herdbench_test_support PRIVATE
  HERDBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HERDBENCH_CLI_PATH="$<TARGET_FILE:herdbench>")
if(TARGET herdbench-bench)
  target_compile_definitions(herdbench_test_support PRIVATE
    HERDBENCH_BENCH_PATH="$<TARGET_FILE:herdbench-bench>")
endif()

# Tests that need the benchmark suite: they run the benchmark programs
# (herdbench-bench, or herdbench-workload through `herdbench baseline`),
# `herdbench run`, or link the suite's library. Left out with
# HERDBENCH_BUILD_BENCHMARKS=OFF, as are the folders bench/ and gate/.
set(HERDBENCH_TESTS_OF_BENCHMARK_PROGRAMS
  ${CMAKE_CURRENT_SOURCE_DIR}/report/report_cli_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/shards/suite_shard_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/suite_binary_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/montecarlo_suite_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/tracking_suite_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/metric_schema_suite_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/gate/baseline_cli_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/testset_cli/testset_family_test.cc)

# The JSON-only analysis library on its own: this binary links nothing else
# (not even the test helpers, which need the simulation), so it fails to
# link if the library comes to need a solver, the simulation or the suite.
file(GLOB HERDBENCH_ANALYSIS_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*_test.cc)
add_executable(herdbench_analysis_tests ${HERDBENCH_ANALYSIS_TESTS})
target_link_libraries(herdbench_analysis_tests PRIVATE herdbench_analysis
                      GTest::gtest_main)
gtest_discover_tests(herdbench_analysis_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS analysis)

# One test binary per source folder: tests/<folder>/*_test.cc, one CTest
# test per GoogleTest test. With ONE_PROCESS (the first extra argument) the
# folder's binary runs as a single CTest test instead, so state its tests
# share through a function-local static (the generated test set) is built
# once, not once per test.
function(herdbench_add_test_folder folder)
  set(one_process OFF)
  if(ARGV1 STREQUAL "ONE_PROCESS")
    set(one_process ON)
    list(REMOVE_AT ARGN 0)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT HERDBENCH_BUILD_BENCHMARKS)
    list(REMOVE_ITEM sources ${HERDBENCH_TESTS_OF_BENCHMARK_PROGRAMS})
  endif()
  if(NOT sources)
    return()
  endif()
  set(target herdbench_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE herdbench_test_support GTest::gtest_main ${ARGN})
  if(one_process)
    add_test(NAME ${folder} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${folder} PROPERTIES LABELS ${folder})
  else()
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                         PROPERTIES LABELS ${folder})
  endif()
endfunction()

herdbench_add_test_folder(models)
herdbench_add_test_folder(solvers)
herdbench_add_test_folder(control)
herdbench_add_test_folder(sim nlohmann_json::nlohmann_json)
# The Robotarium components: robot model, mappings, certificates, QP solvers.
herdbench_add_test_folder(robotarium)
herdbench_add_test_folder(cli herdbench_progress_line nlohmann_json::nlohmann_json
                          herdbench_process)
if(TARGET herdbench_cli_tests)
  # The CLI tests run the real command.
  add_dependencies(herdbench_cli_tests herdbench)
endif()
if(HERDBENCH_BUILD_BENCHMARKS)
  herdbench_add_test_folder(gate herdbench_gate nlohmann_json::nlohmann_json)
endif()
if(TARGET herdbench_gate_tests AND TARGET herdbench-workload)
  # baseline_cli_test runs `herdbench baseline`, which runs the workload.
  add_dependencies(herdbench_gate_tests herdbench)
endif()
herdbench_add_test_folder(process herdbench_process)
herdbench_add_test_folder(compare herdbench_analysis)
if(TARGET herdbench_compare_tests)
  # The exit-code tests run the real command.
  add_dependencies(herdbench_compare_tests herdbench)
endif()
if(HERDBENCH_BUILD_BENCHMARKS)
  herdbench_add_test_folder(bench herdbench_suite herdbench_analysis)
endif()
if(TARGET herdbench_bench_tests AND TARGET herdbench-bench)
  # suite_binary_test runs the real herdbench-bench.
  add_dependencies(herdbench_bench_tests herdbench-bench)
endif()
herdbench_add_test_folder(report herdbench_report
                          $<TARGET_NAME_IF_EXISTS:herdbench_suite>
                          nlohmann_json::nlohmann_json)
if(TARGET herdbench_report_tests)
  # report_cli_test runs the real command.
  add_dependencies(herdbench_report_tests herdbench)
endif()
# `herdbench history`: the data of the history and the site's folder, on the
# fixtures of tests/history/data/; the browser tests are below.
herdbench_add_test_folder(history herdbench_history nlohmann_json::nlohmann_json)
if(TARGET herdbench_history_tests)
  # The command's tests run the real command.
  add_dependencies(herdbench_history_tests herdbench)
endif()
# The page itself, in headless Chromium (Debian's chromium, tools/setup.sh):
# the site of the committed results loads without a console message and
# shows every committed run; the second test shows that check failing on
# pages with planted faults. Skipped (exit 77) where Chromium is missing.
find_program(HERDBENCH_PAGE_PYTHON python3 HINTS /usr/bin)
if(HERDBENCH_PAGE_PYTHON)
  foreach(_check IN ITEMS in_chromium check_catches_planted_faults)
    set(_plant "")
    if(_check STREQUAL "check_catches_planted_faults")
      set(_plant "--plant")
    endif()
    add_test(NAME history_page_${_check}
             COMMAND ${HERDBENCH_PAGE_PYTHON}
                     ${CMAKE_CURRENT_SOURCE_DIR}/history/check_page.py
                     --herdbench $<TARGET_FILE:herdbench>
                     --results ${PROJECT_SOURCE_DIR}/results
                     --work ${CMAKE_CURRENT_BINARY_DIR}/history_page_${_check}
                     ${_plant})
    set_tests_properties(history_page_${_check} PROPERTIES
                         SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS history)
  endforeach()
endif()
herdbench_add_test_folder(shards herdbench_shard
                          $<TARGET_NAME_IF_EXISTS:herdbench_suite>)
if(TARGET herdbench_shards_tests)
  # The merge tests run the real command.
  add_dependencies(herdbench_shards_tests herdbench)
endif()
# The test set's unit tests share one generated herd-v1 set (about 3 s in
# Release, ten times that under the sanitizers): one process.
herdbench_add_test_folder(testset ONE_PROCESS herdbench_report herdbench_testset
                          nlohmann_json::nlohmann_json)
herdbench_add_test_folder(testset_cli herdbench_report herdbench_testset
                          nlohmann_json::nlohmann_json)
if(TARGET herdbench_testset_cli_tests)
  # The CLI and family tests run the real commands.
  add_dependencies(herdbench_testset_cli_tests herdbench)
  if(TARGET herdbench-bench)
    add_dependencies(herdbench_testset_cli_tests herdbench-bench)
  endif()
endif()
# The fuzzed entry points' regression corpus, replayed (tests/fuzz/).
herdbench_add_test_folder(fuzz herdbench_analysis herdbench_shard)
if(TARGET herdbench_fuzz_tests)
  target_sources(herdbench_fuzz_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_entries.cc)
endif()

# Installed with the package: a project runs the conformance cases on its
# own backend (tests/install/consumer).
install(TARGETS herdbench_conformance EXPORT herdbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/solvers/conformance/conformance.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/herdbench/tests/solvers/conformance)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/support/planted_problems.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/herdbench/tests/support)

# A build without the suite (HERDBENCH_BUILD_BENCHMARKS=OFF; the minimal
# preset, which also forbids finding Google Benchmark at all): `run` and
# `baseline` refuse and say why.
if(NOT HERDBENCH_BUILD_BENCHMARKS)
  foreach(_command run baseline)
    add_test(NAME cli_${_command}_without_benchmarks
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:herdbench>
                     -DCOMMAND=${_command} -DEXPECTED_EXIT=2
                     -DEXPECTED_TEXT=HERDBENCH_BUILD_BENCHMARKS=OFF
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_exit.cmake)
    set_tests_properties(cli_${_command}_without_benchmarks PROPERTIES LABELS cli)
  endforeach()
endif()

# One spelling for the public headers, <herdbench/...> (the top-level
# CMakeLists.txt): the tree is checked, and the check is shown to refuse a
# planted file with the old quoted spelling.
add_test(NAME include_spelling
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_include_spelling.cmake)
add_test(NAME include_spelling_catches_old_spelling
         COMMAND ${CMAKE_COMMAND}
                 -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/support/include_spelling/old_spelling.cc.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_include_spelling.cmake)
set_tests_properties(include_spelling_catches_old_spelling PROPERTIES
                     PASS_REGULAR_EXPRESSION "old_spelling.cc.txt: #include \"solvers/root_solver.h\"")
set_tests_properties(include_spelling include_spelling_catches_old_spelling
                     PROPERTIES LABELS tooling)

# The Python module's tests (tests/python/, pytest), one CTest test per
# file, against the module in the build tree and compared with the command
# line of the same build (HERDBENCH_CLI). Under the sanitizers the
# interpreter is not instrumented: the ASan runtime is preloaded and leak
# checking is off (the interpreter keeps its objects at exit).
if(HERDBENCH_WITH_PYTHON)
  set(_python_test_environment PYTHONPATH=${PROJECT_BINARY_DIR}/python
      PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
      HERDBENCH_CLI=$<TARGET_FILE:herdbench>)
  if(HERDBENCH_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE _libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _python_test_environment LD_PRELOAD=${_libasan}
         ASAN_OPTIONS=detect_leaks=0)
  endif()
  file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_test IN LISTS _python_tests)
    get_filename_component(_name ${_test} NAME_WE)
    add_test(NAME python_${_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test})
    set_tests_properties(python_${_name} PROPERTIES
                         ENVIRONMENT "${_python_test_environment}" LABELS python)
  endforeach()
endif()