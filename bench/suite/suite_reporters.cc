#include "bench/suite/suite_reporters.h"

#include <ostream>

#include <nlohmann/json.hpp>

#include "bench/results/benchmark_results.h"

namespace herdbench::bench {

std::string RunSettingsSummary(
    const std::vector<std::string>& registered_names) {
  // family -> settings -> count, families and settings in first-seen order.
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>>
      families;
  for (const std::string& name : registered_names) {
    const std::string base = results::StripBenchmarkSuffixes(name);
    std::string settings =
        name.size() > base.size() + 1 ? name.substr(base.size() + 1) : "";
    if (settings.empty()) settings = "(defaults)";
    const std::string family = base.substr(0, base.find('/'));
    auto f = families.begin();
    while (f != families.end() && f->first != family) ++f;
    if (f == families.end()) {
      families.push_back({family, {}});
      f = families.end() - 1;
    }
    auto s = f->second.begin();
    while (s != f->second.end() && s->first != settings) ++s;
    if (s == f->second.end()) {
      f->second.emplace_back(settings, 1);
    } else {
      ++s->second;
    }
  }
  std::string text;
  for (const auto& [family, settings] : families) {
    text += (text.empty() ? "" : "; ") + family + ":";
    for (std::size_t i = 0; i < settings.size(); ++i) {
      text += std::string(i == 0 ? " " : ", ") + settings[i].first + " (" +
              std::to_string(settings[i].second) + ")";
    }
  }
  return text;
}

benchmark::BenchmarkReporter::Run WithoutRunSettings(
    const benchmark::BenchmarkReporter::Run& run) {
  benchmark::BenchmarkReporter::Run out = run;
  out.run_name.min_time.clear();
  out.run_name.iterations.clear();
  out.run_name.repetitions.clear();
  out.run_name.time_type.clear();
  out.run_name.threads.clear();
  return out;
}

void SuiteJsonReporter::ReportRuns(const std::vector<Run>& runs) {
  std::vector<Run> ran;
  ran.reserve(runs.size());
  for (const Run& run : runs) {
    Run renamed = WithoutRunSettings(run);
    // Repetitions and aggregates of one benchmark come one after another.
    std::string name = renamed.run_name.str();
    if (name != last_name_) {
      ++benchmarks_;
      last_name_ = name;
    }
    if (!run.error_occurred) {
      ran.push_back(std::move(renamed));
    } else if (skipped_.empty() || skipped_.back().name != name) {
      // One element per benchmark, even when every repetition failed.
      skipped_.push_back({std::move(name), run.error_message, benchmarks_ - 1});
    }
  }
  if (!ran.empty()) benchmark::JSONReporter::ReportRuns(ran);
}

void SuiteJsonReporter::Finalize() {
  // JSONReporter::Finalize would close the document after "benchmarks".
  const auto quoted = [](const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false,
                                     nlohmann::json::error_handler_t::replace);
  };
  std::ostream& out = GetOutputStream();
  out << "\n  ],\n  \"skipped\": [";
  for (std::size_t i = 0; i < skipped_.size(); ++i) {
    out << (i == 0 ? "\n" : ",\n")
        << "    {\"name\": " << quoted(skipped_[i].name)
        << ", \"error_message\": " << quoted(skipped_[i].error_message)
        << ", \"position\": " << skipped_[i].position << "}";
  }
  out << (skipped_.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

void SuiteConsoleReporter::ReportRuns(const std::vector<Run>& runs) {
  std::vector<Run> renamed;
  renamed.reserve(runs.size());
  for (const Run& run : runs) renamed.push_back(WithoutRunSettings(run));
  benchmark::ConsoleReporter::ReportRuns(renamed);
}

}  // namespace herdbench::bench
