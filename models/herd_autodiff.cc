// HerdEvaluator's autodiff path: forward-mode Ceres Jets over chunks of the
// differentiated vector, running the very same templated model code
// (EvaderVelocity) as the double evaluation.
#include <ceres/jet.h>

#include <cmath>
#include <vector>

#include <herdbench/models/evader_velocity.h>
#include <herdbench/models/herd_evaluator.h>

namespace herdbench {
namespace {

constexpr int kChunk = 4;
using Jet = ceres::Jet<double, kChunk>;

}  // namespace

bool IsJacobianMethodAvailable(JacobianMethod) { return true; }

bool HerdEvaluator::EvaluateAutoDiff(const double* x, const double* u,
                                     double* f, double* dfdu, double* dfdx) {
  const int m = num_evaders();
  const int n = num_herders_;
  const int rows = kDim * m;
  // Jet buffers are thread_local so the evaluator's scratch stays untyped;
  // they grow once to the largest herd seen on this thread.
  thread_local std::vector<Jet> xj, uj, fj;
  xj.resize(rows);
  uj.resize(kDim * n);
  fj.resize(rows);
  for (int r = 0; r < rows; ++r) xj[r] = Jet(x[r]);
  for (int k = 0; k < kDim * n; ++k) uj[k] = Jet(u[k]);
  bool finite = true;
  auto run = [&]() {
    for (int j = 0; j < m; ++j) {
      EvaderVelocity(herd_.evader(j), flags_[j] != 0, xj.data() + j * kDim,
                     uj.data(), n, fj.data() + j * kDim);
    }
  };
  auto differentiate = [&](std::vector<Jet>& z, int size, double* jac) {
    for (int start = 0; start < size; start += kChunk) {
      const int len = std::min(kChunk, size - start);
      for (int k = 0; k < len; ++k) z[start + k].v[k] = 1.0;
      run();
      for (int k = 0; k < len; ++k) {
        z[start + k].v[k] = 0.0;
        for (int r = 0; r < rows; ++r) {
          jac[(start + k) * rows + r] = fj[r].v[k];
          finite = finite && std::isfinite(fj[r].v[k]);
        }
      }
    }
  };
  if (dfdu != nullptr) differentiate(uj, kDim * n, dfdu);
  if (dfdx != nullptr) differentiate(xj, rows, dfdx);
  if (dfdu == nullptr && dfdx == nullptr) run();
  for (int r = 0; r < rows; ++r) {
    f[r] = fj[r].a;
    finite = finite && std::isfinite(f[r]);
  }
  return finite;
}

}  // namespace herdbench
