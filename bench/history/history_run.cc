#include "bench/history/history_run.h"

#include <cctype>
#include <filesystem>
#include <tuple>

#include "bench/results/run_coverage.h"

namespace herdbench::history {
namespace {

/// The context keys that say how the suite was run, in display order.
constexpr const char* kSetupKeys[] = {
    "suite_mode",       "suite_repetitions", "suite_closed_loop_repetitions",
    "suite_min_time_s", "replay_stride",     "iteration_cap",
    "suite_version"};

bool IsLeap(long long year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int DaysInMonth(long long year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30,
                                  31, 31, 30, 31, 30, 31};
  return month == 2 && IsLeap(year) ? 29 : kDays[month - 1];
}

/// Days from 1970-01-01 to the first day of `year` (year >= 1970).
long long DaysBeforeYear(long long year) {
  long long days = 0;
  for (long long y = 1970; y < year; ++y) days += IsLeap(y) ? 366 : 365;
  return days;
}

/// Reads `count` digits at `pos` into `value`; advances `pos`.
bool Digits(const std::string& text, std::size_t& pos, int count, int& value) {
  value = 0;
  for (int i = 0; i < count; ++i, ++pos) {
    if (pos >= text.size() ||
        !std::isdigit(static_cast<unsigned char>(text[pos]))) {
      return false;
    }
    value = value * 10 + (text[pos] - '0');
  }
  return true;
}

bool Expect(const std::string& text, std::size_t& pos, char c) {
  if (pos >= text.size() || text[pos] != c) return false;
  ++pos;
  return true;
}

}  // namespace

bool ParseContextDate(const std::string& text, long long* utc_seconds) {
  std::size_t pos = 0;
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!Digits(text, pos, 4, year) || !Expect(text, pos, '-') ||
      !Digits(text, pos, 2, month) || !Expect(text, pos, '-') ||
      !Digits(text, pos, 2, day)) {
    return false;
  }
  if (pos >= text.size() || (text[pos] != 'T' && text[pos] != ' ')) {
    return false;
  }
  ++pos;
  if (!Digits(text, pos, 2, hour) || !Expect(text, pos, ':') ||
      !Digits(text, pos, 2, minute) || !Expect(text, pos, ':') ||
      !Digits(text, pos, 2, second)) {
    return false;
  }
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    int digit = 0;
    if (!Digits(text, pos, 1, digit)) return false;
    while (pos < text.size() &&
           std::isdigit(static_cast<unsigned char>(text[pos]))) {
      ++pos;
    }
  }
  int offset_minutes = 0;
  if (pos < text.size() && text[pos] == 'Z') {
    ++pos;
  } else if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
    const int sign = text[pos] == '-' ? -1 : 1;
    ++pos;
    int oh = 0, om = 0;
    if (!Digits(text, pos, 2, oh)) return false;
    if (pos < text.size() && text[pos] == ':') ++pos;
    if (!Digits(text, pos, 2, om) || oh > 23 || om > 59) return false;
    offset_minutes = sign * (oh * 60 + om);
  }
  if (pos != text.size()) return false;
  if (year < 1970 || month < 1 || month > 12 || day < 1 ||
      day > DaysInMonth(year, month) || hour > 23 || minute > 59 ||
      second > 60) {
    return false;
  }
  long long days = DaysBeforeYear(year);
  for (int m = 1; m < month; ++m) days += DaysInMonth(year, m);
  days += day - 1;
  *utc_seconds = ((days * 24 + hour) * 60 + minute) * 60LL + second -
                 offset_minutes * 60LL;
  return true;
}

HistoryRun DescribeRun(const results::BenchmarkResults& results,
                       const std::string& path) {
  HistoryRun run;
  run.path = path;
  run.file = std::filesystem::path(path).filename().string();
  run.commit = results.Context("herdbench_commit", "unknown");
  run.date = results.Context("date");
  if (run.date.empty()) {
    throw results::ResultsError(path, "context.date",
                                "missing; expected the run's date and time "
                                "(ISO 8601, as Google Benchmark writes it)");
  }
  if (!ParseContextDate(run.date, &run.date_utc_s)) {
    throw results::ResultsError(path, "context.date",
                                "expected an ISO 8601 date and time such as "
                                "2026-12-22T11:26:32+00:00, got '" +
                                    run.date + "'");
  }
  run.kind = results.Context("suite_mode", "unknown mode");
  const std::string shard = results.Context("shard_index");
  if (!shard.empty()) {
    run.kind += ", shard " + shard + "/" + results.Context("shard_count", "?");
  }
  const std::string merged = results.Context("merged_from_shards");
  if (!merged.empty()) run.kind += ", merged from " + merged + " shards";
  std::string filter = results::RunFilter(results);
  if (filter.empty()) filter = results.Context("shard_filter");
  if (!filter.empty()) run.kind += ", filtered: " + filter;
  for (const char* key : kSetupKeys) {
    const auto it = results.context.find(key);
    if (it == results.context.end()) continue;
    run.setup +=
        (run.setup.empty() ? "" : ", ") + std::string(key) + " " + it->second;
  }
  run.benchmarks = static_cast<int>(results.BaseNames().size());
  return run;
}

bool RunsInOrder(const HistoryRun& a, const HistoryRun& b) {
  return std::tie(a.date_utc_s, a.commit, a.file, a.path) <
         std::tie(b.date_utc_s, b.commit, b.file, b.path);
}

}  // namespace herdbench::history
