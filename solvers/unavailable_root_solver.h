#pragma once

#include <string>
#include <string_view>

#include "solvers/root_solver.h"

namespace herdbench {

/// Stand-in for a backend whose library was not built in. It has the real
/// backend's name and capabilities, reports available() == false, and its
/// Setup throws std::invalid_argument saying how to enable it.
class UnavailableRootSolver final : public RootSolver {
 public:
  UnavailableRootSolver(std::string name, std::string cmake_option,
                        SolverCapabilities capabilities)
      : name_(std::move(name)),
        cmake_option_(std::move(cmake_option)),
        capabilities_(capabilities) {}

  std::string_view name() const override { return name_; }
  SolverCapabilities capabilities() const override { return capabilities_; }
  bool available() const override { return false; }
  std::string library_version() const override {
    return "not built (" + cmake_option_ + "=OFF)";
  }

 private:
  void DoSetup(const ProblemSize&, const CommonOptions&,
               BackendOptions&) override;
  void DoSolve(ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
               SolveReport& report) override {
    report.status = SolveStatus::kNotRun;
  }

  std::string name_;
  std::string cmake_option_;
  SolverCapabilities capabilities_;
};

}  // namespace herdbench
