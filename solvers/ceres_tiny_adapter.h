#pragma once

// The one driver of ceres::TinySolver for h(u) = 0, used by the
// `ceres-tiny` backend (ceres_tiny_root_solver.cc) and by its direct half
// (ceres_direct_solver.cc), so the two make the same calls by construction.
// Internal: include it only from those translation units.
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h always wanted, J null when not wanted; J
// column-major, as TinySolver's): the backend passes one that also checks
// finiteness and turns failures into outputs TinySolver reacts to (it
// ignores the return value), the direct half the plain DirectResidual.

#include <ceres/tiny_solver.h>

#include <memory>

#include <Eigen/Core>

#include <herdbench/solvers/solver_options.h>
#include <herdbench/solvers/warm_start_settings.h>

namespace herdbench::ceres_tiny_detail {

/// The library settings that are not derived from the common options (the
/// backend's options); the initial values are the warm-start profile's with
/// the backend's default options.
struct Settings {
  double gradient_tolerance = CeresTinyWarmStart::kGradientTolerance;
  double function_tolerance = CeresTinyWarmStart::kFunctionTolerance;
  double initial_trust_region_radius =
      CeresTinyWarmStart::kInitialTrustRegionRadius;
  /// TinySolver's parameter_tolerance when >= 0; < 0: step_tolerance /
  /// (||u_in|| + 1) per solve, so its relative test ||dx|| <= ptol (||x|| +
  /// ptol) is about ||dx|| <= step_tolerance near the warm start.
  double parameter_tolerance = -1.0;
};

/// The TinySolver "Function" concept, with compile-time sizes M x N (or
/// Eigen::Dynamic), forwarding to the callable of the current solve.
template <typename Evaluate, int M, int N>
struct Functor {
  using Scalar = double;
  enum { NUM_RESIDUALS = M, NUM_PARAMETERS = N };
  Evaluate* evaluate = nullptr;
  int m = 0;
  int n = 0;
  int NumResiduals() const { return m; }
  int NumParameters() const { return n; }
  bool operator()(const double* x, double* r, double* J) const {
    return (*evaluate)(x, r, J);
  }
};

/// What a solve returns besides u.
struct Outcome {
  int status = 0;         // TinySolver::Status (the same in every instance)
  int linear_solves = 0;  // trial steps, accepted or not
};

/// A TinySolver instantiation set up once, so its workspaces are allocated
/// once.
template <typename Evaluate>
class Engine {
 public:
  virtual ~Engine() = default;
  virtual bool fixed_size() const = 0;
  /// Runs TinySolver from u (in/out: its last iterate). Allocation-free
  /// when fixed_size().
  virtual Outcome Run(Evaluate& evaluate, Eigen::Ref<Eigen::VectorXd> u) = 0;
};

/// TinySolver options: cost_threshold = 1/2 residual_tolerance^2
/// (COST_TOO_SMALL <=> ||h|| < residual_tolerance), max_num_iterations =
/// max_iterations + 1 (its loop performs max_num_iterations - 1 linear
/// solves), and `settings`.
template <typename Evaluate, int M, int N>
class EngineImpl final : public Engine<Evaluate> {
 public:
  EngineImpl(int m, int n, const CommonOptions& common,
             const Settings& settings)
      : step_tolerance_(common.step_tolerance),
        parameter_tolerance_(settings.parameter_tolerance) {
    functor_.m = m;
    functor_.n = n;
    x_.resize(n);
    auto& o = solver_.options;
    o.max_num_iterations = common.max_iterations + 1;
    o.gradient_tolerance = settings.gradient_tolerance;
    o.function_tolerance = settings.function_tolerance;
    o.cost_threshold =
        0.5 * common.residual_tolerance * common.residual_tolerance;
    o.initial_trust_region_radius = settings.initial_trust_region_radius;
    if (parameter_tolerance_ >= 0) o.parameter_tolerance = parameter_tolerance_;
  }
  bool fixed_size() const override { return N != Eigen::Dynamic; }

  Outcome Run(Evaluate& evaluate, Eigen::Ref<Eigen::VectorXd> u) override {
    if (parameter_tolerance_ < 0) {
      solver_.options.parameter_tolerance = step_tolerance_ / (u.norm() + 1.0);
    }
    functor_.evaluate = &evaluate;
    x_ = u;
    const auto& summary = solver_.Solve(functor_, &x_);
    u = x_;
    Outcome out;
    out.status = static_cast<int>(summary.status);
    // Loop index at a break = linear solves; a completed loop ends one past.
    out.linear_solves = summary.status == Solver::HIT_MAX_ITERATIONS
                            ? summary.iterations - 1
                            : summary.iterations;
    return out;
  }

 private:
  using Solver = ceres::TinySolver<Functor<Evaluate, M, N>>;
  Solver solver_;
  Functor<Evaluate, M, N> functor_;
  typename Solver::Parameters x_;
  double step_tolerance_;
  double parameter_tolerance_;
};

template <typename Evaluate, int M, int N>
void TryMake(int m, int n, const CommonOptions& common,
             const Settings& settings,
             std::unique_ptr<Engine<Evaluate>>& engine) {
  if (!engine && m == M && n == N) {
    engine =
        std::make_unique<EngineImpl<Evaluate, M, N>>(m, n, common, settings);
  }
}

/// Each code is 100 * m + n.
template <typename Evaluate, int... Codes>
void TryAll(int m, int n, const CommonOptions& common, const Settings& settings,
            std::unique_ptr<Engine<Evaluate>>& engine) {
  (TryMake<Evaluate, Codes / 100, Codes % 100>(m, n, common, settings, engine),
   ...);
}

/// The engine for m residuals in n unknowns: compile-time sizes for the
/// square systems m = n in {4, 6, 8, 10} (allocation-free), else dynamic.
template <typename Evaluate>
std::unique_ptr<Engine<Evaluate>> MakeEngine(int m, int n,
                                             const CommonOptions& common,
                                             const Settings& settings) {
  std::unique_ptr<Engine<Evaluate>> e;
  TryAll<Evaluate, 404, 606, 808, 1010>(m, n, common, settings, e);
  if (!e) {
    e = std::make_unique<EngineImpl<Evaluate, Eigen::Dynamic, Eigen::Dynamic>>(
        m, n, common, settings);
  }
  return e;
}

}  // namespace herdbench::ceres_tiny_detail
