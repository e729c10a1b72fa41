#include "damped_newton.h"

#include <memory>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/solver_registry.h>

namespace consumer {
namespace {

using herdbench::Capability;
using herdbench::SolveStatus;
using herdbench::StopTest;

constexpr herdbench::OptionSpec kOptions[] = {
    {"max_halvings", "int", "[0, 60]", "30", "30", "10"}};

const herdbench::BackendDescriptor& Descriptor() {
  static const herdbench::BackendDescriptor descriptor{
      "consumer-newton",
      "",
      "",
      {Capability::kNeedsJacobian, Capability::kThreadSafe},
      [] { return std::string("consumer damped Newton 1.0"); },
      [] {
        return std::unique_ptr<herdbench::RootSolver>(
            std::make_unique<DampedNewton>());
      },
      herdbench::OptionSchema::Of(kOptions),
      nullptr};
  return descriptor;
}

}  // namespace

std::string_view DampedNewton::name() const {
  return Descriptor().name;
}
herdbench::CapabilitySet DampedNewton::capabilities() const {
  return Descriptor().capabilities;
}
std::string DampedNewton::library_version() const {
  return Descriptor().version();
}

void DampedNewton::DoSetup(const herdbench::ProblemSize& size,
                           const herdbench::CommonOptions&,
                           herdbench::BackendOptions& options) {
  max_halvings_ = options.GetInt("max_halvings", 30, 0, 60);
  const int n = size.num_unknowns, m = size.num_equations;
  h_.resize(m);
  trial_h_.resize(m);
  trial_.resize(n);
  step_.resize(n);
  J_.resize(m, n);
}

void DampedNewton::DoSolve(herdbench::ResidualFunction& problem,
                           Eigen::Ref<Eigen::VectorXd> u,
                           herdbench::SolveReport& report) {
  const herdbench::CommonOptions& opt = common_options();
  const auto fail = [&](SolveStatus status, const char* message) {
    report.status = status;
    report.stopped_by = StopTest::kFailure;
    report.native_message = message;
  };
  if (!problem.Evaluate(u.data(), h_.data(), J_.data()) || !h_.allFinite() ||
      !J_.allFinite()) {
    return fail(SolveStatus::kEvaluationFailed, "evaluation_failed");
  }
  double norm = h_.norm();
  if (norm <= opt.residual_tolerance) {
    report.status = SolveStatus::kConverged;
    report.stopped_by = StopTest::kResidual;
    return;
  }
  for (int k = 0; k < opt.max_iterations; ++k) {
    step_ = J_.colPivHouseholderQr().solve(-h_);
    report.iterations = k + 1;
    if (!step_.allFinite()) {
      return fail(SolveStatus::kNumericalFailure, "singular_jacobian");
    }
    double t = 1.0;
    bool accepted = false;
    for (int halving = 0; halving <= max_halvings_; ++halving, t *= 0.5) {
      trial_ = u + t * step_;
      if (!problem.Evaluate(trial_.data(), trial_h_.data(), nullptr) ||
          !trial_h_.allFinite()) {
        return fail(SolveStatus::kEvaluationFailed, "evaluation_failed");
      }
      const double trial_norm = trial_h_.norm();
      if (trial_norm <= opt.residual_tolerance) {
        u = trial_;
        report.status = SolveStatus::kConverged;
        report.stopped_by = StopTest::kResidual;
        return;
      }
      if (trial_norm <= (1.0 - 1e-4 * t) * norm) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      report.status = SolveStatus::kStalled;
      report.stopped_by = StopTest::kLibrary;
      report.native_message = "line_search_failed";
      return;
    }
    const double moved = t * step_.norm();
    u = trial_;
    h_ = trial_h_;
    norm = h_.norm();
    if (moved <= opt.step_tolerance) {
      report.status = SolveStatus::kStalled;
      report.stopped_by = StopTest::kStep;
      return;
    }
    if (k + 1 < opt.max_iterations) {
      if (!problem.Evaluate(u.data(), nullptr, J_.data()) || !J_.allFinite()) {
        return fail(SolveStatus::kEvaluationFailed, "evaluation_failed");
      }
    }
  }
  report.status = SolveStatus::kMaxIterations;
  report.stopped_by = StopTest::kMaxIterations;
}

void RegisterDampedNewton() {
  static const bool registered = [] {
    herdbench::RegisterRootSolver(Descriptor());
    return true;
  }();
  (void)registered;
}

}  // namespace consumer
