#include <herdbench/sim/montecarlo/monte_carlo.h>

#include <sys/resource.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <random>
#include <thread>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/montecarlo/worker_processes.h>

namespace herdbench {
namespace {

static_assert(kDim == 2, "the perturbation draws a point in a disc");

/// The most runs an experiment may have (docs/contracts.md): every row is
/// held in memory and written to montecarlo.json (a few hundred bytes each).
constexpr int kMaxMonteCarloRuns = 1000000;

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A whole number in [1, INT_MAX] spelled with digits only.
bool ParsePositive(const std::string& text, int* out) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  *out = std::atoi(text.c_str());
  return *out >= 1;
}

class IgnoreSamples : public ClosedLoopObserver {
 public:
  void OnSample(const ClosedLoopSample&) override {}
};

// A row as one line of text for the trip from a worker process: every
// double as a hexadecimal float (%a), which strtod reads back bit for bit
// (nan and inf included).
std::string EncodeRow(const MonteCarloRow& r) {
  char settle[64] = "none";
  if (r.settling_time_s) {
    std::snprintf(settle, sizeof settle, "%a", *r.settling_time_s);
  }
  // The tracking metrics: "none" when absent.
  char jump[64] = "none", share[64] = "none", switches[32] = "none";
  if (r.root_jump_p95_m) {
    std::snprintf(jump, sizeof jump, "%a", *r.root_jump_p95_m);
  }
  if (r.saturated_share) {
    std::snprintf(share, sizeof share, "%a", *r.saturated_share);
  }
  if (r.branch_switches) {
    std::snprintf(switches, sizeof switches, "%d", *r.branch_switches);
  }
  char stopped[64] = "none";
  if (r.stopped_at_success_s) {
    std::snprintf(stopped, sizeof stopped, "%a", *r.stopped_at_success_s);
  }
  char text[704];
  std::snprintf(text, sizeof text,
                "%d %llu %d %a %s %a %a %a %d %d %d %s %s %s %s", r.run,
                static_cast<unsigned long long>(r.seed), r.success ? 1 : 0,
                r.final_error_max, settle, r.k_mean, r.eta_mean, r.tau_mean_s,
                r.failures, static_cast<int>(r.failure_class),
                r.settled_and_stayed ? 1 : 0, jump, share, switches, stopped);
  return text;
}

MonteCarloRow DecodeRow(const std::string& text) {
  MonteCarloRow r;
  const char* p = text.c_str();
  char* end = nullptr;
  bool ok = true;
  auto integer = [&]() {
    errno = 0;
    const long long v = std::strtoll(p, &end, 10);
    ok = ok && end != p && errno == 0;
    p = end;
    return v;
  };
  auto real = [&]() {
    const double v = std::strtod(p, &end);
    ok = ok && end != p;
    p = end;
    return v;
  };
  r.run = static_cast<int>(integer());
  errno = 0;
  r.seed = std::strtoull(p, &end, 10);
  ok = ok && end != p && errno == 0;
  p = end;
  r.success = integer() == 1;
  r.final_error_max = real();
  while (*p == ' ') ++p;
  if (std::string(p, 4) == "none") {
    p += 4;
  } else {
    r.settling_time_s = real();
  }
  r.k_mean = real();
  r.eta_mean = real();
  r.tau_mean_s = real();
  r.failures = static_cast<int>(integer());
  const long long failure_class = integer();
  ok = ok && failure_class >= 0 &&
       failure_class < static_cast<long long>(kFailureClasses.size());
  if (ok)
    r.failure_class = kFailureClasses[static_cast<std::size_t>(failure_class)];
  r.settled_and_stayed = integer() == 1;
  // "none" or a value, for each tracking metric.
  auto none = [&]() {
    while (*p == ' ') ++p;
    if (std::strncmp(p, "none", 4) != 0) return false;
    p += 4;
    return true;
  };
  if (!none()) r.root_jump_p95_m = real();
  if (!none()) r.saturated_share = real();
  if (!none()) r.branch_switches = static_cast<int>(integer());
  if (!none()) r.stopped_at_success_s = real();
  if (!ok || *p != '\0') {
    throw WorkerError("malformed result from a worker: '" + text + "'");
  }
  return r;
}

/// CPU seconds used so far by this process and its reaped children.
double CpuSeconds() {
  double total = 0.0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    if (::getrusage(who, &usage) != 0) continue;
    for (const timeval& tv : {usage.ru_utime, usage.ru_stime}) {
      total += static_cast<double>(tv.tv_sec) + 1e-6 * tv.tv_usec;
    }
  }
  return total;
}

}  // namespace

MonteCarloShard ParseMonteCarloShard(const std::string& text) {
  const auto slash = text.find('/');
  MonteCarloShard shard;
  if (slash == std::string::npos ||
      !ParsePositive(text.substr(0, slash), &shard.index) ||
      !ParsePositive(text.substr(slash + 1), &shard.count) ||
      shard.index > shard.count) {
    throw MonteCarloError(
        "--shard: expected K/N with whole numbers 1 <= K <= N "
        "(e.g. 1/2), got '" +
        text + "'");
  }
  return shard;
}

