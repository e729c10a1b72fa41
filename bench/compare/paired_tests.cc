#include "bench/compare/paired_tests.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>

namespace herdbench::compare {
namespace {

constexpr int kExactMaxN = 25;

/// P[W+ <= w] under the null for n distinct ranks 1..n: the number of
/// subsets of {1..n} with sum <= w over 2^n (counts by dynamic programming
/// over the sum, exact in doubles for n <= 25: at most 2^25 subsets).
double ExactLowerTail(int n, double w) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> count(static_cast<std::size_t>(max_sum) + 1, 0.0);
  count[0] = 1.0;
  for (int rank = 1; rank <= n; ++rank) {
    for (int s = max_sum; s >= rank; --s) {
      count[static_cast<std::size_t>(s)] +=
          count[static_cast<std::size_t>(s - rank)];
    }
  }
  double below = 0.0;
  for (int s = 0; s <= max_sum && s <= w + 1e-9; ++s) {
    below += count[static_cast<std::size_t>(s)];
  }
  return below / std::ldexp(1.0, n);
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double McNemarExact(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  const boost::math::binomial_distribution<double> binomial(n, 0.5);
  const double tail = boost::math::cdf(binomial, std::min(b, c));
  return std::min(1.0, 2.0 * tail);
}

WilcoxonResult WilcoxonSignedRank(const std::vector<double>& x,
                                  const std::vector<double>& y) {
  WilcoxonResult out;
  std::vector<double> all, d;
  const std::size_t pairs = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < pairs; ++i) {
    const double diff = x[i] - y[i];
    if (std::isnan(diff)) continue;
    all.push_back(diff);
    if (diff != 0.0) d.push_back(diff);
  }
  out.median_difference = Median(all);
  out.n = static_cast<int>(d.size());
  if (out.n == 0) return out;
  // Mid-ranks of |d|.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::fabs(d[a]) < std::fabs(d[b]);
  });
  std::vector<double> rank(d.size());
  double tie_term = 0.0;  // sum of t^3 - t
  bool ties = false;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() &&
           std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) {
      ++j;
    }
    const double mid = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) ties = true;
    tie_term += t * t * t - t;
    i = j + 1;
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0) out.w_plus += rank[i];
  }
  const double n = out.n;
  const double mean = n * (n + 1) / 4.0;
  if (out.n <= kExactMaxN && !ties) {
    out.exact = true;
    const double lower = ExactLowerTail(out.n, out.w_plus);
    // P[W+ >= w] = P[W+ <= n(n+1)/2 - w] by symmetry.
    const double upper = ExactLowerTail(out.n, n * (n + 1) / 2.0 - out.w_plus);
    out.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
    return out;
  }
  const double variance = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  if (!(variance > 0)) {
    out.p_value = 1.0;
    return out;
  }
  const double z = (out.w_plus - mean) / std::sqrt(variance);
  const boost::math::normal_distribution<double> normal;
  out.p_value = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(
                                        normal, std::fabs(z))));
  return out;
}

std::vector<double> HolmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m, 1.0);
  double running = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double scaled =
        std::min(1.0, static_cast<double>(m - i) * p[order[i]]);
    running = std::max(running, scaled);
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace herdbench::compare
