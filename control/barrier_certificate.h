#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include <herdbench/models/gritsbot.h>
#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {

/// Collision-avoiding barrier certificates of the Robotarium
/// (docs/robotarium.md). Positions and velocities are stacked
/// [x_1, y_1, x_2, y_2, ...] (2N entries), like the QP's variables.

/// What one application of a certificate did.
struct BarrierOutcome {
  /// The QP moved the (pre-scaled) command: max_k |v_k - v_hat_k| > 1e-9.
  /// This is what `barrier_active_fraction` counts.
  bool changed = false;
  /// Some nominal velocity was scaled down to the magnitude limit before
  /// the QP (not counted as "changed").
  bool scaled = false;
  QpStatus status = QpStatus::kOptimal;
  int active_constraints = 0;
  int iterations = 0;
};

/// How a certificate keeps each robot's speed within magnitude_limit.
enum class BarrierSpeedLimit {
  /// No limit (the MATLAB simulator's single-integrator certificate).
  kNone,
  /// Each nominal velocity scaled to norm <= magnitude_limit before the QP
  /// (the MATLAB simulator's unicycle certificate; the Python simulator v1).
  kScale,
  /// Eight linear constraints per robot inside the QP, an octagon around
  /// the disc (the Python simulator 2.x), as it ships: the +x facet
  /// v_x <= L, the other seven facets n . v <= L cos(pi/8), in the order
  /// +x, +x+y, +y, -x+y, -x, -x-y, -y, +x-y after the pair rows.
  kOctagon,
};

/// Options of the single-integrator certificate.
struct SingleIntegratorBarrierOptions {
  double safety_radius = 0.14;  ///< D_s [m]
  double barrier_gain = 30.0;   ///< gamma_b
  /// The speed limit L (m/s) `speed_limit` enforces (+inf: none).
  double magnitude_limit = 0.2;
  BarrierSpeedLimit speed_limit = BarrierSpeedLimit::kScale;

  /// The Robotarium MATLAB simulator's create_si_barrier_certificate with
  /// the values the paper's authors pass: 0.14 m, 30, no speed limit.
  static SingleIntegratorBarrierOptions RobotariumMatlab() {
    return {0.14, 30.0, 0.2, BarrierSpeedLimit::kNone};
  }
  /// The Robotarium Python simulator 2.x create_si_barrier_certificate
  /// defaults: 0.15 m, 100, the octagon at 0.2 m/s.
  static SingleIntegratorBarrierOptions RobotariumPython() {
    return {0.15, 100.0, 0.2, BarrierSpeedLimit::kOctagon};
  }
  /// The Python simulator v1 (create_single_integrator_barrier_certificate)
  /// formulation with the authors' values: 0.14 m, 30, scaled to 0.2 m/s.
  static SingleIntegratorBarrierOptions PythonV1WithAuthorsValues() {
    return {0.14, 30.0, 0.2, BarrierSpeedLimit::kScale};
  }
};

/// Throws std::invalid_argument naming the field when an option is not
/// finite and positive (magnitude_limit may be +inf).
void ValidateBarrierOptions(const SingleIntegratorBarrierOptions& options);

/// Solves, over the stacked velocities v in R^{2N},
///   min ||v - v_hat||^2  s.t.  -2 (x_i - x_j)^T (v_i - v_j) <= gamma_b h_ij^3
///   for every pair i < j,  h_ij = ||x_i - x_j||^2 - D_s^2,
///   (and with kOctagon the 8 speed rows of each robot; with kScale v_hat is
///   first scaled to the limit),
/// i.e. the DenseQp H = 2I, g = -2 v_hat, one row per pair in the order
/// (0,1), (0,2), ..., (0,N-1), (1,2), ... exactly as the simulators build it.
/// With N < 2 the command is returned unchanged. When the QP fails (status
/// not kOptimal: coincident robots make it infeasible) every velocity is set
/// to zero, as the Python simulator does, and the status is reported.
class SingleIntegratorBarrierCertificate {
 public:
  /// Throws std::invalid_argument for bad options or a null solver.
  SingleIntegratorBarrierCertificate(SingleIntegratorBarrierOptions options,
                                     std::unique_ptr<DenseQpSolver> solver);

  /// positions: 2N; velocities: 2N, nominal in, certified out.
  BarrierOutcome Apply(const Eigen::Ref<const Eigen::VectorXd>& positions,
                       Eigen::Ref<Eigen::VectorXd> velocities);