void ValidateMonteCarloSettings(const MonteCarloSettings& s) {
  if (s.runs < 1 || s.runs > kMaxMonteCarloRuns) {
    throw MonteCarloError(
        "--runs: expected a whole number >= 1 and at most " +
        std::to_string(kMaxMonteCarloRuns) +
        " (every run's row is kept in memory and written to the file), got " +
        std::to_string(s.runs));
  }
  if (!std::isfinite(s.perturb) || s.perturb < 0) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", s.perturb);
    throw MonteCarloError(
        std::string("--perturb: expected a finite radius >= 0 m, got ") + text);
  }
  if (s.run_cpu_limit_s < 0) {
    throw MonteCarloError(
        "--run-cpu-limit: expected whole CPU seconds >= 0 (0: no limit), "
        "got " +
        std::to_string(s.run_cpu_limit_s));
  }
  const MonteCarloShard& k = s.shard;
  if (k.count < 1 || k.index < 1 || k.index > k.count) {
    throw MonteCarloError("--shard: expected K/N with 1 <= K <= N, got " +
                          std::to_string(k.index) + "/" +
                          std::to_string(k.count));
  }
  if (k.count > s.runs) {
    throw MonteCarloError("--shard: " + std::to_string(k.count) +
                          " shards for " + std::to_string(s.runs) +
                          " runs would leave shards empty; use N <= --runs");
  }
}

MonteCarloRunRange ShardRunRange(int runs, const MonteCarloShard& shard) {
  const long long r = runs;
  MonteCarloRunRange range;
  range.first = static_cast<int>((shard.index - 1) * r / shard.count);
  range.end = static_cast<int>(shard.index * r / shard.count);
  return range;
}

std::uint64_t MonteCarloRunSeed(std::uint64_t seed, int run) {
  return SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(run)) >> 11;
}

Scenario PerturbScenario(const Scenario& scenario, double perturb,
                         std::uint64_t run_seed) {
  Scenario out = scenario;
  out.seed = run_seed;
  std::mt19937_64 rng(run_seed);
  const double two_pi = 6.283185307179586;
  auto uniform = [&rng]() {
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  auto move = [&](std::array<double, kDim>& p) {
    const double r = perturb * std::sqrt(uniform());
    const double angle = two_pi * uniform();
    p[0] += r * std::cos(angle);
    p[1] += r * std::sin(angle);
  };
  for (ScenarioEvader& evader : out.evaders) move(evader.position);
  for (auto& herder : out.herders) move(herder);
  return out;
}

MonteCarloRow RunMonteCarloRun(const Scenario& scenario, double perturb,
                               std::uint64_t seed, int run) {
  MonteCarloRow row;
  row.run = run;
  row.seed = MonteCarloRunSeed(seed, run);
  const Scenario s = PerturbScenario(scenario, perturb, row.seed);
  Experiment experiment = Experiment::Build(s);
  IgnoreSamples ignore;
  const RunMetrics m = RunExperimentStreamed(s, experiment, ignore);
  row.success = m.success;
  row.final_error_max = m.final_error_max;
  row.settling_time_s = m.settling_time_s;
  row.k_mean = m.k_mean;
  row.eta_mean = m.eta_mean;
  row.tau_mean_s = m.tau_mean_s;
  row.failures = m.failures;
  row.failure_class = ClassifyRun(m, s.success_radius);
  row.settled_and_stayed = m.settled_and_stayed;
  row.stopped_at_success_s = m.stopped_at_success_s;
  row.root_jump_p95_m = m.root_jump_p95_m;
  row.saturated_share = m.saturated_share;
  row.branch_switches = m.branch_switches;
  return row;
}

MonteCarloResult RunMonteCarlo(const Scenario& scenario,
                               const MonteCarloSettings& settings, int jobs,
                               const MonteCarloProgress& progress) {
  ValidateMonteCarloSettings(settings);
  if (jobs < 1) {
    throw MonteCarloError("--jobs: expected a whole number >= 1, got " +
                          std::to_string(jobs));
  }
  MonteCarloResult result;
  {
    // Refuses a scenario the runs could not build, before any worker.
    const Experiment check = Experiment::Build(scenario);
    result.solver_name = check.solver_name;
    result.solver_library = check.solver_library;
    result.integrator = check.integrator;
  }
  const MonteCarloRunRange range = ShardRunRange(settings.runs, settings.shard);
  result.rows.resize(static_cast<std::size_t>(range.size()));
  int done = 0;
  const auto store = [&](int task, const MonteCarloRow& row) {
    result.rows[static_cast<std::size_t>(task)] = row;
    ++done;
    if (progress) progress(row, done, range.size());
  };
  const double cpu_start = CpuSeconds();
  WorkerTaskLimit limit;
  limit.cpu_seconds = settings.run_cpu_limit_s;
  limit.on_limit = [&](int task) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    MonteCarloRow row;
    row.run = range.first + task;
    row.seed = MonteCarloRunSeed(settings.seed, row.run);
    row.final_error_max = row.k_mean = row.eta_mean = row.tau_mean_s = nan;
    row.cpu_limited = true;
    row.failure_class = FailureClass::kCpuLimited;
    store(task, row);
  };
  RunTasksInWorkerProcesses(
      range.size(), jobs,
      [&](int task) {
        return EncodeRow(RunMonteCarloRun(scenario, settings.perturb,
                                          settings.seed, range.first + task));
      },
      [&](int task, const std::string& text) {
        MonteCarloRow row = DecodeRow(text);
        if (row.run != range.first + task) {
          throw WorkerError("a worker returned run " + std::to_string(row.run) +
                            " for run " + std::to_string(range.first + task));
        }
        store(task, row);
      },
      limit);
  result.cpu_seconds = CpuSeconds() - cpu_start;
  return result;
}

int DefaultMonteCarloJobs() {
  const unsigned cpus = std::thread::hardware_concurrency();
  return cpus == 0 ? 1 : static_cast<int>(cpus);
}

}  // namespace herdbench
