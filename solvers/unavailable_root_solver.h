#pragma once

#include <string>
#include <string_view>

#include "solvers/backend_descriptions.h"
#include "solvers/root_solver.h"

namespace herdbench {

/// Stand-in for a backend whose library was not built in. It has the real
/// backend's name and capabilities (the same BackendDescription the real
/// class reads), reports available() == false, and its Setup throws
/// CannotSolveError saying how to enable it.
class UnavailableRootSolver final : public RootSolver {
 public:
  explicit UnavailableRootSolver(const BackendDescription& description)
      : description_(description) {}

  std::string_view name() const override { return description_.name; }
  SolverCapabilities capabilities() const override {
    return description_.capabilities;
  }
  bool available() const override { return false; }
  std::string how_to_enable() const override {
    return "reconfigure with -D" + std::string(description_.cmake_option) +
           "=ON";
  }
  std::string library_version() const override {
    return "not built (" + std::string(description_.cmake_option) + "=OFF)";
  }

 private:
  /// Never reached: CannotSolve() refuses every size first.
  void DoSetup(const ProblemSize&, const CommonOptions&,
               BackendOptions&) override;
  void DoSolve(ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
               SolveReport& report) override {
    report.status = SolveStatus::kNotRun;
  }

  BackendDescription description_;
};

}  // namespace herdbench
