#pragma once

// "How close to the best anyone got" on problems that may have no root
// (qpbenchmark's cost-error analogue for root finding): per problem the
// best returned ||h||_2 over the compared entries, and per entry the share
// of problems where it returned ||h||_2 <= kNearBestFactor x max(best,
// tolerance). The tolerance floor makes every converged solve near the
// best (a root is a root), so on problems with a root this is the success
// rate and on problems without one it says who found the best
// least-squares point.

#include <vector>

namespace herdbench::report {

inline constexpr double kNearBestFactor = 1.1;

struct NearBestShare {
  int problems = 0;  ///< problems compared (the columns of `residuals`)
  int near = 0;      ///< of them within the factor
  double share = 0;  ///< near / problems (0 when there are none)
};

/// residuals[e][p]: entry e's returned ||h||_2 on problem p; every row has
/// the same length. A non-finite value (not measurable) is never near and
/// never the best. One share per entry.
std::vector<NearBestShare> NearBestShares(
    const std::vector<std::vector<double>>& residuals, double tolerance,
    double factor = kNearBestFactor);

}  // namespace herdbench::report
