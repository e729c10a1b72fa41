# Closed-loop simulation, scenario files, trajectories, metrics, outputs.
add_library(herdbench_sim
  atomic_file.cc
  closed_loop_simulator.cc
  experiment.cc
  run_metrics.cc
  run_outputs.cc
  scenario.cc
  scenario_file.cc
  text_safety.cc
  trajectory.cc
  ${PROJECT_BINARY_DIR}/generated/build_info.cc
)
target_link_libraries(herdbench_sim PUBLIC herdbench_control
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_sim PRIVATE
  HERDBENCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
