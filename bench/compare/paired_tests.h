#pragma once

// Paired tests for verdicts between two entries (backend × profile) that
// ran the same problems, and Holm's correction over the comparisons of one
// ranking. α = 0.05 throughout the report.
//
//  - McNemarExact: success on the same problems. Only the discordant pairs
//    count: b = problems A solved and B did not, c = the reverse. Under the
//    null both are equally likely, so p = min(1, 2 P[Binom(b + c, 1/2) <=
//    min(b, c)]); b + c = 0 gives p = 1.
//  - WilcoxonSignedRank: time (or any paired quantity) on the problems both
//    solved. Differences d_i = x_i − y_i; zero differences are dropped (the
//    "wilcox" convention); the |d_i| are ranked with mid-ranks for ties;
//    W+ = sum of the ranks of positive d_i. With n <= 25 non-zero
//    differences and no tied |d_i| the exact null distribution of W+ is
//    used, p = min(1, 2 min(P[W+ <= w], P[W+ >= w])); otherwise the normal
//    approximation without continuity correction, mean n(n + 1)/4, variance
//    n(n + 1)(2n + 1)/24 − sum(t³ − t)/48 over the groups of t tied |d_i|,
//    p = 2 (1 − Φ(|z|)). No non-zero difference: p = 1.
//  - HolmAdjust: Holm's step-down adjusted p-values, in the input's order:
//    sort ascending, p'_(i) = max_{j <= i} min(1, (m − j + 1) p_(j)); a
//    comparison is significant at α when its adjusted p-value is < α.

#include <vector>

namespace herdbench::compare {

inline constexpr double kAlpha = 0.05;

/// Two-sided exact McNemar p-value for b and c discordant pairs (>= 0).
double McNemarExact(int b, int c);

struct WilcoxonResult {
  int n = 0;            ///< non-zero differences used
  double w_plus = 0.0;  ///< sum of the ranks of the positive differences
  double p_value = 1.0;
  bool exact = false;  ///< exact null distribution (else normal)
  /// Median of the differences x − y over the pairs given (zeros included);
  /// NaN when there are none. Its sign says which side is larger.
  double median_difference = 0.0;
};

/// Paired samples of equal length; pairs with a NaN are dropped.
WilcoxonResult WilcoxonSignedRank(const std::vector<double>& x,
                                  const std::vector<double>& y);

/// Holm-adjusted p-values, same order and length as `p`.
std::vector<double> HolmAdjust(const std::vector<double>& p);

}  // namespace herdbench::compare
