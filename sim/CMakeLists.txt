# Checks and cuts for user text (sim/text_safety.h), on its own so the
# JSON-only analysis library (bench/) can use it without the simulation.
add_library(herdbench_text STATIC text_safety.cc json_input.cc)
target_link_libraries(herdbench_text PUBLIC herdbench_flags)

# Closed-loop simulation, scenario files, trajectories, metrics, outputs.
add_library(herdbench_sim
  atomic_file.cc
  closed_loop_simulator.cc
  experiment.cc
  failure_class.cc
  monte_carlo.cc
  monte_carlo_aggregate.cc
  monte_carlo_file.cc
  output/staged_write.cc
  output_folder.cc
  run_metrics.cc
  robot_scenario_file.cc
  robot_summary.cc
  robotarium_simulator.cc
  root_tracking.cc
  run_outputs.cc
  run_output_writer.cc
  run_progress.cc
  run_publish.cc
  scenario.cc
  scenario_choices.cc
  scenario_cost.cc
  scenario_error.cc
  scenario_field.cc
  scenario_file.cc
  scenario_overrides.cc
  scenario_reference_schema.cc
  scenario_schema.cc
  scenario_solver_options.cc
  scenarios_directory.cc
  stale_temporaries.cc
  trajectory.cc
  worker_processes.cc
  yaml_document.cc
  ${PROJECT_BINARY_DIR}/generated/build_info.cc
)
target_link_libraries(herdbench_sim PUBLIC herdbench_control herdbench_text
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_sim PRIVATE
  HERDBENCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
