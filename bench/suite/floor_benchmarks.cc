// floor/<path>/m:<m>,n:<n>: the machine's floor for one iteration of a
// Newton-type backend on a herd of m evaders and n herders (a 2m x 2n
// system): one evaluation of h and J_u plus one dense solve of that size,
// with no solver logic around it. One benchmark iteration = one evaluation
// + one solve, on a seeded random herd (problem_sets.h) at its start point.
//
// <path> is how the solve is done; the report takes the fastest path of each
// size as the floor and shows every backend's per-iteration cost against it
// ("x floor"). With k = min(2m, 2n) the size of the system solved:
//   evaluation    h and J_u only (no solve): the model's share of the floor.
//   lu            Eigen::PartialPivLU of J (square: the Newton step J d = h)
//                 or of J J^T + lambda I (wide: d = J^T w).
//   llt, ldlt     Eigen::LLT / Eigen::LDLT of the damped normal matrix
//                 J^T J + lambda I (square; d = its inverse times J^T h) or
//                 J J^T + lambda I (wide), product by Eigen's operator*.
//   llt-syrk      as llt, the normal matrix by Eigen's symmetric rank-k
//                 update (selfadjointView().rankUpdate: half the product,
//                 blocked for large k).
//   *-fixed       the same with compile-time-sized Eigen types (k = 10, 20).
//   kernel        lm's own fixed-size step (solvers/small_dense_kernels.h;
//                 k = 4..12).
// lambda = 0.1 (the paper's). Counters: m, n, k, step_norm (||d||, so the
// paths can be checked to solve the same system).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "bench/benchmark_names.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/problem_sets.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/solvers/small_dense_kernels.h>

namespace herdbench::bench {
namespace {

constexpr double kLambda = 0.1;

enum class Path {
  kEvaluation,
  kLu,
  kLlt,
  kLdlt,
  kLltSyrk,
  kFixedLu,
  kFixedLlt,
  kFixedLdlt,
  kKernel
};

struct PathInfo {
  Path path;
  const char* name;
};

constexpr PathInfo kPaths[] = {
    {Path::kEvaluation, bench_names::kFloorEvaluationPath},
    {Path::kLu, "lu"},
    {Path::kLlt, "llt"},
    {Path::kLdlt, "ldlt"},
    {Path::kLltSyrk, "llt-syrk"},
    {Path::kFixedLu, "lu-fixed"},
    {Path::kFixedLlt, "llt-fixed"},
    {Path::kFixedLdlt, "ldlt-fixed"},
    {Path::kKernel, "kernel"},
};

/// The dynamic-size solves: d from J and h.
class DynamicSolve {
 public:
  DynamicSolve(int rows, int cols)
      : dual_(rows < cols),
        normal_(Eigen::MatrixXd::Identity(dual_ ? rows : cols,
                                          dual_ ? rows : cols)),
        rhs_(dual_ ? rows : cols),
        lu_(normal_),
        llt_(normal_),
        ldlt_(normal_) {}

  void Solve(Path path, const Eigen::MatrixXd& J, const Eigen::VectorXd& h,
             Eigen::VectorXd& d) {
    if (path == Path::kLu && !dual_) {
      lu_.compute(J);
      d = lu_.solve(h);
      return;
    }
    if (path == Path::kLltSyrk) {
      normal_.setZero();
      if (dual_) {
        normal_.selfadjointView<Eigen::Lower>().rankUpdate(J);
      } else {
        normal_.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
      }
    } else if (dual_) {
      normal_.noalias() = J * J.transpose();
    } else {
      normal_.noalias() = J.transpose() * J;
    }
    normal_.diagonal().array() += kLambda;
    if (dual_) {
      rhs_ = h;
    } else {
      rhs_.noalias() = J.transpose() * h;
    }
    switch (path) {
      case Path::kLu:
        lu_.compute(normal_);
        rhs_ = lu_.solve(rhs_);
        break;
      case Path::kLdlt:
        ldlt_.compute(normal_);
        ldlt_.solveInPlace(rhs_);
        break;
      default:  // llt, llt-syrk (LLT reads the lower triangle only)
        llt_.compute(normal_);
        llt_.solveInPlace(rhs_);
        break;
    }
    if (dual_) {
      d.noalias() = J.transpose() * rhs_;
    } else {
      d = rhs_;
    }
  }

 private:
  bool dual_;
  Eigen::MatrixXd normal_;
  Eigen::VectorXd rhs_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

/// The same with compile-time sizes: J is K x C (C = K square, 2K wide).
template <int K, int C>
class FixedSolve {
 public:
  using Jacobian = Eigen::Matrix<double, K, C>;
  using Normal = Eigen::Matrix<double, K, K>;

  void Solve(Path path, const Eigen::MatrixXd& Jd, const Eigen::VectorXd& hd,
             Eigen::VectorXd& dd) {
    const Eigen::Map<const Jacobian> J(Jd.data());
    const Eigen::Map<const Eigen::Matrix<double, K, 1>> h(hd.data());
    Eigen::Map<Eigen::Matrix<double, C, 1>> d(dd.data());
    if constexpr (C == K) {
      if (path == Path::kFixedLu) {
        lu_.compute(J);
        d = lu_.solve(h);
        return;
      }
      normal_.noalias() = J.transpose() * J;
      rhs_.noalias() = J.transpose() * h;
    } else {
      normal_.noalias() = J * J.transpose();
      rhs_ = h;
    }
    normal_.diagonal().array() += kLambda;
    switch (path) {
      case Path::kFixedLu:
        lu_.compute(normal_);
        rhs_ = lu_.solve(rhs_);
        break;
      case Path::kFixedLdlt:
        ldlt_.compute(normal_);
        ldlt_.solveInPlace(rhs_);
        break;
      default:
        llt_.compute(normal_);
        llt_.solveInPlace(rhs_);
        break;
    }
    if constexpr (C == K) {
      d = rhs_;
    } else {
      d.noalias() = J.transpose() * rhs_;
    }
  }

