# Checks and cuts for user text (sim/text_safety.h), on its own so the
# JSON-only analysis library (bench/) can use it without the simulation.
add_library(herdbench_text STATIC text_safety.cc json_input.cc)
target_link_libraries(herdbench_text PUBLIC herdbench_flags)

# The metric schema (sim/metric_schema.h): the table is header-only; this
# library holds its look-ups, so the JSON-only analysis library (the gate)
# reads it without the simulation.
add_library(herdbench_metric_schema STATIC metric_schema.cc)
target_link_libraries(herdbench_metric_schema PUBLIC herdbench_flags)

# Closed-loop simulation, scenario files, trajectories, metrics, outputs.
add_library(herdbench_sim
  atomic_file.cc
  closed_loop_simulator.cc
  experiment.cc
  failure_class.cc
  monte_carlo.cc
  monte_carlo_aggregate.cc
  monte_carlo_file.cc
  output_folder.cc
  run_metrics.cc
  run_metric_values.cc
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
  scenario_field.cc
  scenario_file.cc
  scenario_overrides.cc
  scenario_reference_schema.cc
  scenario_schema.cc
  stale_temporaries.cc
  trajectory.cc
  worker_processes.cc
  yaml_document.cc
  ${PROJECT_BINARY_DIR}/generated/build_info.cc
)
target_link_libraries(herdbench_sim PUBLIC herdbench_control herdbench_text
                      herdbench_metric_schema
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_sim PRIVATE
  HERDBENCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