  const SingleIntegratorBarrierOptions& options() const { return options_; }
  const DenseQpSolver& solver() const { return *solver_; }
  /// The QP of the last Apply (for tests and diagnostics).
  const DenseQp& last_qp() const { return qp_; }

 private:
  SingleIntegratorBarrierOptions options_;
  std::unique_ptr<DenseQpSolver> solver_;
  DenseQp qp_;
  QpSolution solution_;
};

/// Options of the unicycle certificate.
struct UnicycleBarrierOptions {
  double safety_radius = 0.14;        ///< D_s [m]
  double barrier_gain = 30.0;         ///< gamma_b
  double projection_distance = 0.05;  ///< d [m]
  double magnitude_limit = 0.2;       ///< L on |xi_i| (m/s)
  /// The projected points keep D = D_s + projection_margins * d apart:
  /// 2 in the MATLAB simulator and the Python one 2.x, 1 in Python v1.
  double projection_margins = 2.0;
  /// How L is kept (kNone is refused: every simulator limits xi).
  BarrierSpeedLimit speed_limit = BarrierSpeedLimit::kScale;

  /// The MATLAB simulator's create_uni_barrier_certificate with the
  /// authors' values: D_s 0.14, gain 30, d 0.05, D = D_s + 2d, xi scaled
  /// to 0.2 m/s before the QP.
  static UnicycleBarrierOptions RobotariumMatlab() {
    return {0.14, 30.0, 0.05, 0.2, 2.0, BarrierSpeedLimit::kScale};
  }
  /// The Python simulator 2.x create_uni_barrier_certificate defaults:
  /// D_s 0.15, gain 100, d 0.05, D = D_s + 2d, the octagon at 0.2 m/s.
  static UnicycleBarrierOptions RobotariumPython() {
    return {0.15, 100.0, 0.05, 0.2, 2.0, BarrierSpeedLimit::kOctagon};
  }
  /// The Python simulator v1 create_unicycle_barrier_certificate
  /// defaults: D_s 0.12, gain 100, d 0.05, D = D_s + d, cap 0.2.
  static UnicycleBarrierOptions PythonV1() {
    return {0.12, 100.0, 0.05, 0.2, 1.0, BarrierSpeedLimit::kScale};
  }
};

void ValidateBarrierOptions(const UnicycleBarrierOptions& options);

/// Unicycle certificate through the near-identity map: p_i = x_i + d
/// [cos theta_i, sin theta_i], xi_i = R(theta_i) diag(1, d) [v_i, omega_i],
/// the speed limit on the xi_i (scaled before, or the octagon inside), the
/// single-integrator QP on the p_i with D = D_s + projection_margins * d,
/// and back with
/// [v, omega] = diag(1, 1/d) R(theta)^T xi. On QP failure every command is
/// zero. With N < 2 the commands are unchanged (not even scaled).
class UnicycleBarrierCertificate {
 public:
  UnicycleBarrierCertificate(UnicycleBarrierOptions options,
                             std::unique_ptr<DenseQpSolver> solver);

  /// commands: nominal in, certified out; same size as poses.
  BarrierOutcome Apply(const std::vector<UnicyclePose>& poses,
                       std::vector<UnicycleCommand>* commands);

  const UnicycleBarrierOptions& options() const { return options_; }
  const DenseQp& last_qp() const { return qp_; }

 private:
  UnicycleBarrierOptions options_;
  std::unique_ptr<DenseQpSolver> solver_;
  DenseQp qp_;
  QpSolution solution_;
  Eigen::VectorXd points_, xi_;
};

/// Builds the certificate's QP for positions (2N) and nominal velocities
/// v_hat (2N, already scaled when the limit scales): H = 2I, g = -2 v_hat,
/// the pair rows, then with `octagon_limit` finite the 8N octagon rows of
/// BarrierSpeedLimit::kOctagon at that limit. Shared by both certificates
/// and the benchmark.
void BuildPairwiseBarrierQp(
    const Eigen::Ref<const Eigen::VectorXd>& positions,
    const Eigen::Ref<const Eigen::VectorXd>& v_hat, double safety_distance,
    double barrier_gain, DenseQp* qp,
    double octagon_limit = std::numeric_limits<double>::infinity());

/// Scales each 2-vector of `velocities` to norm <= limit; true if any was
/// scaled. +inf: no-op.
bool ScaleToMagnitude(Eigen::Ref<Eigen::VectorXd> velocities, double limit);

}  // namespace herdbench
