#include "bench/gate/baseline.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "bench/gate/callgrind_output.h"
#include "bench/gate/instruction_results.h"
#include "bench/gate/instruction_workload.h"
#include "bench/process/child_process.h"
#include "bench/suite/benchmark_suite.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/text/json_input.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::gate {
namespace {

using process::ChildError;
using process::ChildSpec;
using process::CurrentExecutableDirectory;
using process::FindOnPath;
using process::RunChild;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kBenchProgram[] = "herdbench-bench";
constexpr char kWorkloadProgram[] = "herdbench-workload";

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The last `lines` lines of a file, indented, for error messages.
std::string Tail(const std::string& path, int lines) {
  const std::string text = ReadFile(path);
  std::size_t pos = text.size();
  for (int n = 0; n <= lines && pos > 0; ++n) {
    pos = text.rfind('\n', pos - 1);
    if (pos == std::string::npos) {
      pos = 0;
      break;
    }
  }
  std::string out;
  std::istringstream in(text.substr(pos));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out += "    " + line + "\n";
  }
  return out;
}

std::string GroupDigits(std::uint64_t value) {
  std::string s = std::to_string(value);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) {
    s.insert(static_cast<std::size_t>(i), ",");
  }
  return s;
}

// Local time as Google Benchmark writes it, e.g. 2026-01-02T03:04:05+00:00.
std::string IsoDate() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[40];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S%z", &local);
  std::string s = text;
  if (s.size() >= 5) s.insert(s.size() - 2, ":");
  return s;
}

std::string HostName() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

// A fresh scratch folder under the system's temporary folder, removed on
// destruction unless Keep() was called.
using TempFolder = StagedEntry;
TempFolder NewTempFolder() {
  return StagedEntry::NewFolder(fs::temp_directory_path(),
                                "herdbench-baseline.",
                                "cannot create a temporary folder under " +
                                    fs::temp_directory_path().string());
}

// The environment the workload runs in: fixed, so that neither its content
// nor its size (which moves the client's stack, and with it some
// libraries' instruction counts) depends on the caller. Only what locates
// inputs and valgrind itself is passed through.
std::vector<std::string> WorkloadEnvironment() {
  std::vector<std::string> env = {"LC_ALL=C", "OMP_NUM_THREADS=1",
                                  "OPENBLAS_NUM_THREADS=1"};
  for (const char* name : {"HERDBENCH_SCENARIOS", "VALGRIND_LIB"}) {
    if (const char* value = std::getenv(name)) {
      env.push_back(std::string(name) + "=" + value);
    }
  }
  return env;
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "herdbench baseline: error: %s\n", message.c_str());
  return kBaselineToolFailed;
}

// Step 1: the quick suite. Returns the JSON text or "" after printing why.
std::string RunSuite(const std::string& bench, const BaselineOptions& options,
                     const TempFolder& tmp, int& code) {
  const std::string out = tmp.File("suite.json");
  ChildSpec spec;
  spec.argv = {bench};
  for (const char* flag : kGateSuiteFlags) spec.argv.push_back(flag);
  if (!options.solvers.empty()) {
    std::string list;
    for (const std::string& s : options.solvers) {
      list += (list.empty() ? "" : ",") + s;
    }
    spec.argv.push_back("--solvers=" + list);
  }
  spec.argv.push_back("--benchmark_out=" + out);
  spec.argv.push_back("--benchmark_out_format=json");
  std::string shown;
  for (std::size_t i = 1; i < spec.argv.size(); ++i) {
    shown += " " + spec.argv[i];
  }
  std::printf("herdbench baseline: benchmark suite: %s%s\n", kBenchProgram,
              shown.c_str());
  std::fflush(stdout);
  const auto start = Clock::now();
  const int rc = RunChild(spec);
  if (rc != 0) {
    code = Fail(std::string(kBenchProgram) + " failed (exit " +
                std::to_string(rc) + ")");
    return "";
  }
  std::string text;
  try {
    text = ReadJsonInputFile(out, "the benchmark suite's JSON results");
    const int entries = CheckResultsShape(text, kBenchProgram);
    // Google Benchmark records argv[0], the program's path on this
    // machine; the committed baseline names the program only.
    text =
        ReplaceContextString(text, kBenchProgram, "executable", kBenchProgram);
    std::printf(
        "herdbench baseline: benchmark suite done: %d entries in %.0f s\n",
        entries, SecondsSince(start));
  } catch (const ResultsShapeError& e) {
    code = Fail(e.what());
    return "";
  } catch (const JsonInputError& e) {
    code = Fail(e.what());
    return "";
  }
  return text;
}

