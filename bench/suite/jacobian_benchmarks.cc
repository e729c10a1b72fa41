// jacobian/<model>/<method>/m:<m>,n:<n>: one evaluation of f, df/du and
// df/dx per iteration with each JacobianMethod, on a random herd of the
// model. Counter max_error: the largest absolute difference of the method's
// df/du and df/dx from the analytic ones (0 for analytic itself).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>

#include <Eigen/Core>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include <herdbench/models/herd.h>
#include <herdbench/models/herd_evaluator.h>
#include <herdbench/models/jacobian_method.h>

namespace herdbench::bench {
namespace {

struct JacobianCase {
  EvaderModelKind model;
  JacobianMethod method;
  int m, n;
};

void RunJacobian(benchmark::State& state, const JacobianCase& c) {
  if (!IsJacobianMethodAvailable(c.method)) {
    state.SkipWithError("autodiff: not built in (HERDBENCH_WITH_CERES=OFF)");
    return;
  }
  std::mt19937 rng(7919u * c.m + c.n);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  EvaderParameters p;
  p.kind = c.model;
  const Herd herd(std::vector<EvaderParameters>(c.m, p));
  // Evaders on a jittered grid, herders 1-2 m away: both sides of the
  // exponential model's scare switch occur.
  Eigen::VectorXd x(kDim * c.m), u(kDim * c.n);
  for (int j = 0; j < c.m; ++j) {
    x[2 * j] = 1.5 * (j % 8) + 0.3 * coord(rng);
    x[2 * j + 1] = 1.5 * (j / 8) + 0.3 * coord(rng);
  }
  for (int i = 0; i < c.n; ++i) {
    const int j = i % c.m;
    u[2 * i] = x[2 * j] + 1.5 + 0.5 * coord(rng);
    u[2 * i + 1] = x[2 * j + 1] + 0.5 * coord(rng);
  }
  HerdEvaluator evaluator(herd, c.n, c.method);
  HerdEvaluator analytic(herd, c.n, JacobianMethod::kAnalytic);
  Eigen::VectorXd f(kDim * c.m), f_ref(kDim * c.m);
  Eigen::MatrixXd dfdu(kDim * c.m, kDim * c.n), dfdx(kDim * c.m, kDim * c.m);
  Eigen::MatrixXd dfdu_ref = dfdu, dfdx_ref = dfdx;
  analytic.Evaluate(x.data(), u.data(), f_ref.data(), dfdu_ref.data(),
                    dfdx_ref.data());
  for (auto _ : state) {
    evaluator.Evaluate(x.data(), u.data(), f.data(), dfdu.data(), dfdx.data());
    benchmark::DoNotOptimize(dfdu.data());
    benchmark::ClobberMemory();
  }
  state.counters[bench_names::counter::kMaxError] =
      std::max((dfdu - dfdu_ref).cwiseAbs().maxCoeff(),
               (dfdx - dfdx_ref).cwiseAbs().maxCoeff());
}

}  // namespace

int RegisterJacobianBenchmarks(const SuiteConfig& config) {
  std::vector<std::pair<int, int>> sizes = {{5, 5}, {10, 10}, {10, 20}};
  if (!config.quick) {
    sizes.insert(sizes.end(), {{20, 20}, {50, 50}, {100, 100}});
  }
  int count = 0;
  for (EvaderModelKind model :
       {EvaderModelKind::kInverse, EvaderModelKind::kExponential}) {
    for (JacobianMethod method :
         {JacobianMethod::kAnalytic, JacobianMethod::kCentralDifference,
          JacobianMethod::kAutoDiff}) {
      for (const auto& [m, n] : sizes) {
        const std::string name = bench_names::Jacobian(
            std::string(ToString(model)), std::string(ToString(method)), m, n);
        benchmark::RegisterBenchmark(name.c_str(), RunJacobian,
                                     JacobianCase{model, method, m, n})
            ->MinTime(config.min_time)
            ->Repetitions(config.repetitions)
            ->Unit(benchmark::kMicrosecond);
        ++count;
      }
    }
  }
  return count;
}

}  // namespace herdbench::bench
