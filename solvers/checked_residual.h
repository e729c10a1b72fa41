#pragma once

// The checks every backend makes on the user's residual before handing its
// values to a library, in one place. Internal to the backends (not
// installed): each library's callback protocol differs (what a failure
// returns, whether the point itself is checked), so each backend keeps its
// own reaction and calls EvaluateChecked for the evaluation.

#include <cmath>

#include <Eigen/Core>

#include <herdbench/solvers/residual_function.h>

namespace herdbench::checked_residual {

/// One evaluation of `problem` at x (n unknowns, m equations) into h and J
/// (either may be null: not requested; J is m x n, column-major). True when
/// Evaluate returned true, threw nothing and every requested output is
/// finite. An exception never reaches the library's code: it is a failed
/// evaluation like a false return.
inline bool EvaluateChecked(ResidualFunction& problem, int m, int n,
                            const double* x, double* h, double* J) noexcept {
  try {
    return problem.Evaluate(x, h, J) &&
           (h == nullptr ||
            Eigen::Map<const Eigen::VectorXd>(h, m).allFinite()) &&
           (J == nullptr ||
            Eigen::Map<const Eigen::MatrixXd>(J, m, n).allFinite());
  } catch (...) {
    return false;
  }
}

/// True when the n entries at x are all finite.
inline bool PointIsFinite(const double* x, int n) {
  return Eigen::Map<const Eigen::VectorXd>(x, n).allFinite();
}

/// The residual of one solve for a library that must not be called back
/// after a failure (Ipopt, NLopt): the first failed evaluation (see
/// EvaluateChecked) is recorded and every later call answers false without
/// calling the problem. Keeps the last point whose residual evaluated (calls
/// that ask for h). With `refuse_overflowing_norm`, a residual whose squared
/// norm overflows is a failure too (NLopt's SLSQP loops on infinities
/// without calling back otherwise).
class StickyResidual {
 public:
  StickyResidual(int m, int n, bool refuse_overflowing_norm)
      : m_(m),
        n_(n),
        refuse_overflowing_norm_(refuse_overflowing_norm),
        last_good_(n) {}

  /// Starts a solve of `problem` from `start` (the first last-good point).
  void Begin(ResidualFunction& problem, const Eigen::VectorXd& start) {
    problem_ = &problem;
    failed_ = false;
    last_good_ = start;
  }
  /// Ends the solve: later calls fail without calling anything.
  void End() { problem_ = nullptr; }

  /// The library's callback.
  bool operator()(const double* x, double* h, double* J) {
    const bool ok =
        !failed_ && problem_ != nullptr &&
        EvaluateChecked(*problem_, m_, n_, x, h, J) &&
        (!refuse_overflowing_norm_ || h == nullptr ||
         std::isfinite(Eigen::Map<const Eigen::VectorXd>(h, m_).squaredNorm()));
    if (!ok) {
      failed_ = true;
      return false;
    }
    if (h != nullptr) last_good_ = Eigen::Map<const Eigen::VectorXd>(x, n_);
    return true;
  }

  /// True once an evaluation of this solve failed.
  bool failed() const { return failed_; }
  /// The last point whose residual evaluated (the start if none did).
  const Eigen::VectorXd& last_good() const { return last_good_; }

 private:
  ResidualFunction* problem_ = nullptr;
  int m_;
  int n_;
  bool refuse_overflowing_norm_;
  bool failed_ = false;
  Eigen::VectorXd last_good_;
};

}  // namespace herdbench::checked_residual
