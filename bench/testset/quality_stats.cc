#include "bench/testset/quality_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace herdbench::testset {
namespace {

void AddFinite(double v, std::vector<double>* to) {
  if (std::isfinite(v)) to->push_back(v);
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 *
         (upper + *std::max_element(values.begin(), values.begin() + mid));
}

}  // namespace

void QualityStats::Add(bool solved, double residual_norm, double stationarity,
                       double step_from_start) {
  ++solves_;
  unsolved_ += !solved;
  AddFinite(residual_norm, &residuals_);
  AddFinite(step_from_start, &steps_);
  if (!solved) {
    AddFinite(residual_norm, &residuals_unsolved_);
    AddFinite(stationarity, &stationarity_unsolved_);
  }
}

double QualityStats::sgm_residual() const {
  if (residuals_.empty()) return 0;
  double sum = 0;
  for (const double h : residuals_) sum += std::log(h + kResidualShift);
  return std::exp(sum / static_cast<double>(residuals_.size())) -
         kResidualShift;
}

double QualityStats::median_residual_unsolved() const {
  return Median(residuals_unsolved_);
}
double QualityStats::median_stationarity_unsolved() const {
  return Median(stationarity_unsolved_);
}
double QualityStats::median_step_from_start() const { return Median(steps_); }

}  // namespace herdbench::testset
