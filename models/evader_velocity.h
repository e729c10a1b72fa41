#pragma once

// Velocity of one evader, templated on the scalar so the same model code
// serves double evaluation, central differences and Ceres Jets (autodiff).

#include <cmath>

#include <herdbench/models/dimension.h>
#include <herdbench/models/evader_parameters.h>

namespace herdbench {

/// Writes f_j (kDim entries) for evader j at position p (kDim) given the n
/// herder positions u (n*kDim, stacked). For the exponential model the
/// scared switch is the given flag (the caller decides it, so derivatives
/// treat it as locally constant).
template <typename T>
void EvaderVelocity(const EvaderParameters& params, bool scared, const T* p,
                    const T* u, int num_herders, T* out) {
  using std::exp;
  using std::sqrt;
  for (int c = 0; c < kDim; ++c) out[c] = T(0.0);
  const bool inverse = params.kind == EvaderModelKind::kInverse;
  const double inv_sigma2 = 1.0 / (params.sigma * params.sigma);
  for (int i = 0; i < num_herders; ++i) {
    T d[kDim];
    T r2 = T(0.0);
    for (int c = 0; c < kDim; ++c) {
      d[c] = p[c] - u[i * kDim + c];
      r2 += d[c] * d[c];
    }
    const T weight = inverse ? T(1.0) / (r2 * sqrt(r2)) : exp(-r2 * inv_sigma2);
    for (int c = 0; c < kDim; ++c) out[c] += d[c] * weight;
  }
  const double gain = inverse   ? params.gamma
                      : scared ? params.alpha
                               : params.beta * params.alpha;
  for (int c = 0; c < kDim; ++c) out[c] *= gain;
}

/// The exponential model's switch: true when some herder is within
/// scare_radius of p (|d_ij| <= r). Always false for the inverse model.
inline bool IsScared(const EvaderParameters& params, const double* p,
                     const double* u, int num_herders) {
  if (params.kind != EvaderModelKind::kExponential) return false;
  const double r2max = params.scare_radius * params.scare_radius;
  for (int i = 0; i < num_herders; ++i) {
    double r2 = 0.0;
    for (int c = 0; c < kDim; ++c) {
      const double d = p[c] - u[i * kDim + c];
      r2 += d * d;
    }
    if (r2 <= r2max) return true;
  }
  return false;
}

}  // namespace herdbench
