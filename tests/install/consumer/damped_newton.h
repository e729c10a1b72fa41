#pragma once

// The consumer's own backend: a plain damped Newton method for square
// systems, written against the installed RootSolver interface, registered
// under "consumer-newton" with RegisterDampedNewton().

#include <string>
#include <string_view>

#include <Eigen/Dense>

#include <herdbench/solvers/root_solver.h>

namespace consumer {

/// Newton steps J p = -h (column-pivoted QR), halved until ||h|| falls by
/// the Armijo factor (at most 30 halvings). Stops at the first evaluated
/// point with ||h||_2 <= residual_tolerance; one iteration = one linear
/// solve. Option: `max_halvings` (int, default 30, range [0, 60]).
class DampedNewton final : public herdbench::RootSolver {
 public:
  std::string_view name() const override;
  herdbench::CapabilitySet capabilities() const override;
  std::string library_version() const override;

 private:
  void DoSetup(const herdbench::ProblemSize& size,
               const herdbench::CommonOptions& common,
               herdbench::BackendOptions& options) override;
  void DoSolve(herdbench::ResidualFunction& problem,
               Eigen::Ref<Eigen::VectorXd> u,
               herdbench::SolveReport& report) override;

  int max_halvings_ = 30;
  Eigen::VectorXd h_, trial_h_, trial_, step_;
  Eigen::MatrixXd J_;
};

/// Registers "consumer-newton" once (later calls do nothing).
void RegisterDampedNewton();

}  // namespace consumer