// Step 2 for one backend. Returns false after printing why.
bool MeasureInstructions(const std::string& valgrind,
                         const std::string& tools_dir,
                         const std::string& backend, TempFolder& tmp,
                         InstructionCount& count, WorkloadSummary& summary) {
  const std::string callgrind_out = tmp.File("callgrind." + backend + ".out");
  const std::string log = tmp.File("valgrind." + backend + ".log");
  const std::string stderr_file = tmp.File("workload." + backend + ".stderr");
  ChildSpec spec;
  spec.argv = {valgrind,
               "--tool=callgrind",
               "--collect-atstart=no",
               "--instr-atstart=no",
               "--callgrind-out-file=" + callgrind_out,
               "--log-file=" + log,
               std::string("./") + kWorkloadProgram,
               backend};
  spec.working_directory = tools_dir;
  spec.environment = WorkloadEnvironment();
  spec.stdout_path = tmp.File("workload." + backend + ".json");
  spec.stderr_path = stderr_file;
  const auto start = Clock::now();
  const int rc = RunChild(spec);
  if (rc != 0) {
    tmp.Keep();
    Fail("instructions/" + backend + ": " + kWorkloadProgram +
         " under valgrind failed (exit " + std::to_string(rc) +
         "); logs kept in " + tmp.path().string() + "\n" + Tail(stderr_file, 5) +
         Tail(log, 5));
    return false;
  }
  try {
    summary = ParseWorkloadSummaryJson(Trim(ReadFile(spec.stdout_path)));
    count.backend = backend;
    count.instructions = ReadCallgrindInstructionTotal(callgrind_out);
    count.solves = summary.solves;
  } catch (const std::exception& e) {
    tmp.Keep();
    Fail("instructions/" + backend + ": " + e.what() + " (logs kept in " +
         tmp.path().string() + ")");
    return false;
  }
  std::printf(
      "herdbench baseline:   instructions/%-14s %15s Ir  %3d solves  %5.1f s\n",
      backend.c_str(), GroupDigits(count.instructions).c_str(), count.solves,
      SecondsSince(start));
  std::fflush(stdout);
  return true;
}

