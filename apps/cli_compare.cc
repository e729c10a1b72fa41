// `herdbench compare BASELINE.json CURRENT.json [...]`: the CI regression
// gate (bench/compare/compare_results.h). Prints the Markdown report (and
// writes it atomically with --out). Exit 0 when nothing regressed, 1 on a
// regression, 2 on unusable input (unreadable file, not JSON, wrong schema,
// nothing matched; the message names the file and what was expected).
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "apps/cli_commands.h"
#include "bench/compare/compare_markdown.h"
#include "bench/compare/compare_results.h"
#include "bench/results/benchmark_results.h"
#include <herdbench/sim/output/atomic_file.h>

namespace herdbench::cli {
namespace {

struct CompareArgs {
  std::string baseline, current, out;
  compare::CompareOptions options;
};

/// A CLI11 check: a finite number in [low, high] ((low, high] when
/// low_open); NaN and infinities are refused. `description` shows in --help.
CLI::Validator FiniteIn(double low, double high, bool low_open,
                        const std::string& description) {
  return CLI::Validator(
      [low, high, low_open, description](std::string& text) -> std::string {
        const std::string expected =
            "expected a finite number " + description + ", got '" + text + "'";
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return expected;
        } catch (const std::exception&) {
          return expected;
        }
        const bool ok =
            std::isfinite(v) && (low_open ? v > low : v >= low) && v <= high;
        return ok ? "" : expected;
      },
      description);
}

}  // namespace

Command AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two results files: the CI regression gate. Prints a Markdown "
      "table and a one-line verdict; exit 0 pass, 1 regression, 2 unusable "
      "input");
  cmd->add_option("BASELINE", args->baseline,
                  "baseline results (Google Benchmark JSON)")
      ->required();
  cmd->add_option("CURRENT", args->current,
                  "current results (Google Benchmark JSON)")
      ->required();
  cmd->add_option("--threshold-instructions",
                  args->options.threshold_instructions,
                  "relative tolerance of the instructions gate (fraction)")
      ->check(FiniteIn(0, 1, false, "in [0, 1]"))
      ->capture_default_str();
  cmd->add_option("--final-error-tolerance",
                  args->options.final_error_tolerance,
                  "absolute tolerance of final_error_max (metres)")
      ->check(FiniteIn(0, 1e300, false, ">= 0"))
      ->capture_default_str();
  cmd->add_option("--alpha", args->options.alpha,
                  "significance level of the wall-time U test (reported "
                  "only)")
      ->check(FiniteIn(0, 1, true, "in (0, 1]"))
      ->capture_default_str();
  cmd->add_flag("--all", args->options.all,
                "list every wall-time row and unchanged rows, not only "
                "changes");
  cmd->add_flag("--allow-missing", args->options.allow_missing,
                "accept missing data with warnings: benchmarks of the "
                "baseline absent from current (beyond 5 %) and gated "
                "counters null, NaN or absent in current (by default they "
                "fail the gate)");
  CLI::Option* out_option = cmd->add_option(
      "--out", args->out,
      "also write the Markdown report to this file (atomically)");
  return [args, out_option]() {
    // An empty path would silently mean "no file".
    if (out_option->count() > 0 && args->out.empty()) {
      throw OutputError("--out: expected a file path, got an empty value");
    }
    // Unchanged rows are listed with --all only: without it they are
    // counted, not kept (memory stays small on large files).
    args->options.keep_unchanged_rows = args->options.all;
    const results::BenchmarkResults baseline =
        results::LoadBenchmarkResults(args->baseline);
    const results::BenchmarkResults current =
        results::LoadBenchmarkResults(args->current);
    const compare::ComparisonResult result =
        compare::CompareBenchmarkResults(baseline, current, args->options);
    const std::string markdown =
        compare::RenderComparisonMarkdown(result, args->options);
    std::fputs(markdown.c_str(), stdout);
    std::fflush(stdout);
    if (!args->out.empty()) WriteFileAtomically(args->out, markdown);
    return result.failed() ? 1 : 0;
  };
}

}  // namespace herdbench::cli
