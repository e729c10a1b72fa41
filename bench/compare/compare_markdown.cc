#include "bench/compare/compare_markdown.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace herdbench::compare {
namespace {

std::string Printf(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string Count(int n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

/// Table cell text: '|' escaped, line breaks folded.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

int Rank(Verdict v) {
  switch (v) {
    case Verdict::kRegression:
      return 0;
    case Verdict::kWarning:
      return 1;
    case Verdict::kNotAvailable:
      return 2;
    case Verdict::kImprovement:
      return 3;
    case Verdict::kNewData:
      return 4;
    case Verdict::kReported:
      return 5;
    case Verdict::kUnchanged:
      return 6;
  }
  return 7;
}

const char* Label(Verdict v) {
  switch (v) {
    case Verdict::kRegression:
      return "**regression**";
    case Verdict::kImprovement:
      return "improvement";
    case Verdict::kWarning:
      return "warning";
    case Verdict::kNotAvailable:
      return "n/a";
    case Verdict::kNewData:
      return "new data";
    case Verdict::kReported:
      return "reported";
    case Verdict::kUnchanged:
      return "unchanged";
  }
  return "";
}

std::string Describe(const std::string& source, const std::string& setup) {
  return "`" + source + "`" + (setup.empty() ? "" : " (" + setup + ")");
}

void List(const char* title, const std::vector<std::string>& names,
          std::string& out) {
  if (names.empty()) return;
  out += std::string("\n") + title + ":\n\n";
  for (const std::string& name : names) out += "- `" + name + "`\n";
}

}  // namespace

std::string VerdictLine(const ComparisonResult& r) {
  const int regressions = r.Count(Verdict::kRegression);
  std::string line = std::string("compare: ") + (r.failed() ? "FAIL" : "PASS") +
                     " — " + Count(regressions, "regression", "regressions");
  if (regressions > 0) {
    std::string parts;
    const std::pair<Gate, const char*> gates[] = {
        {Gate::kDeterministic, "deterministic"},
        {Gate::kInstructions, "instructions"},
        {Gate::kErrored, "errored"},
        {Gate::kMissing, "missing"}};
    for (const auto& [gate, name] : gates) {
      const int n = r.Regressions(gate);
      if (n == 0) continue;
      parts += (parts.empty() ? "" : ", ") + std::string(name) + " " +
               std::to_string(n);
    }
    line += " (" + parts + ")";
  }
  line += ", " +
          Count(r.Count(Verdict::kImprovement), "improvement", "improvements") +
          ", " + std::to_string(r.added.size()) + " new, " +
          std::to_string(r.removed.size()) + " removed, " +
          std::to_string(r.matched) + " matched";
  std::string extras;
  auto extra = [&extras](int n, const std::string& text) {
    if (n > 0) extras += (extras.empty() ? "" : ", ") + text;
  };
  const int warnings = r.Count(Verdict::kWarning);
  extra(warnings, Count(warnings, "warning", "warnings"));
  const int na = r.Count(Verdict::kNotAvailable);
  extra(na, std::to_string(na) + " n/a");
  const int recovered = r.Count(Verdict::kNewData);
  extra(recovered, std::to_string(recovered) + " newly working");
  if (!extras.empty()) line += "; " + extras;
  return line;
}

std::string RenderComparisonMarkdown(const ComparisonResult& r,
                                     const CompareOptions& options) {
  std::string out = "## herdbench compare\n\n";
  out += "- baseline: " + Describe(r.baseline_source, r.baseline_setup) + "\n";
  out += "- current: " + Describe(r.current_source, r.current_setup) + "\n";
  out +=
      "- gates: deterministic counters (exact; means within a relative "
      "1e-9; final_error_max within " +
      Printf("%g", options.final_error_tolerance) +
      " m); instructions (threshold " +
      Printf("%g", 100 * options.threshold_instructions) +
      " %); a benchmark that stopped working; missing data (more than " +
      Printf("%g", 100 * kMissingShare) +
      " % of the baseline's benchmarks, or a gated counter null or absent" +
      (options.allow_missing ? ": accepted, --allow-missing" : "") +
      "). Wall time is reported only: median change, two-sided Mann–Whitney U "
      "test (alpha " +
      Printf("%g", options.alpha) +
      ") and Cliff's delta (positive = current slower).\n";
  for (const std::string& w : r.warnings) {
    out += "\n**Warning:** " + w + ".\n";
  }

  std::vector<const ComparisonRow*> shown;
  for (const ComparisonRow& row : r.rows) {
    if (options.all || row.verdict != Verdict::kUnchanged) {
      shown.push_back(&row);
    }
  }
  std::stable_sort(shown.begin(), shown.end(),
                   [](const ComparisonRow* a, const ComparisonRow* b) {
                     return Rank(a->verdict) < Rank(b->verdict);
                   });
  out += "\n";
  if (shown.empty()) {
    out +=
        "No regression, improvement or warning, and no significant "
        "wall-time change.\n";
  } else {
    out += "| benchmark | metric | baseline | current | change | verdict |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const ComparisonRow* row : shown) {
      std::string verdict = Label(row->verdict);
      if (!row->note.empty()) verdict += ": " + row->note;
      out += "| " + Cell(row->benchmark) + " | " + Cell(row->metric) + " | " +
             Cell(row->baseline) + " | " + Cell(row->current) + " | " +
             Cell(row->change) + " | " + Cell(verdict) + " |\n";
    }
  }

  int wall = r.wall_time_unchanged_not_kept, significant = 0;
  for (const ComparisonRow& row : r.rows) {
    if (row.gate != Gate::kWallTime) continue;
    ++wall;
    significant += row.verdict == Verdict::kReported;
  }
  out += "\nWall time: " + std::to_string(significant) + " of " +
         std::to_string(wall) + " benchmarks changed at p < " +
         Printf("%g", options.alpha) +
         (options.all ? "; every one is listed."
                      : "; only those are listed (--all lists every one).");
  if (r.underpowered > 0) {
    const int needed = RepetitionsNeededPerSide(options.alpha);
    out += " " + Count(r.underpowered, "benchmark has", "benchmarks have") +
           " too few repetitions for p < " + Printf("%g", options.alpha) +
           " to be reachable";
    if (needed > 0) {
      out += " (at least " + std::to_string(needed) + " per side are needed)";
    }
    out += ".";
  }
  out += "\n";
  List("New benchmarks (current only, not gated)", r.added, out);
  List("Removed benchmarks (baseline only)", r.removed, out);
  out += "\n" + VerdictLine(r) + "\n";
  return out;
}

}  // namespace herdbench::compare
