#pragma once

#include <string>

namespace herdbench::testing {

/// Absolute path of a file in the source tree (e.g. "scenarios/paper/x.yaml").
std::string SourcePath(const std::string& relative);

/// Absolute path of the built `herdbench` command.
std::string CliPath();

/// Absolute path of the built `herdbench-bench` (the Google Benchmark suite).
std::string BenchBinaryPath();

/// Whether this build has the benchmark suite (HERDBENCH_BUILD_BENCHMARKS):
/// without it, `herdbench run` and `herdbench baseline` refuse to run.
bool SuiteBuiltIn();

/// A fresh, empty temporary folder for one test (removed by the caller if it
/// wants; kept on failure for inspection).
std::string MakeTempDir(const std::string& tag);

/// The whole file as text; "" when it cannot be read.
std::string ReadTextFile(const std::string& path);

}  // namespace herdbench::testing