// RunBaseline without the catch of ChildError (a program that cannot start).
int Measure(const BaselineOptions& options) {
  if (options.instructions_only && options.skip_instructions) {
    std::fprintf(stderr,
                 "herdbench baseline: error: --instructions-only and "
                 "--skip-instructions exclude each other\n");
    return kBaselineBadInput;
  }
  std::vector<std::string> solvers = options.solvers;
  for (const std::string& name : solvers) {
    if (!MakeRootSolver(name)) {
      std::string known;
      for (const auto& n : RegisteredSolverNames()) {
        known += (known.empty() ? "" : ", ") + n;
      }
      std::fprintf(stderr,
                   "herdbench baseline: error: --solvers: unknown solver "
                   "'%s' (known: %s)\n",
                   name.c_str(), known.c_str());
      return kBaselineBadInput;
    }
  }
  if (solvers.empty()) solvers = RegisteredSolverNames();
  const bool run_suite = !options.instructions_only;
  const bool run_instructions = !options.skip_instructions;

  // Everything needed is checked before anything runs.
  const fs::path out_parent = fs::path(options.out).parent_path();
  PrepareOutputDirectory(out_parent.empty() ? "." : out_parent.string());
  const std::string tools_dir = CurrentExecutableDirectory();
  const std::string bench = (fs::path(tools_dir) / kBenchProgram).string();
  const std::string workload =
      (fs::path(tools_dir) / kWorkloadProgram).string();
  std::string valgrind;
  if (run_suite && ::access(bench.c_str(), X_OK) != 0) {
    return Fail(bench + " not found (build the herdbench-bench target)");
  }
  if (run_instructions) {
    if (::access(workload.c_str(), X_OK) != 0) {
      return Fail(workload +
                  " not found (build the herdbench-workload target)");
    }
    valgrind = FindOnPath("valgrind");
    if (valgrind.empty()) {
      return Fail(
          "valgrind not found on PATH: the instruction counts need "
          "`valgrind --tool=callgrind` (Debian: apt-get install valgrind), "
          "or pass --skip-instructions");
    }
  }

  if (MakeRootSolver("lm")->library_version().find("test slowdown") !=
      std::string::npos) {
    std::fprintf(stderr,
                 "herdbench baseline: warning: this is a "
                 "HERDBENCH_TEST_SLOWDOWN build (lm deliberately slowed); "
                 "never commit its results as a baseline\n");
  }

  TempFolder tmp = NewTempFolder();
  const auto start = Clock::now();
  std::string suite_json;
  if (run_suite) {
    int code = kBaselineOk;
    suite_json = RunSuite(bench, options, tmp, code);
    if (code != kBaselineOk) return code;
  }

  std::vector<InstructionCount> counts;
  ContextEntries context;
  if (run_instructions) {
    ChildSpec version;
    version.argv = {valgrind, "--version"};
    version.stdout_path = tmp.File("valgrind.version");
    if (RunChild(version) != 0) return Fail(valgrind + " --version failed");
    const std::string tool = Trim(ReadFile(version.stdout_path));
    std::printf("herdbench baseline: instruction counts (%s, callgrind): %s\n",
                tool.c_str(), InstructionWorkloadDescription().c_str());
    std::fflush(stdout);
    std::vector<std::string> skipped;
    WorkloadSummary build;
    for (const std::string& name : solvers) {
      if (!MakeRootSolver(name)->available()) {
        skipped.push_back(name);
        continue;
      }
      InstructionCount count;
      WorkloadSummary summary;
      if (!MeasureInstructions(valgrind, tools_dir, name, tmp, count,
                               summary)) {
        return kBaselineToolFailed;
      }
      counts.push_back(count);
      build = summary;
    }
    for (const std::string& name : skipped) {
      std::printf(
          "herdbench baseline:   instructions/%-14s skipped (not built in)\n",
          name.c_str());
    }
    if (!run_suite) {
      // No suite context to extend: describe the machine and the build.
      context = {{"date", IsoDate()},
                 {"host_name", HostName()},
                 {"executable", kWorkloadProgram},
                 {"cpu_model", bench::CpuModel()},
                 {"machine", bench::MachineSlug()},
                 {"herdbench_commit", build.herdbench_commit},
                 {"compiler", build.compiler},
                 {"build_type", build.build_type}};
      for (const InstructionCount& c : counts) {
        context.emplace_back("library:" + c.backend,
                             MakeRootSolver(c.backend)->library_version());
      }
    }
    context.emplace_back("instructions_tool", tool + " callgrind");
    context.emplace_back("instructions_workload",
                         InstructionWorkloadDescription());
  }

  std::string text;
  try {
    text = run_suite ? AppendInstructionResults(suite_json, kBenchProgram,
                                                context, counts)
                     : MakeInstructionResults(context, counts);
    CheckResultsShape(text, options.out);
  } catch (const ResultsShapeError& e) {
    return Fail(e.what());
  }
  WriteFileAtomically(options.out, text);
  std::printf(
      "herdbench baseline: wrote %s (%zu instruction entries) in %.0f s\n",
      options.out.c_str(), counts.size(), SecondsSince(start));
  return kBaselineOk;
}

}  // namespace

int RunBaseline(const BaselineOptions& options) {
  try {
    return Measure(options);
  } catch (const ChildError& e) {
    return Fail(e.what());
  }
}

}  // namespace herdbench::gate
