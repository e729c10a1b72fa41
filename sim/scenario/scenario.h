#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <herdbench/control/controller_choices.h>
#include <herdbench/models/dimension.h>
#include <herdbench/models/evader_parameters.h>
#include <herdbench/models/jacobian_method.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/waypoint_reference.h>
#include <herdbench/sim/scenario/robot_scenario.h>
#include <herdbench/sim/scenario/scenario_choices.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench {

/// One evader of a scenario: where it starts, how it really moves (the
/// plant) and what the controller believes (the model; equal to the plant
/// unless the file gives `estimate:` overrides, which lets users study model
/// mismatch).
struct ScenarioEvader {
  std::array<double, kDim> position{};
  EvaderParameters plant;
  EvaderParameters model;
};

/// The desired positions: exactly one of the three kinds is used.
struct ScenarioReference {
  ReferenceKind type = ReferenceKind::kStatic;
  std::vector<double> targets;             ///< static: kDim*m
  std::vector<SinusoidReference::Track> tracks;        ///< sinusoid
  std::vector<WaypointReference::Waypoint> waypoints;  ///< waypoints
  /// given: entry j is evader j's; hungarian: the entries were reordered at
  /// load time by a minimum-cost assignment (`assigned` says how).
  ReferenceAssignment assignment = ReferenceAssignment::kGiven;
  /// assigned[j] = index in the file's list of the entry evader j got.
  std::vector<int> assigned;
};

/// Controller settings (docs/mathematics.md §4-§5; fields in docs/scenarios.md).
struct ScenarioController {
  ControllerDesign design = ControllerDesign::kImplicit;
  double k_f = 0.25;                ///< K_f (times I)
  double k_h = 50.0;                ///< K_h (times I), explicit design
  double mu = 1e-3;                 ///< damping of the right pseudo-inverse
  ExplicitIntegrator integrator =
      ExplicitIntegrator::kEuler;    ///< explicit design
  double integrator_abs_tol = 1e-8;  ///< adaptive integrator tolerances
  double integrator_rel_tol = 1e-6;
  JacobianMethod jacobian = JacobianMethod::kAnalytic;
  /// implicit: where each solve starts (control/implicit_controller.h):
  /// the current herder positions u_k (the reference protocol), the last
  /// root, or a prediction from the last roots (linear, quadratic) or the
  /// root path's tangent. Scenario field `predictor`; `warm_start` is its
  /// older name (herders | previous).
  Predictor predictor = Predictor::kHerders;
  /// implicit: how far one solve may move the herders (`step_limit`:
  /// none | reachable-box | penalty), the box's kappa
  /// (`step_limit_factor`, half width kappa v_max T) and the penalty's mu
  /// (`penalty_weight`, (1/s)^2).
  StepLimit step_limit = StepLimit::kNone;
  double step_limit_factor = 1.0;
  double penalty_weight = 1e-2;
  /// predictor nearest (a multi-start reference): solves per sample
  /// (`multistart_starts`, >= 2) and the disc radius around each herder
  /// (`multistart_radius`, m).
  int multistart_starts = 64;
  double multistart_radius = 3.0;
};

/// Root-solver settings of the implicit design. The defaults are the
/// paper's protocol, defined here only (the schema reads each field with
/// its default, and the common options of a solve are these fields,
/// sim/scenario/scenario_solver_options.h): k_max iterations per solve, epsilon and
/// the residual test. CommonOptions' own defaults (solvers/solver_options.h)
/// serve a solver set up without a scenario.
struct ScenarioSolver {
  std::string name = "lm";
  int k_max = 20;                     ///< max_iterations per solve
  double step_tolerance = 1e-3;       ///< epsilon (m)
  double residual_tolerance = 1e-3;   ///< converged when ||h||_2 <= this
  double time_limit = 0.0;            ///< seconds per solve, 0 = none
  /// Settings of everything the fields above do not fix
  /// (`solver.profile`: library-defaults | warm-start).
  SettingsProfile profile = SettingsProfile::kWarmStart;
  /// Backend-specific options as text, per backend name
  /// (`solver.options.<backend>.<option>`); only those of `name` are used,
  /// so one file can carry tuned options for several backends.
  std::map<std::string, std::map<std::string, std::string>> options;
  /// The options of the selected backend (empty when none are given).
  std::map<std::string, std::string> SelectedOptions() const {
    const auto it = options.find(name);
    return it == options.end() ? std::map<std::string, std::string>{} : it->second;
  }
};

/// A complete closed-loop experiment, as read from a scenario file. Every
/// closed set of words in the file is an enum here, parsed once when the
/// file (and its --set overrides) is read; ToString gives the spelling back
/// for outputs.
///
/// Sample time: `T` is the value the file gives. Experiment::Build hands it
/// to the controller, which owns it for the run (control/controller.h); the
/// simulators and metrics read the controller's sample_time(), never T
/// again, so the two cannot disagree.
struct Scenario {
  std::string name;          ///< e.g. "paper/table1-inverse"
  std::string description;
  std::string source_file;   ///< the file it was read from (for messages)
  double T = 0.01;           ///< sample time (s)
  double duration = 20.0;    ///< seconds; steps = round(duration / T)
  double v_max = 0.4;        ///< speed saturation of every agent (m/s)
  double success_radius = 0.05;  ///< m
  /// The authors' stopping rule: end the run at the first sample (after
  /// the first) at which every evader is within success_radius of its
  /// reference; that column is the run's final state.
  bool stop_at_success = false;
  std::uint64_t seed = 0;    ///< recorded in outputs (nothing random yet)
  std::vector<ScenarioEvader> evaders;
  std::vector<std::array<double, kDim>> herders;  ///< initial herder positions
  ScenarioReference reference;
  ScenarioController controller;
  ScenarioSolver solver;
  ScenarioRobot robot;      ///< what the agents are (default: points)
  ScenarioArena arena;      ///< where they must stay (default: off)
  ScenarioBarrier barrier;  ///< collision avoidance (default: off)

  int num_evaders() const { return static_cast<int>(evaders.size()); }
  int num_herders() const { return static_cast<int>(herders.size()); }
  int steps() const;
};

}  // namespace herdbench
