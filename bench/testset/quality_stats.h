#pragma once

// Summary of the returned points' quality over a group of solves (the test
// set's problems, a replay's samples): the SGM of ||h||_2 and medians of
// the residual and stationarity where no root was reached and of the
// distance from the start (solvers/solution_quality.h). One definition for
// every family that reports them.

#include <vector>

namespace herdbench::testset {

/// Shift of the SGM of the returned ||h||_2 (m/s): the high accuracy
/// level's tolerance, so residuals below it count as equally good.
inline constexpr double kResidualShift = 1e-6;

class QualityStats {
 public:
  /// One solve. Non-finite values (not measurable) are left out of the
  /// statistic they belong to.
  void Add(bool solved, double residual_norm, double stationarity,
           double step_from_start);

  /// exp(mean(log(h + s))) - s with s = kResidualShift; 0 when no residual
  /// was measured.
  double sgm_residual() const;
  /// Medians; NaN when there is no value (e.g. nothing unsolved).
  double median_residual_unsolved() const;
  double median_stationarity_unsolved() const;
  double median_step_from_start() const;
  /// Solves added, and of them not solved.
  int solves() const { return solves_; }
  int unsolved() const { return unsolved_; }

 private:
  std::vector<double> residuals_, residuals_unsolved_, stationarity_unsolved_,
      steps_;
  int solves_ = 0, unsolved_ = 0;
};

}  // namespace herdbench::testset
