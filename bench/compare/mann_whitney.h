#pragma once

// The two-sided Mann–Whitney U test (Wilcoxon rank-sum test) over two
// independent samples, and Cliff's delta as its effect size. Used by
// `herdbench compare` on per-repetition wall times.
//
// Method, chosen as SciPy's mannwhitneyu(method="auto") chooses it so that
// p-values agree with Google Benchmark's compare.py:
//  - exact null distribution of U when there are no ties and the smaller
//    sample has at most 8 values: p = min(1, 2 P(U <= min(U_a, U_b)));
//  - otherwise the normal approximation with tie correction and continuity
//    correction: z = (max(U_a, U_b) - n m / 2 - 1/2) / sigma,
//    sigma^2 = n m / 12 ((N + 1) - sum(t^3 - t) / (N (N - 1))), N = n + m,
//    t the size of each group of tied values; p = min(1, 2 (1 - Phi(z))).
//    When every value is tied (sigma = 0), p = 1.

#include <vector>

namespace herdbench::compare {

struct MannWhitneyResult {
  /// False when either sample has fewer than 2 values (after dropping NaN):
  /// then only the sizes are set.
  bool possible = false;
  int n_a = 0, n_b = 0;  ///< sample sizes used (NaN values dropped)
  /// U of sample b: #(b > a) + #(b == a) / 2 over all n_a n_b pairs.
  double u_b = 0;
  double p_value = 1;  ///< two-sided
  bool exact = false;  ///< exact null distribution (else normal approx.)
  /// Cliff's delta (#(b > a) - #(b < a)) / (n_a n_b), in [-1, 1]; positive
  /// when b tends to be larger. Equal to the rank-biserial correlation.
  double cliffs_delta = 0;
};

/// Tests whether samples `a` and `b` come from the same distribution. NaN
/// values are dropped; infinities are ordinary (largest or smallest) values.
MannWhitneyResult MannWhitneyU(const std::vector<double>& a,
                               const std::vector<double>& b);

/// The smallest two-sided p-value the test can give for samples of n and m
/// distinct values (complete separation): min(1, 2 / C(n + m, n)).
double SmallestTwoSidedPValue(int n, int m);

/// The smallest k such that k vs k repetitions can reach p < alpha
/// (4 for alpha = 0.05); 0 if none up to 1000.
int RepetitionsNeededPerSide(double alpha);

}  // namespace herdbench::compare
