#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <herdbench/control/barrier_certificate.h>
#include <herdbench/control/unicycle_mapping.h>

namespace herdbench {

namespace {

constexpr double kChangeTolerance = 1e-9;
constexpr double kPi = 3.14159265358979323846;

void RequirePositiveFinite(double value, const char* field,
                           bool allow_inf = false) {
  const bool ok =
      value > 0.0 && (std::isfinite(value) || (allow_inf && std::isinf(value)));
  if (!ok) {
    throw std::invalid_argument(
        std::string("barrier certificate option '") + field +
        "' must be a positive " +
        (allow_inf ? "number or infinity" : "finite number") + ", got " +
        std::to_string(value));
  }
}

}  // namespace

void ValidateBarrierOptions(const SingleIntegratorBarrierOptions& options) {
  RequirePositiveFinite(options.safety_radius, "safety_radius");
  RequirePositiveFinite(options.barrier_gain, "barrier_gain");
  RequirePositiveFinite(options.magnitude_limit, "magnitude_limit", true);
}

void ValidateBarrierOptions(const UnicycleBarrierOptions& options) {
  if (options.speed_limit == BarrierSpeedLimit::kNone) {
    throw std::invalid_argument(
        "barrier certificate option 'speed_limit': the unicycle certificate "
        "limits the projected velocities (scale or octagon), got none");
  }
  RequirePositiveFinite(options.safety_radius, "safety_radius");
  RequirePositiveFinite(options.barrier_gain, "barrier_gain");
  RequirePositiveFinite(options.projection_distance, "projection_distance");
  RequirePositiveFinite(options.magnitude_limit, "magnitude_limit", true);
  if (!(options.projection_margins >= 0.0) ||
      !std::isfinite(options.projection_margins)) {
    throw std::invalid_argument(
        "barrier certificate option 'projection_margins' must be a finite "
        "number >= 0, got " +
        std::to_string(options.projection_margins));
  }
}

bool ScaleToMagnitude(Eigen::Ref<Eigen::VectorXd> velocities, double limit) {
  if (std::isinf(limit)) return false;
  bool scaled = false;
  const Eigen::Index n = velocities.size() / 2;
  for (Eigen::Index i = 0; i < n; ++i) {
    auto v = velocities.segment<2>(2 * i);
    const double norm = v.norm();
    if (norm > limit) {
      v *= limit / norm;
      scaled = true;
    }
  }
  return scaled;
}

void BuildPairwiseBarrierQp(const Eigen::Ref<const Eigen::VectorXd>& positions,
                            const Eigen::Ref<const Eigen::VectorXd>& v_hat,
                            double safety_distance, double barrier_gain,
                            DenseQp* qp, double octagon_limit) {
  const int n = static_cast<int>(positions.size());
  const int robots = n / 2;
  const int pairs = robots * (robots - 1) / 2;
  const bool octagon = std::isfinite(octagon_limit);
  qp->Resize(n, pairs + (octagon ? 8 * robots : 0));
  qp->H.setZero();
  qp->H.diagonal().setConstant(2.0);
  qp->g = -2.0 * v_hat;
  qp->A.setZero();
  const double d2 = safety_distance * safety_distance;
  int row = 0;
  for (int i = 0; i + 1 < robots; ++i) {
    for (int j = i + 1; j < robots; ++j) {
      const double ex = positions(2 * i) - positions(2 * j);
      const double ey = positions(2 * i + 1) - positions(2 * j + 1);
      const double h = ex * ex + ey * ey - d2;
      qp->A(row, 2 * i) = -2.0 * ex;
      qp->A(row, 2 * i + 1) = -2.0 * ey;
      qp->A(row, 2 * j) = 2.0 * ex;
      qp->A(row, 2 * j + 1) = 2.0 * ey;
      qp->b(row) = barrier_gain * h * h * h;
      ++row;
    }
  }
  if (!octagon) return;
  // The facets' outward normals and bounds, as the Python simulator 2.x
  // builds them (only the +x facet sits at the limit itself).
  const double r = std::sqrt(0.5);
  const double facet = octagon_limit * std::cos(kPi / 8.0);
  const double normals[8][2] = {{1, 0},  {r, r},   {0, 1},  {-r, r},
                                {-1, 0}, {-r, -r}, {0, -1}, {r, -r}};
  for (int i = 0; i < robots; ++i) {
    for (int f = 0; f < 8; ++f) {
      qp->A(row, 2 * i) = normals[f][0];
      qp->A(row, 2 * i + 1) = normals[f][1];
      qp->b(row) = f == 0 ? octagon_limit : facet;
      ++row;
    }
  }
}

namespace {

/// The octagon's limit for BuildPairwiseBarrierQp (+inf unless kOctagon).
double OctagonLimit(BarrierSpeedLimit mode, double limit) {
  return mode == BarrierSpeedLimit::kOctagon
             ? limit
             : std::numeric_limits<double>::infinity();
}

}  // namespace

SingleIntegratorBarrierCertificate::SingleIntegratorBarrierCertificate(
    SingleIntegratorBarrierOptions options,
    std::unique_ptr<DenseQpSolver> solver)
    : options_(options), solver_(std::move(solver)) {
  ValidateBarrierOptions(options_);
  if (!solver_)
    throw std::invalid_argument(
        "SingleIntegratorBarrierCertificate: no QP solver");
}

BarrierOutcome SingleIntegratorBarrierCertificate::Apply(
    const Eigen::Ref<const Eigen::VectorXd>& positions,
    Eigen::Ref<Eigen::VectorXd> velocities) {
  if (positions.size() != velocities.size() || positions.size() % 2 != 0) {
    throw std::invalid_argument(
        "SingleIntegratorBarrierCertificate::Apply: positions and velocities "
        "must both have "
        "2N entries");
  }
  BarrierOutcome outcome;
  if (positions.size() < 4) return outcome;
  if (options_.speed_limit == BarrierSpeedLimit::kScale) {
    outcome.scaled = ScaleToMagnitude(velocities, options_.magnitude_limit);
  }
  BuildPairwiseBarrierQp(
      positions, velocities, options_.safety_radius, options_.barrier_gain,
      &qp_, OctagonLimit(options_.speed_limit, options_.magnitude_limit));
  solver_->Solve(qp_, &solution_);
  outcome.status = solution_.status;
  outcome.iterations = solution_.iterations;
  outcome.active_constraints = solution_.active_constraints;
  if (solution_.status != QpStatus::kOptimal) {
    velocities.setZero();
    outcome.changed = true;
    return outcome;
  }
  outcome.changed =
      (solution_.x - velocities).lpNorm<Eigen::Infinity>() > kChangeTolerance;
  if (outcome.changed) velocities = solution_.x;
  return outcome;
}

UnicycleBarrierCertificate::UnicycleBarrierCertificate(
    UnicycleBarrierOptions options, std::unique_ptr<DenseQpSolver> solver)
    : options_(options), solver_(std::move(solver)) {
  ValidateBarrierOptions(options_);
  if (!solver_)
    throw std::invalid_argument("UnicycleBarrierCertificate: no QP solver");
}

BarrierOutcome UnicycleBarrierCertificate::Apply(
    const std::vector<UnicyclePose>& poses,
    std::vector<UnicycleCommand>* commands) {
  if (commands == nullptr || commands->size() != poses.size()) {
    throw std::invalid_argument(
        "UnicycleBarrierCertificate::Apply: one command per pose is required");
  }
  BarrierOutcome outcome;
  const int robots = static_cast<int>(poses.size());
  if (robots < 2) return outcome;
  const double d = options_.projection_distance;
  points_.resize(2 * robots);
  xi_.resize(2 * robots);
  for (int i = 0; i < robots; ++i) {
    points_.segment<2>(2 * i) = NearIdentityPoint(poses[i], d);
    xi_.segment<2>(2 * i) =
        NearIdentityToSingleIntegrator((*commands)[i], poses[i].theta, d);
  }
  if (options_.speed_limit == BarrierSpeedLimit::kScale) {
    outcome.scaled = ScaleToMagnitude(xi_, options_.magnitude_limit);
  }
  BuildPairwiseBarrierQp(
      points_, xi_, options_.safety_radius + options_.projection_margins * d,
      options_.barrier_gain, &qp_,
      OctagonLimit(options_.speed_limit, options_.magnitude_limit));
  solver_->Solve(qp_, &solution_);
  outcome.status = solution_.status;
  outcome.iterations = solution_.iterations;
  outcome.active_constraints = solution_.active_constraints;
  if (solution_.status != QpStatus::kOptimal) {
    for (UnicycleCommand& c : *commands) c = UnicycleCommand{};
    outcome.changed = true;
    return outcome;
  }
  outcome.changed =
      (solution_.x - xi_).lpNorm<Eigen::Infinity>() > kChangeTolerance;
  if (!outcome.changed && !outcome.scaled)
    return outcome;  // commands bit-exact
  const Eigen::VectorXd& xi = outcome.changed ? solution_.x : xi_;
  for (int i = 0; i < robots; ++i) {
    (*commands)[i] =
        NearIdentityToUnicycle(xi.segment<2>(2 * i), poses[i].theta, d);
  }
  return outcome;
}

}  // namespace herdbench
