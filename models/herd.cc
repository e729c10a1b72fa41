#include "models/herd.h"

#include <cmath>
#include <utility>

#include "models/evader_velocity.h"

namespace herdbench {

Herd::Herd(std::vector<EvaderParameters> evaders)
    : evaders_(std::move(evaders)) {}

void Herd::ScaredFlags(const double* x, const double* u, int num_herders,
                       bool* flags) const {
  for (int j = 0; j < num_evaders(); ++j) {
    flags[j] = IsScared(evaders_[j], x + j * kDim, u, num_herders);
  }
}

void Herd::Velocities(const double* x, const double* u, int num_herders,
                      double* f) const {
  for (int j = 0; j < num_evaders(); ++j) {
    const double* p = x + j * kDim;
    EvaderVelocity(evaders_[j], IsScared(evaders_[j], p, u, num_herders), p,
                   u, num_herders, f + j * kDim);
  }
}

bool Herd::EvaluateAnalytic(const double* x, const double* u, int num_herders,
                            double* f, double* dfdu, double* dfdx) const {
  const int rows = kDim * num_evaders();
  if (dfdx != nullptr) {
    for (int k = 0; k < rows * rows; ++k) dfdx[k] = 0.0;
  }
  bool finite = true;
  for (int j = 0; j < num_evaders(); ++j) {
    const EvaderParameters& par = evaders_[j];
    const bool inverse = par.kind == EvaderModelKind::kInverse;
    const double* p = x + j * kDim;
    const double inv_sigma2 = 1.0 / (par.sigma * par.sigma);
    double fj[kDim] = {};
    double bsum[kDim][kDim] = {};  // sum_i B_ij (unscaled), for dfdx
    for (int i = 0; i < num_herders; ++i) {
      double d[kDim];
      double r2 = 0.0;
      for (int c = 0; c < kDim; ++c) {
        d[c] = p[c] - u[i * kDim + c];
        r2 += d[c] * d[c];
      }
      // B = a I + b d d^T (unscaled by the evader's gain).
      double weight, a, b;
      if (inverse) {
        const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
        weight = inv_r3;
        a = inv_r3;
        b = -3.0 * inv_r3 / r2;
      } else {
        const double e = std::exp(-r2 * inv_sigma2);
        weight = e;
        a = e;
        b = -2.0 * e * inv_sigma2;
      }
      for (int c = 0; c < kDim; ++c) fj[c] += d[c] * weight;
      for (int c = 0; c < kDim; ++c) {
        for (int k = 0; k < kDim; ++k) {
          const double bck = (c == k ? a : 0.0) + b * d[c] * d[k];
          bsum[c][k] += bck;
          if (dfdu != nullptr) {
            // row kDim*j + c, column kDim*i + k
            dfdu[(kDim * i + k) * rows + kDim * j + c] = -bck;
          }
        }
      }
    }
    const double gain =
        inverse ? par.gamma
                : (IsScared(par, p, u, num_herders) ? par.alpha
                                                    : par.beta * par.alpha);
    for (int c = 0; c < kDim; ++c) {
      f[kDim * j + c] = gain * fj[c];
      finite = finite && std::isfinite(f[kDim * j + c]);
    }
    if (dfdu != nullptr) {
      for (int i = 0; i < num_herders; ++i) {
        for (int k = 0; k < kDim; ++k) {
          for (int c = 0; c < kDim; ++c) {
            dfdu[(kDim * i + k) * rows + kDim * j + c] *= gain;
          }
        }
      }
    }
    if (dfdx != nullptr) {
      for (int c = 0; c < kDim; ++c) {
        for (int k = 0; k < kDim; ++k) {
          dfdx[(kDim * j + k) * rows + kDim * j + c] = gain * bsum[c][k];
        }
      }
    }
  }
  return finite;
}

}  // namespace herdbench
