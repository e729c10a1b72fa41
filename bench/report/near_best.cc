#include "bench/report/near_best.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace herdbench::report {

std::vector<NearBestShare> NearBestShares(
    const std::vector<std::vector<double>>& residuals, double tolerance,
    double factor) {
  std::vector<NearBestShare> out(residuals.size());
  if (residuals.empty()) return out;
  const std::size_t problems = residuals.front().size();
  for (const auto& row : residuals) {
    if (row.size() != problems) {
      throw std::invalid_argument(
          "NearBestShares: every entry needs one residual per problem");
    }
  }
  for (std::size_t p = 0; p < problems; ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& row : residuals) {
      if (std::isfinite(row[p])) best = std::min(best, row[p]);
    }
    const double bound = factor * std::max(best, tolerance);
    for (std::size_t e = 0; e < residuals.size(); ++e) {
      out[e].near += std::isfinite(residuals[e][p]) && residuals[e][p] <= bound;
    }
  }
  for (NearBestShare& s : out) {
    s.problems = static_cast<int>(problems);
    s.share = problems > 0 ? static_cast<double>(s.near) / problems : 0.0;
  }
  return out;
}

}  // namespace herdbench::report
