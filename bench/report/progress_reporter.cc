#include "bench/report/progress_reporter.h"

#include <algorithm>
#include <string>
#include <vector>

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

ProgressReporter::ProgressReporter(int total, std::FILE* out)
    : total_(total), out_(out), start_(std::chrono::steady_clock::now()) {}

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
  if (runs.empty()) return;
  // One call per benchmark: its repetitions, then its aggregates.
  std::vector<double> times;
  const Run* last = nullptr;
  std::string error;
  for (const Run& r : runs) {
    if (r.run_type != Run::RT_Iteration) continue;
    if (r.error_occurred) {
      error = r.error_message;
      continue;
    }
    times.push_back(r.GetAdjustedRealTime());
    last = &r;
  }
  ++done_;
  const double elapsed = std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - start_)
                             .count();
  std::string name = runs.front().run_name.function_name;
  if (total_ > 0) {
    std::fprintf(out_, "[%4d/%d %6.0fs] %-58s", done_, total_, elapsed,
                 name.c_str());
  } else {
    std::fprintf(out_, "[%4d %6.0fs] %-58s", done_, elapsed, name.c_str());
  }
  if (last == nullptr) {
    ++errors_;
    std::fprintf(out_, " ERROR: %s\n", error.c_str());
  } else {
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];
    std::fprintf(out_, " %10.4g %s", median, UnitName(last->time_unit));
    for (const char* key : {"success", "success_rate", "k_mean", "solver_iterations"}) {
      const auto it = last->counters.find(key);
      if (it != last->counters.end()) {
        std::fprintf(out_, "  %s=%.4g", key, it->second.value);
      }
    }
    std::fprintf(out_, "\n");
  }
  std::fflush(out_);
}

void ProgressReporter::Finalize() {
  const double elapsed = std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - start_)
                             .count();
  std::fprintf(out_, "herdbench run: %d benchmarks in %.0f s, %d with errors\n",
               done_, elapsed, errors_);
  std::fflush(out_);
}

}  // namespace herdbench::report
