#include "bench/shard/shard_costs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "bench/results/run_coverage.h"
#include "bench/shard/file_names.h"

namespace herdbench::bench {
namespace {

namespace fs = std::filesystem;

struct Timing {
  double iteration_s = 0;   // mean real time of one iteration
  double repetition_s = 0;  // mean iterations x real time
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string FamilyOf(const std::string& name) {
  return name.substr(0, name.find('/'));
}

/// The number after "/<key>:" in an instance name, or `fallback`.
double SuffixValue(const std::string& name, const std::string& key,
                   double fallback) {
  const std::string marker = "/" + key + ":";
  const auto pos = name.find(marker);
  if (pos == std::string::npos) return fallback;
  try {
    return std::stod(name.substr(pos + marker.size()));
  } catch (const std::exception&) {
    return fallback;
  }
}

int ContextInt(const results::BenchmarkResults& r, const std::string& key) {
  try {
    const int v = std::stoi(r.Context(key, "1"));
    return v >= 1 ? v : 1;
  } catch (const std::exception&) {
    return 1;
  }
}

}  // namespace

std::string FindCostFile(const std::string& machine_dir, bool quick) {
  std::vector<std::string> same, other;
  std::error_code ec;
  for (fs::directory_iterator it(machine_dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file(ec) || !IsResultsFileName(name)) {
      continue;
    }
    const bool is_quick = name.size() > 11 && name.compare(name.size() - 11, 11,
                                                           "-quick.json") == 0;
    (is_quick == quick ? same : other).push_back(name);
  }
  // Newest first; a file whose context says it is not a whole run (named
  // by hand, or unreadable) is passed over.
  for (std::vector<std::string>* names : {&same, &other}) {
    std::sort(names->rbegin(), names->rend());
    for (const std::string& name : *names) {
      const std::string path = (fs::path(machine_dir) / name).string();
      try {
        if (results::WhyNotAWholeRun(results::LoadBenchmarkResults(path))
                .empty()) {
          return path;
        }
      } catch (const results::ResultsError&) {
      }
    }
  }
  return "";
}

void CheckCostSource(const results::BenchmarkResults& source) {
  const std::string why_not = results::WhyNotAWholeRun(source);
  if (!why_not.empty()) {
    throw std::invalid_argument(
        "--shard-costs: " + source.source + " is " + why_not +
        "; shard costs come from a whole run of the suite (a results file "
        "of `herdbench run` without --filter or --shard, or a merge)");
  }
}

std::vector<double> EstimateCosts(
    const std::vector<std::string>& instance_names,
    const results::BenchmarkResults* source, int replay_stride) {
  std::map<std::string, Timing> timing;  // by base name
  std::map<std::string, std::vector<double>> family_repetitions;
  std::vector<double> all_repetitions;
  double stride_ratio = 1;
  if (source != nullptr) {
    stride_ratio = static_cast<double>(ContextInt(*source, "replay_stride")) /
                   std::max(1, replay_stride);
    for (const std::string& base : source->BaseNames()) {
      double iteration_sum = 0, repetition_sum = 0;
      int n = 0;
      for (const results::BenchmarkEntry* e : source->Repetitions(base)) {
        const double rep = e->iterations * e->real_time_s;
        if (!std::isfinite(rep) || !std::isfinite(e->real_time_s)) continue;
        iteration_sum += e->real_time_s;
        repetition_sum += rep;
        ++n;
      }
      if (n == 0) continue;
      Timing t{iteration_sum / n, repetition_sum / n};
      if (FamilyOf(base) == "replay") {
        t.iteration_s *= stride_ratio;
        t.repetition_s *= stride_ratio;
      }
      timing[base] = t;
      family_repetitions[FamilyOf(base)].push_back(t.repetition_s);
      all_repetitions.push_back(t.repetition_s);
    }
  }
  std::map<std::string, double> family_median;
  for (const auto& [family, values] : family_repetitions) {
    family_median[family] = Median(values);
  }
  const double overall =
      all_repetitions.empty() ? 1.0 : Median(all_repetitions);

  std::vector<double> costs;
  costs.reserve(instance_names.size());
  for (const std::string& name : instance_names) {
    const double repeats = std::max(1.0, SuffixValue(name, "repeats", 1));
    const double min_time = SuffixValue(name, "min_time", 0);
    double per_repetition;
    const auto found = timing.find(results::StripBenchmarkSuffixes(name));
    if (found != timing.end()) {
      const Timing& t = found->second;
      per_repetition = min_time > 0
                           ? std::max(min_time, t.iteration_s) + t.iteration_s
                           : t.repetition_s;
    } else {
      const auto family = family_median.find(FamilyOf(name));
      per_repetition = family != family_median.end() ? family->second : overall;
      per_repetition = std::max(per_repetition, min_time);
    }
    costs.push_back(std::max(kMinimumCost, per_repetition * repeats));
  }
  return costs;
}

}  // namespace herdbench::bench
