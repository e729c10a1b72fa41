#include <herdbench/sim/scenario/scenario_solver_options.h>

namespace herdbench {
namespace {

/// One common option, the solver-section field that sets it, and how.
struct CommonOptionField {
  const char* option;  ///< the CommonOptions field, as OptionError names it
  const char* field;   ///< the field under "solver."
  void (*set)(const ScenarioSolver& from, CommonOptions& to);
};

constexpr CommonOptionField kCommonOptionFields[] = {
    {"residual_tolerance", "residual_tolerance",
     [](const ScenarioSolver& s, CommonOptions& o) {
       o.residual_tolerance = s.residual_tolerance;
     }},
    {"step_tolerance", "step_tolerance",
     [](const ScenarioSolver& s, CommonOptions& o) {
       o.step_tolerance = s.step_tolerance;
     }},
    {"max_iterations", "k_max",
     [](const ScenarioSolver& s, CommonOptions& o) {
       o.max_iterations = s.k_max;
     }},
    {"time_limit_s", "time_limit",
     [](const ScenarioSolver& s, CommonOptions& o) {
       o.time_limit_s = s.time_limit;
     }},
};

}  // namespace

CommonOptions CommonOptionsOf(const ScenarioSolver& solver) {
  CommonOptions options;
  for (const CommonOptionField& f : kCommonOptionFields) f.set(solver, options);
  // An enum checked when the file is read: no option error can name it.
  options.profile = solver.profile;
  return options;
}

std::string ScenarioFieldOfCommonOption(const std::string& option) {
  for (const CommonOptionField& f : kCommonOptionFields) {
    if (option == f.option) return std::string("solver.") + f.field;
  }
  return "solver";
}

std::string ScenarioFieldOfBackendOption(const ScenarioSolver& solver,
                                         const std::string& option) {
  return "solver.options." + solver.name + "." + option;
}

}  // namespace herdbench
