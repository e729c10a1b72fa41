#pragma once

#include <string>
#include <string_view>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// Stand-in for a backend whose library was not built in (the registry
/// makes one for a descriptor without make_solver). It has the backend's
/// name and capabilities, reports available() == false, and its Setup
/// throws CannotSolveError saying how to enable it.
class UnavailableRootSolver final : public RootSolver {
 public:
  explicit UnavailableRootSolver(const BackendDescriptor& descriptor)
      : descriptor_(descriptor) {}

  std::string_view name() const override { return descriptor_.name; }
  CapabilitySet capabilities() const override {
    return descriptor_.capabilities;
  }
  bool available() const override { return false; }
  std::string how_to_enable() const override {
    return "reconfigure with -D" + std::string(descriptor_.cmake_option) +
           "=ON";
  }
  std::string library_version() const override {
    return descriptor_.LibraryVersion();
  }

 private:
  /// Never reached: CannotSolve() refuses every size first.
  void DoSetup(const ProblemSize&, const CommonOptions&,
               BackendOptions&) override;
  void DoSolve(ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
               SolveReport& report) override {
    report.status = SolveStatus::kNotRun;
  }

  const BackendDescriptor& descriptor_;  // registry-owned, never moves
};

}  // namespace herdbench