 private:
  Normal normal_ = Normal::Identity();
  Eigen::Matrix<double, K, 1> rhs_ = Eigen::Matrix<double, K, 1>::Zero();
  Eigen::PartialPivLU<Normal> lu_{Normal::Identity()};
  Eigen::LLT<Normal> llt_{Normal::Identity()};
  Eigen::LDLT<Normal> ldlt_{Normal::Identity()};
};

/// lm's fixed-size step (the same kernels and order as its square and wide
/// steps).
template <int K>
void KernelSolve(const Eigen::MatrixXd& J, const Eigen::VectorXd& h,
                 Eigen::VectorXd& d, bool dual) {
  alignas(16) double a[K * K];
  alignas(16) double w[K];
  if (dual) {
    const int n = static_cast<int>(J.cols());
    small_dense::SymmetricProductLower<K>(J.data(), n, a);
    small_dense::AddToDiagonal<K>(kLambda, a);
    if (!small_dense::CholeskyLower<K>(a)) return;
    for (int i = 0; i < K; ++i) w[i] = h[i];
    small_dense::CholeskySolveInPlace<K>(a, w);
    small_dense::TransposeTimesVector<K>(J.data(), n, w, d.data());
    return;
  }
  alignas(16) double jt[K * K];
  small_dense::Transpose<K>(J.data(), K, jt);
  small_dense::SymmetricProductLower<K>(jt, K, a);
  small_dense::AddToDiagonal<K>(kLambda, a);
  small_dense::ProductWithVector<K>(jt, K, h.data(), d.data());
  if (!small_dense::CholeskyLower<K>(a)) return;
  small_dense::CholeskySolveInPlace<K>(a, d.data());
}

bool IsFixed(Path path) {
  return path == Path::kFixedLu || path == Path::kFixedLlt ||
         path == Path::kFixedLdlt;
}

/// Whether `path` exists for a 2m x 2n system.
bool Applies(Path path, int m, int n) {
  const int rows = kDim * m, cols = kDim * n;
  const int k = std::min(rows, cols);
  if (IsFixed(path))
    return (k == 10 || k == 20) && (cols == k || cols == 2 * k);
  if (path == Path::kKernel) {
    return small_dense::WithFixedSize(k, [](auto) {});
  }
  return true;
}

void RunFloor(benchmark::State& state, Path path, int m, int n) {
  RandomHerdProblem instance;
  try {
    instance = MakeRandomHerdProblem(m, n, 4000u * m + n);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  HerdingResidual residual(*instance.problem);
  const int rows = kDim * m, cols = kDim * n;
  const int k = std::min(rows, cols);
  const bool dual = rows < cols;
  Eigen::VectorXd h(rows), d = Eigen::VectorXd::Zero(cols);
  Eigen::MatrixXd J(rows, cols);
  const Eigen::VectorXd u = instance.start;
  DynamicSolve dynamic(rows, cols);
  FixedSolve<10, 10> fixed10;
  FixedSolve<10, 20> fixed10w;
  FixedSolve<20, 20> fixed20;
  FixedSolve<20, 40> fixed20w;
  for (auto _ : state) {
    residual.Evaluate(u.data(), h.data(), J.data());
    switch (path) {
      case Path::kEvaluation:
        break;
      case Path::kKernel:
        small_dense::WithFixedSize(k, [&](auto size) {
          KernelSolve<decltype(size)::value>(J, h, d, dual);
        });
        break;
      case Path::kFixedLu:
      case Path::kFixedLlt:
      case Path::kFixedLdlt:
        if (k == 10) {
          dual ? fixed10w.Solve(path, J, h, d) : fixed10.Solve(path, J, h, d);
        } else {
          dual ? fixed20w.Solve(path, J, h, d) : fixed20.Solve(path, J, h, d);
        }
        break;
      default:
        dynamic.Solve(path, J, h, d);
        break;
    }
    benchmark::DoNotOptimize(d.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters[metrics::CounterName(metrics::Metric::kEvaders)] = m;
  state.counters[metrics::CounterName(metrics::Metric::kHerders)] = n;
  state.counters[metrics::CounterName(metrics::Metric::kFloorK)] = k;
  state.counters[metrics::CounterName(metrics::Metric::kStepNorm)] = d.norm();
}

}  // namespace

int RegisterFloorBenchmarks(const SuiteConfig& config) {
  int count = 0;
  // Every scaling size of the mode; 5 x 5 is also Table II's and the
  // replay's herd.
  for (const auto& [m, n] : ScalingSizes(config)) {
    for (const PathInfo& info : kPaths) {
      if (!Applies(info.path, m, n)) continue;
      const std::string name = bench_names::Floor(info.name, m, n);
      benchmark::RegisterBenchmark(name.c_str(), RunFloor, info.path, m, n)
          ->MinTime(config.min_time)
          ->Repetitions(config.repetitions)
          ->Unit(benchmark::kMicrosecond);
      ++count;
    }
  }
  return count;
}

}  // namespace herdbench::bench
