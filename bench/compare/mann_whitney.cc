#include "bench/compare/mann_whitney.h"

#include <algorithm>
#include <cmath>

namespace herdbench::compare {
namespace {

// The exact method's size limit on the smaller sample (SciPy's choice).
constexpr int kExactMaxSmallerSample = 8;

/// Number of arrangements of k values of one sample among k + l giving
/// each U = 0 .. k l: the coefficients of the Gaussian binomial
/// [k + l choose k]_q = prod_{i=1..k} (1 - q^(l+i)) / (1 - q^i).
std::vector<double> ExactCounts(int k, int l) {
  std::vector<double> c(1, 1.0);
  for (int i = 1; i <= k; ++i) {
    // Multiply by (1 - q^(l+i)).
    const std::size_t shift = static_cast<std::size_t>(l + i);
    std::vector<double> p(c.size() + shift, 0.0);
    for (std::size_t j = 0; j < c.size(); ++j) {
      p[j] += c[j];
      p[j + shift] -= c[j];
    }
    // Divide by (1 - q^i): q_j = p_j + q_(j-i); the quotient has degree i l.
    const std::size_t degree = static_cast<std::size_t>(i) * l;
    std::vector<double> q(degree + 1, 0.0);
    for (std::size_t j = 0; j <= degree; ++j) {
      q[j] = p[j] + (j >= static_cast<std::size_t>(i) ? q[j - i] : 0.0);
    }
    c = std::move(q);
  }
  return c;
}

double NormalUpperTail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

MannWhitneyResult MannWhitneyU(const std::vector<double>& a_in,
                               const std::vector<double>& b_in) {
  std::vector<double> a, b;
  for (double v : a_in) {
    if (!std::isnan(v)) a.push_back(v);
  }
  for (double v : b_in) {
    if (!std::isnan(v)) b.push_back(v);
  }
  MannWhitneyResult r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  if (r.n_a < 2 || r.n_b < 2) return r;
  r.possible = true;

  double greater = 0, less = 0, ties = 0;
  for (double x : a) {
    for (double y : b) {
      if (y > x) {
        greater += 1;
      } else if (y < x) {
        less += 1;
      } else {
        ties += 1;
      }
    }
  }
  const double nm = static_cast<double>(r.n_a) * r.n_b;
  r.u_b = greater + 0.5 * ties;
  r.cliffs_delta = (greater - less) / nm;
  const double u_a = nm - r.u_b;

  std::vector<double> all = a;
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  double tie_term = 0;  // sum of t^3 - t over groups of equal values
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j] == all[i]) ++j;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }

  const int smaller = std::min(r.n_a, r.n_b);
  if (tie_term == 0 && smaller <= kExactMaxSmallerSample) {
    r.exact = true;
    const std::vector<double> counts =
        ExactCounts(smaller, std::max(r.n_a, r.n_b));
    double total = 0;
    for (double c : counts) total += c;
    // No ties: U is an integer.
    const auto u_min =
        static_cast<std::size_t>(std::lround(std::min(u_a, r.u_b)));
    double below = 0;
    for (std::size_t u = 0; u <= u_min && u < counts.size(); ++u) {
      below += counts[u];
    }
    r.p_value = std::min(1.0, 2.0 * below / total);
    return r;
  }
  const double n = static_cast<double>(r.n_a + r.n_b);
  const double variance = nm / 12.0 * ((n + 1) - tie_term / (n * (n - 1)));
  if (!(variance > 0)) {
    r.p_value = 1.0;
    return r;
  }
  const double z =
      (std::max(u_a, r.u_b) - nm / 2.0 - 0.5) / std::sqrt(variance);
  r.p_value = std::min(1.0, std::max(0.0, 2.0 * NormalUpperTail(z)));
  return r;
}

double SmallestTwoSidedPValue(int n, int m) {
  if (n < 1 || m < 1) return 1.0;
  // C(n + m, n) as a product, in doubles (only its size matters here).
  double binomial = 1;
  const int k = std::min(n, m);
  for (int i = 1; i <= k; ++i) {
    binomial = binomial * (n + m - k + i) / i;
  }
  return std::min(1.0, 2.0 / binomial);
}

int RepetitionsNeededPerSide(double alpha) {
  for (int k = 1; k <= 1000; ++k) {
    if (SmallestTwoSidedPValue(k, k) < alpha) return k;
  }
  return 0;
}

}  // namespace herdbench::compare
