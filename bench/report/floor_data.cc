#include "bench/report/floor_data.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "bench/benchmark_names.h"

namespace herdbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// floor/<path>/m:<m>,n:<n> -> path, m, n; false for other names.
bool ParseFloorName(const std::string& name, std::string* path, int* m,
                    int* n) {
  const std::string prefix = bench_names::kFloorFamily;
  if (name.rfind(prefix, 0) != 0) return false;
  const auto slash = name.find('/', prefix.size());
  if (slash == std::string::npos) return false;
  if (std::sscanf(name.c_str() + slash, "/m:%d,n:%d", m, n) != 2) return false;
  *path = name.substr(prefix.size(), slash - prefix.size());
  return true;
}

}  // namespace

double FloorSeconds(const ResultsIndex& index, int m, int n,
                    std::string* path) {
  double best = kNaN;
  if (path != nullptr) path->clear();
  for (const std::string& name : index.WithPrefix(bench_names::kFloorFamily)) {
    std::string p;
    int fm = 0, fn = 0;
    if (!ParseFloorName(name, &p, &fm, &fn) || fm != m || fn != n ||
        p == bench_names::kFloorEvaluationPath) {
      continue;
    }
    const BenchmarkSummary& s = index.Get(name);
    if (!s.ok || !(s.real_time_s > 0)) continue;
    if (std::isnan(best) || s.real_time_s < best) {
      best = s.real_time_s;
      if (path != nullptr) *path = p;
    }
  }
  return best;
}

std::vector<std::string> FloorPaths(const ResultsIndex& index) {
  std::vector<std::string> out;
  bool evaluation = false;
  for (const std::string& name : index.WithPrefix(bench_names::kFloorFamily)) {
    std::string p;
    int m = 0, n = 0;
    if (!ParseFloorName(name, &p, &m, &n)) continue;
    if (p == bench_names::kFloorEvaluationPath) {
      evaluation = true;
      continue;
    }
    bool seen = false;
    for (const std::string& q : out) seen = seen || q == p;
    if (!seen) out.push_back(p);
  }
  if (evaluation) out.insert(out.begin(), bench_names::kFloorEvaluationPath);
  return out;
}

std::vector<std::pair<int, int>> FloorSizes(const ResultsIndex& index) {
  std::set<std::pair<int, int>> square, wide;
  for (const std::string& name : index.WithPrefix(bench_names::kFloorFamily)) {
    std::string p;
    int m = 0, n = 0;
    if (!ParseFloorName(name, &p, &m, &n)) continue;
    (m == n ? square : wide).insert({m, n});
  }
  std::vector<std::pair<int, int>> out(square.begin(), square.end());
  out.insert(out.end(), wide.begin(), wide.end());
  return out;
}

double PerIterationSeconds(const BenchmarkSummary& s) {
  if (!s.ok) return kNaN;
  const double tau = s.Get(bench_names::counter::kTauMean);
  double k = s.Get(bench_names::counter::kKMean);
  if (std::isnan(k)) k = s.Get(bench_names::counter::kSolverIterations);
  if (std::isnan(tau) || !(k > 0)) return kNaN;
  return tau / k;
}

}  // namespace herdbench::report
