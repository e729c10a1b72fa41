#include "apps/progress_reporter.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "apps/progress_line.h"
#include "bench/suite/suite_reporters.h"

namespace herdbench::report {
namespace {

const char* UnitName(benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond:
      return "ns";
    case benchmark::kMicrosecond:
      return "us";
    case benchmark::kMillisecond:
      return "ms";
    case benchmark::kSecond:
      return "s";
  }
  return "?";
}

}  // namespace

ProgressReporter::ProgressReporter(int total, std::FILE* out,
                                   std::map<std::string, double> costs)
    : total_(total),
      costs_(std::move(costs)),
      out_(out),
      start_(std::chrono::steady_clock::now()) {
  for (const auto& [name, cost] : costs_) total_cost_ += cost;
}

bool ProgressReporter::ReportContext(const Context& context) {
  if (total_ > 0) {
    std::fprintf(out_, "herdbench run: %d benchmarks", total_);
  } else {
    std::fprintf(out_, "herdbench run: filtered benchmarks");
  }
  std::fprintf(out_, " on %d CPUs at %.0f MHz\n", context.cpu_info.num_cpus,
               context.cpu_info.cycles_per_second / 1e6);
  std::fflush(out_);
  start_ = std::chrono::steady_clock::now();
  return true;
}

void ProgressReporter::ReportRuns(const std::vector<Run>& runs) {
  // Google Benchmark 1.7.1 calls this once per repetition and once more
  // with the aggregates; a benchmark is done after its last repetition.
  for (const Run& r : runs) {
    if (r.run_type != Run::RT_Iteration) continue;
    if (r.error_occurred) {
      error_ = r.error_message;
    } else {
      times_.push_back(r.GetAdjustedRealTime());
      last_ = r;
      has_last_ = true;
    }
    if (r.repetition_index + 1 < r.repetitions) continue;
    ++done_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    const std::string name = bench::WithoutRunSettings(r).run_name.str();
    // By expected cost when every benchmark has one, else by count.
    const auto cost = costs_.find(name);
    if (cost != costs_.end() && static_cast<int>(costs_.size()) == total_) {
      done_cost_ += cost->second;
    } else {
      total_cost_ = 0;
    }
    const double fraction = total_cost_ > 0
                                ? std::min(1.0, done_cost_ / total_cost_)
                            : total_ > 0 ? static_cast<double>(done_) / total_
                                         : 0.0;
    std::fprintf(out_, "%s %-58s",
                 cli::ProgressStamp(done_, total_, elapsed, fraction).c_str(),
                 name.c_str());
    if (!has_last_) {
      ++errors_;
      std::fprintf(out_, " ERROR: %s\n", error_.c_str());
    } else {
      std::sort(times_.begin(), times_.end());
      std::fprintf(out_, " %10.4g %s", times_[times_.size() / 2],
                   UnitName(last_.time_unit));
      for (const char* key :
           {"success", "success_rate", "k_mean", "solver_iterations"}) {
        const auto it = last_.counters.find(key);
        if (it != last_.counters.end()) {
          std::fprintf(out_, "  %s=%.4g", key, it->second.value);
        }
      }
      std::fprintf(out_, "\n");
    }
    std::fflush(out_);
    times_.clear();
    error_.clear();
    has_last_ = false;
  }
}

void ProgressReporter::Finalize() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  std::fprintf(out_, "herdbench run: %d benchmarks in %.0f s, %d with errors\n",
               done_, elapsed, errors_);
  std::fflush(out_);
}

}  // namespace herdbench::report
