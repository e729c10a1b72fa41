#include <herdbench/models/herd_evaluator.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <herdbench/models/evader_velocity.h>

namespace herdbench {

std::string_view ToString(JacobianMethod method) {
  switch (method) {
    case JacobianMethod::kAnalytic:
      return "analytic";
    case JacobianMethod::kCentralDifference:
      return "numeric";
    case JacobianMethod::kAutoDiff:
      return "autodiff";
  }
  return "unknown";
}

std::optional<JacobianMethod> ParseJacobianMethod(std::string_view name) {
  if (name == "analytic") return JacobianMethod::kAnalytic;
  if (name == "numeric") return JacobianMethod::kCentralDifference;
  if (name == "autodiff") return JacobianMethod::kAutoDiff;
  return std::nullopt;
}

HerdEvaluator::HerdEvaluator(Herd herd, int num_herders,
                             JacobianMethod method)
    : herd_(std::move(herd)), num_herders_(num_herders), method_(method) {
  if (!IsJacobianMethodAvailable(method)) {
    throw std::invalid_argument(
        "Jacobian method '" + std::string(ToString(method)) +
        "' is not built into this binary (needs HERDBENCH_WITH_CERES=ON)");
  }
  const int m = herd_.num_evaders();
  flags_.assign(m, 0);
  x_work_.assign(kDim * m, 0.0);
  u_work_.assign(kDim * num_herders, 0.0);
  f_plus_.assign(kDim * m, 0.0);
  f_minus_.assign(kDim * m, 0.0);
}

bool HerdEvaluator::Evaluate(const double* x, const double* u, double* f,
                             double* dfdu, double* dfdx) {
  if (method_ == JacobianMethod::kAnalytic ||
      (dfdu == nullptr && dfdx == nullptr)) {
    return herd_.EvaluateAnalytic(x, u, num_herders_, f, dfdu, dfdx);
  }
  for (int j = 0; j < num_evaders(); ++j) {
    flags_[j] = IsScared(herd_.evader(j), x + j * kDim, u, num_herders_);
  }
  if (method_ == JacobianMethod::kCentralDifference) {
    return EvaluateCentralDifference(x, u, f, dfdu, dfdx);
  }
  return EvaluateAutoDiff(x, u, f, dfdu, dfdx);
}

void HerdEvaluator::FrozenVelocities(const double* x, const double* u,
                                     double* f) const {
  for (int j = 0; j < num_evaders(); ++j) {
    EvaderVelocity(herd_.evader(j), flags_[j] != 0, x + j * kDim, u,
                   num_herders_, f + j * kDim);
  }
}

bool HerdEvaluator::EvaluateCentralDifference(const double* x, const double* u,
                                              double* f, double* dfdu,
                                              double* dfdx) {
  const int rows = kDim * num_evaders();
  FrozenVelocities(x, u, f);
  bool finite = true;
  for (int r = 0; r < rows; ++r) finite = finite && std::isfinite(f[r]);
  // Step ~ cbrt(machine epsilon) * scale balances truncation (h^2) and
  // rounding (eps/h) errors of the central difference.
  const double rel = std::cbrt(std::numeric_limits<double>::epsilon());
  auto differentiate = [&](std::vector<double>& z, const double* z0, int size,
                           bool is_u, double* jac) {
    z.assign(z0, z0 + size);
    for (int k = 0; k < size; ++k) {
      const double step = rel * std::max(1.0, std::abs(z0[k]));
      z[k] = z0[k] + step;
      const double up = z[k];
      FrozenVelocities(is_u ? x : z.data(), is_u ? z.data() : u, f_plus_.data());
      z[k] = z0[k] - step;
      const double down = z[k];
      FrozenVelocities(is_u ? x : z.data(), is_u ? z.data() : u,
                       f_minus_.data());
      z[k] = z0[k];
      const double inv = 1.0 / (up - down);
      for (int r = 0; r < rows; ++r) {
        jac[k * rows + r] = (f_plus_[r] - f_minus_[r]) * inv;
        finite = finite && std::isfinite(jac[k * rows + r]);
      }
    }
  };
  if (dfdu != nullptr) differentiate(u_work_, u, kDim * num_herders_, true, dfdu);
  if (dfdx != nullptr) differentiate(x_work_, x, rows, false, dfdx);
  return finite;
}

}  // namespace herdbench
