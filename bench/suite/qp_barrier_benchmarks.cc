// qp/barrier/<qp-solver>/N:<n>: the single-integrator barrier certificate
// (SingleIntegratorBarrierCertificate with the authors' options, 0.14 m and
// gain 30) on kConfigurations seeded random configurations of N robots in
// the Robotarium arena, clustered so that constraints bind, nominal
// velocities of 0.2 m/s aimed at the cluster's centre. One benchmark
// iteration certifies one configuration (cycling through them): the time per
// iteration is the time per certificate, QP set-up included. Counters, from
// one untimed pass over the kConfigurations configurations (so they are the
// same in every run): changed (share where the QP moved the command), active
// (mean active constraints), qp_iterations (mean backend iterations),
// success (share solved to optimality).

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include <herdbench/control/barrier_certificate.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench::bench {
namespace {

constexpr int kConfigurations = 64;

struct BarrierConfiguration {
  Eigen::VectorXd positions;
  Eigen::VectorXd nominal;
};

std::vector<BarrierConfiguration> MakeConfigurations(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<BarrierConfiguration> out;
  while (static_cast<int>(out.size()) < kConfigurations) {
    // A cluster of radius ~0.2 sqrt(N) m somewhere in the arena.
    const double radius = 0.2 * std::sqrt(static_cast<double>(n));
    const Eigen::Vector2d centre(0.8 * unit(rng), 0.4 * unit(rng));
    BarrierConfiguration c{Eigen::VectorXd(2 * n), Eigen::VectorXd(2 * n)};
    for (int i = 0; i < n; ++i) {
      c.positions.segment<2>(2 * i) =
          centre + radius * Eigen::Vector2d(unit(rng), 0.7 * unit(rng));
    }
    double min_distance = 1e9;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        min_distance = std::min(min_distance, (c.positions.segment<2>(2 * i) -
                                               c.positions.segment<2>(2 * j))
                                                  .norm());
      }
    }
    if (min_distance < 0.15) continue;  // start outside the safety radius
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d to_centre = centre - c.positions.segment<2>(2 * i);
      c.nominal.segment<2>(2 * i) =
          0.2 * to_centre / std::max(to_centre.norm(), 1e-9);
    }
    out.push_back(std::move(c));
  }
  return out;
}

void RunQpBarrier(benchmark::State& state, const std::string& qp_solver,
                  int n) {
  std::unique_ptr<SingleIntegratorBarrierCertificate> certificate;
  try {
    certificate = std::make_unique<SingleIntegratorBarrierCertificate>(
        SingleIntegratorBarrierOptions::PythonV1WithAuthorsValues(),
        MakeQpSolverOrThrow(qp_solver));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::vector<BarrierConfiguration> configurations =
      MakeConfigurations(n, 7919u * static_cast<unsigned>(n));
  Eigen::VectorXd v(2 * n);
  // The counters come from one pass over every configuration, outside the
  // timing, so they do not depend on how many iterations Google Benchmark
  // chose (the regression gate compares them exactly).
  long changed = 0, optimal = 0, active = 0, iterations = 0;
  for (const BarrierConfiguration& c : configurations) {
    v = c.nominal;
    const BarrierOutcome outcome = certificate->Apply(c.positions, v);
    changed += outcome.changed;
    optimal += outcome.status == QpStatus::kOptimal;
    active += outcome.active_constraints;
    iterations += outcome.iterations;
  }
  size_t next = 0;
  for (auto _ : state) {
    const BarrierConfiguration& c = configurations[next];
    next = (next + 1) % configurations.size();
    v = c.nominal;
    benchmark::DoNotOptimize(certificate->Apply(c.positions, v).status);
    benchmark::DoNotOptimize(v.data());
  }
  const double count = static_cast<double>(configurations.size());
  state.counters[bench_names::counter::kChanged] =
      static_cast<double>(changed) / count;
  state.counters[bench_names::counter::kSuccess] =
      static_cast<double>(optimal) / count;
  state.counters[bench_names::counter::kActive] =
      static_cast<double>(active) / count;
  state.counters[bench_names::counter::kQpIterations] =
      static_cast<double>(iterations) / count;
  state.counters[metrics::CounterName(metrics::Metric::kRobots)] = n;
  state.counters[bench_names::counter::kConstraints] = n * (n - 1) / 2;
}

}  // namespace

int RegisterQpBarrierBenchmarks(const SuiteConfig& config) {
  int count = 0;
  for (const std::string& qp_solver : RegisteredQpSolverNames()) {
    for (int n : {4, 8, 16}) {
      // dlib's first-order dual method takes seconds per certificate on
      // the degenerate duals of 16 clustered robots (docs/robotarium.md).
      if (qp_solver == "dlib" && n > 8) continue;
      benchmark::RegisterBenchmark(bench_names::QpBarrier(qp_solver, n).c_str(),
                                   RunQpBarrier, qp_solver, n)
          ->MinTime(config.min_time)
          ->Repetitions(config.repetitions)
          ->Unit(benchmark::kMicrosecond);
      ++count;
    }
  }
  return count;
}

}  // namespace herdbench::bench
