# sim/ by concern (docs/architecture.md): text/ (user text checks, its own
# library herdbench_text so the JSON-only analysis library, bench/, can use
# it without the simulation), scenario/, closed_loop/, robotarium/,
# experiment/, montecarlo/ and output/ in herdbench_sim; metrics/ (the
# metric schema) its own library herdbench_metric_schema.
add_library(herdbench_text STATIC text/text_safety.cc text/json_input.cc)
target_link_libraries(herdbench_text PUBLIC herdbench_flags)

# The metric schema (metrics/metric_schema.h): the table is header-only;
# this library holds its look-ups, so the JSON-only analysis library (the
# gate) reads it without the simulation.
add_library(herdbench_metric_schema STATIC metrics/metric_schema.cc)
target_link_libraries(herdbench_metric_schema PUBLIC herdbench_flags)

add_library(herdbench_sim
  # Scenario files: finding, reading, overriding and validating them (the
  # public API is scenario/scenario_file.h; ScenarioError at the bottom).
  scenario/robot_platform.cc
  scenario/robot_scenario_file.cc
  scenario/scenario.cc
  scenario/scenario_choices.cc
  scenario/scenario_cost.cc
  scenario/scenario_error.cc
  scenario/scenario_field.cc
  scenario/scenario_file.cc
  scenario/scenario_overrides.cc
  scenario/scenario_reference_schema.cc
  scenario/scenario_schema.cc
  scenario/scenario_solver_options.cc
  scenario/scenarios_directory.cc
  scenario/yaml_document.cc
  # The closed loop of point agents: the simulator, its trajectory, the
  # metrics and failure classes of a run, its progress lines.
  closed_loop/closed_loop_simulator.cc
  closed_loop/failure_class.cc
  closed_loop/root_tracking.cc
  closed_loop/run_metrics.cc
  closed_loop/run_metric_values.cc
  closed_loop/run_progress.cc
  closed_loop/trajectory.cc
  # The robot loop of the Robotarium emulation and its summary keys.
  robotarium/robot_noise.cc
  robotarium/robot_summary.cc
  robotarium/robotarium_simulator.cc
  # A scenario turned into runnable parts, and one run of it.
  experiment/experiment.cc
  # Monte Carlo experiments, their worker processes and montecarlo.json.
  montecarlo/monte_carlo.cc
  montecarlo/monte_carlo_aggregate.cc
  montecarlo/monte_carlo_file.cc
  montecarlo/monte_carlo_file_writer.cc
  montecarlo/worker_processes.cc
  # Output transactions: staged writes, the run folder and its pair.
  output/atomic_file.cc
  output/output_folder.cc
  output/run_output_writer.cc
  output/run_outputs.cc
  output/run_publish.cc
  output/run_scene.cc
  output/simulate_into_folder.cc
  output/staged_write.cc
  output/stale_temporaries.cc
  ${HERDBENCH_BUILD_INFO_SOURCE}
)
# The commit stamp is written at build time, before this library compiles.
add_dependencies(herdbench_sim herdbench_build_info)
target_link_libraries(herdbench_sim PUBLIC herdbench_control herdbench_text
                      herdbench_metric_schema
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(herdbench_sim PRIVATE
  HERDBENCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# Not installed: the scenario reader's YAML and schema machinery, the Monte
# Carlo file's JSON layout and worker processes, the run folder's publishing
# steps, the Robotarium summary keys and the schema's RunMetrics accessors
# (some include yaml-cpp or nlohmann/json; no public header includes them).
herdbench_internal_headers(
  scenario/yaml_document.h scenario/scenario_field.h scenario/scenario_schema.h
  scenario/scenario_overrides.h scenario/robot_scenario_file.h
  montecarlo/monte_carlo_json.h montecarlo/worker_processes.h
  output/run_publish.h output/run_scene.h output/stale_temporaries.h
  robotarium/robot_summary.h robotarium/robot_noise.h
  closed_loop/run_metric_values.h)
