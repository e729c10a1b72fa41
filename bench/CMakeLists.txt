# The `herdbench` command line (and, later, the Google Benchmark suite).
add_executable(herdbench
  cli_main.cc
  cli_simulate.cc
  cli_list.cc
  cli_run.cc
)
target_link_libraries(herdbench PRIVATE herdbench_sim CLI11::CLI11)
