#include <herdbench/models/herd.h>

#include <cmath>
#include <utility>
#include <vector>

#include <herdbench/models/evader_velocity.h>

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
    EvaderVelocity(evaders_[j], IsScared(evaders_[j], p, u, num_herders), p, u,
                   num_herders, f + j * kDim);
  }
}

namespace {

/// One evader's f_j (scaled by `gain`) and, when non-null, its rows of dfdu
/// and its diagonal block of dfdx, in one pass over the herders: the
/// distance, the kernel weight and B_ij are computed once per pair and
/// used by all three outputs. kDim = 2 is written out; the arithmetic of
/// every entry (operands and order) is the generic formula's:
///   B(c, k) = (c == k ? a : 0) + (b d_c) d_k,  dfdu = -B gain,
///   dfdx block = gain sum_i B_ij,  f = gain sum_i d w.
/// kWithDfdu / kWithDfdx: whether dfdu / dfdx are wanted (non-null), so
/// that the loop carries no unused sums and no test per pair.
/// Returns false when f_j is not finite.
template <bool kInverse, bool kWithDfdu, bool kWithDfdx>
bool EvaluateEvader(double inv_sigma2, double gain, const double* p,
                    const double* u, int num_herders, int rows, int j,
                    double* f, double* dfdu, double* dfdx) {
  static_assert(kDim == 2, "written out for planar agents");
  double f0 = 0.0, f1 = 0.0;
  double s00 = 0.0, s01 = 0.0, s10 = 0.0, s11 = 0.0;  // sum_i B_ij
  const double p0 = p[0], p1 = p[1];
  double* out = kWithDfdu ? dfdu + kDim * j : nullptr;
  // -B gain as B (-gain): the same value (rounding is symmetric in sign),
  // one negation per evader instead of four per pair.
  const double minus_gain = -gain;
  for (int i = 0; i < num_herders; ++i) {
    const double d0 = p0 - u[2 * i], d1 = p1 - u[2 * i + 1];
    const double r2 = d0 * d0 + d1 * d1;
    // B = a I + b d d^T (unscaled by the evader's gain); weight = a.
    double a, b;
    if (kInverse) {
      a = 1.0 / (r2 * std::sqrt(r2));
      b = -3.0 * a / r2;
    } else {
      a = std::exp(-r2 * inv_sigma2);
      b = -2.0 * a * inv_sigma2;
    }
    f0 += d0 * a;
    f1 += d1 * a;
    const double bd0 = b * d0, bd1 = b * d1;
    // 0.0 + ...: the generic formula's off-diagonal term, which turns a
    // -0.0 into +0.0.
    const double b00 = a + bd0 * d0, b01 = 0.0 + bd0 * d1;
    const double b10 = 0.0 + bd1 * d0, b11 = a + bd1 * d1;
    if (kWithDfdx) {
      s00 += b00;
      s01 += b01;
      s10 += b10;
      s11 += b11;
    }
    if (kWithDfdu) {
      // rows 2j, 2j+1 of columns 2i, 2i+1
      double* c0 = out + (2 * i) * rows;
      double* c1 = c0 + rows;
      c0[0] = b00 * minus_gain;
      c0[1] = b10 * minus_gain;
      c1[0] = b01 * minus_gain;
      c1[1] = b11 * minus_gain;
    }
  }
  f[2 * j] = gain * f0;
  f[2 * j + 1] = gain * f1;
  if (kWithDfdx) {
    double* c0 = dfdx + (2 * j) * rows + 2 * j;
    double* c1 = c0 + rows;
    c0[0] = gain * s00;
    c0[1] = gain * s10;
    c1[0] = gain * s01;
    c1[1] = gain * s11;
  }
  return std::isfinite(f[2 * j]) && std::isfinite(f[2 * j + 1]);
}

}  // namespace

namespace {

template <bool kWithDfdu, bool kWithDfdx>
bool EvaluateHerd(const std::vector<EvaderParameters>& evaders, const double* x,
                  const double* u, int num_herders, double* f, double* dfdu,
                  double* dfdx) {
  const int num_evaders = static_cast<int>(evaders.size());
  const int rows = kDim * num_evaders;
  if (kWithDfdx) {
    for (int k = 0; k < rows * rows; ++k) dfdx[k] = 0.0;
  }
  bool finite = true;
  for (int j = 0; j < num_evaders; ++j) {
    const EvaderParameters& par = evaders[j];
    const double* p = x + j * kDim;
    if (par.kind == EvaderModelKind::kInverse) {
      finite &= EvaluateEvader<true, kWithDfdu, kWithDfdx>(
          0.0, par.gamma, p, u, num_herders, rows, j, f, dfdu, dfdx);
    } else {
      // The switch at (x, u), held constant while differentiating.
      const double gain =
          IsScared(par, p, u, num_herders) ? par.alpha : par.beta * par.alpha;
      finite &= EvaluateEvader<false, kWithDfdu, kWithDfdx>(
          1.0 / (par.sigma * par.sigma), gain, p, u, num_herders, rows, j, f,
          dfdu, dfdx);
    }
  }
  return finite;
}

}  // namespace

bool Herd::EvaluateAnalytic(const double* x, const double* u, int num_herders,
                            double* f, double* dfdu, double* dfdx) const {
  if (dfdu != nullptr) {
    return dfdx != nullptr ? EvaluateHerd<true, true>(
                                 evaders_, x, u, num_herders, f, dfdu, dfdx)
                           : EvaluateHerd<true, false>(
                                 evaders_, x, u, num_herders, f, dfdu, dfdx);
  }
  return dfdx != nullptr ? EvaluateHerd<false, true>(evaders_, x, u,
                                                     num_herders, f, dfdu, dfdx)
                         : EvaluateHerd<false, false>(
                               evaders_, x, u, num_herders, f, dfdu, dfdx);
}

}  // namespace herdbench
