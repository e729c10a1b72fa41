#pragma once

// The scenario flags that `herdbench simulate` and `herdbench montecarlo`
// share: --controller, --solver, --integrator, --jacobian (shorthands for
// the overrides controller.design, solver.name, controller.integrator,
// controller.jacobian, applied first) and the repeatable --set PATH=VALUE
// (applied after them, in order). docs/contracts.md, `herdbench simulate`.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench::cli {

class ScenarioFlags {
 public:
  /// Registers the flags on `cmd`; the object must outlive the parse.
  void AddTo(CLI::App* cmd);
  /// The overrides the flags given stand for, in the order they apply. A
  /// flag given with an empty value is applied too, so validation reports
  /// it. Throws ScenarioError for a malformed --set.
  std::vector<ScenarioOverride> Overrides() const;

 private:
  std::string controller_, solver_, integrator_, jacobian_;
  std::vector<std::string> sets_;
  CLI::Option* controller_option_ = nullptr;
  CLI::Option* solver_option_ = nullptr;
  CLI::Option* integrator_option_ = nullptr;
  CLI::Option* jacobian_option_ = nullptr;
};

}  // namespace herdbench::cli
