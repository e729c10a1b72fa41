// The fixed-size kernels of solvers/small_dense_kernels.h against Eigen: the
// damped normal-equation solve of every instantiated size (square through
// J^T, wide through J J^T), the exact summation order the kernels promise
// (bitwise equal to plain scalar loops), the failed factorisation of a
// matrix that is not positive definite, and the finiteness check.
#include <herdbench/solvers/small_dense_kernels.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "tests/support/random_matrix.h"

namespace herdbench::small_dense {
namespace {

using ::herdbench::testing::RandomMatrix;

template <int N>
void CheckSquareStep(std::mt19937& rng) {
  const Eigen::MatrixXd J = RandomMatrix(N, N, rng);
  const Eigen::VectorXd h = RandomMatrix(N, 1, rng);
  const double lambda = 0.1;
  alignas(16) double jt[N * N], a[N * N];
  Eigen::VectorXd d(N);
  Transpose<N>(J.data(), N, jt);
  SymmetricProductLower<N>(jt, N, a);
  AddToDiagonal<N>(lambda, a);
  ProductWithVector<N>(jt, N, h.data(), d.data());
  ASSERT_TRUE(CholeskyLower<N>(a));
  CholeskySolveInPlace<N>(a, d.data());
  const Eigen::MatrixXd A =
      J.transpose() * J + lambda * Eigen::MatrixXd::Identity(N, N);
  const Eigen::VectorXd expected = A.llt().solve(J.transpose() * h);
  EXPECT_LT((d - expected).norm(), 1e-12 * (1 + expected.norm())) << N;
}

template <int M>
void CheckWideStep(std::mt19937& rng) {
  const int n = M + 4;
  const Eigen::MatrixXd J = RandomMatrix(M, n, rng);
  const Eigen::VectorXd h = RandomMatrix(M, 1, rng);
  const double lambda = 0.1;
  alignas(16) double a[M * M];
  Eigen::VectorXd w = h, d(n);
  SymmetricProductLower<M>(J.data(), n, a);
  AddToDiagonal<M>(lambda, a);
  ASSERT_TRUE(CholeskyLower<M>(a));
  CholeskySolveInPlace<M>(a, w.data());
  TransposeTimesVector<M>(J.data(), n, w.data(), d.data());
  const Eigen::MatrixXd A =
      J * J.transpose() + lambda * Eigen::MatrixXd::Identity(M, M);
  const Eigen::VectorXd expected = J.transpose() * A.llt().solve(h);
  EXPECT_LT((d - expected).norm(), 1e-12 * (1 + expected.norm())) << M;
}

TEST(SmallDenseKernels, DampedSolvesMatchEigenAtEverySize) {
  std::mt19937 rng(12345);
  int sizes = 0;
  for (int n : {4, 6, 8, 10, 12}) {
    EXPECT_TRUE(WithFixedSize(n, [&](auto size) {
      constexpr int K = decltype(size)::value;
      CheckSquareStep<K>(rng);
      CheckWideStep<K>(rng);
      ++sizes;
    }));
  }
  EXPECT_EQ(sizes, 5);
  EXPECT_FALSE(WithFixedSize(14, [](auto) {}));
  EXPECT_FALSE(WithFixedSize(5, [](auto) {}));
}

TEST(SmallDenseKernels, SumInTheOrderOfScalarLoops) {
  constexpr int N = 10;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::MatrixXd J = RandomMatrix(N, N, rng);
    const Eigen::VectorXd h = RandomMatrix(N, 1, rng);
    // Scalar reference: row-by-row dot products, left-looking Cholesky.
    double ref[N][N], g[N];
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j <= i; ++j) {
        double sum = 0.0;
        for (int r = 0; r < N; ++r) sum += J(r, i) * J(r, j);
        ref[i][j] = sum;
      }
      ref[i][i] += 0.1;
      double sum = 0.0;
      for (int r = 0; r < N; ++r) sum += J(r, i) * h[r];
      g[i] = sum;
    }
    for (int j = 0; j < N; ++j) {
      double d = ref[j][j];
      for (int k = 0; k < j; ++k) d -= ref[j][k] * ref[j][k];
      d = std::sqrt(d);
      ref[j][j] = d;
      const double inv = 1.0 / d;
      for (int i = j + 1; i < N; ++i) {
        double sum = ref[i][j];
        for (int k = 0; k < j; ++k) sum -= ref[i][k] * ref[j][k];
        ref[i][j] = sum * inv;
      }
    }
    for (int i = 0; i < N; ++i) {
      double sum = g[i];
      for (int k = 0; k < i; ++k) sum -= ref[i][k] * g[k];
      g[i] = sum / ref[i][i];
    }
    for (int i = N - 1; i >= 0; --i) {
      double sum = g[i];
      for (int k = i + 1; k < N; ++k) sum -= ref[k][i] * g[k];
      g[i] = sum / ref[i][i];
    }
    alignas(16) double jt[N * N], a[N * N], d[N];
    Transpose<N>(J.data(), N, jt);
    SymmetricProductLower<N>(jt, N, a);
    AddToDiagonal<N>(0.1, a);
    ProductWithVector<N>(jt, N, h.data(), d);
    ASSERT_TRUE(CholeskyLower<N>(a));
    CholeskySolveInPlace<N>(a, d);
    EXPECT_EQ(std::memcmp(d, g, sizeof d), 0) << "trial " << trial;
    // The fused product gives the same bits as the two separate calls.
    alignas(16) double a2[N * N], d2[N];
    SymmetricProductLowerAndVector<N>(jt, N, h.data(), a2, d2);
    AddToDiagonal<N>(0.1, a2);
    ASSERT_TRUE(CholeskyLower<N>(a2));
    CholeskySolveInPlace<N>(a2, d2);
    EXPECT_EQ(std::memcmp(d2, g, sizeof d2), 0) << "trial " << trial;
  }
}

TEST(SmallDenseKernels, CholeskyRejectsAMatrixThatIsNotPositiveDefinite) {
  constexpr int N = 4;
  // diag(1, -1, 1, 1): the second pivot is negative.
  alignas(16) double a[N * N] = {};
  for (int i = 0; i < N; ++i) a[i * N + i] = i == 1 ? -1.0 : 1.0;
  EXPECT_FALSE(CholeskyLower<N>(a));
  alignas(16) double nan[N * N] = {};
  for (int i = 0; i < N; ++i) nan[i * N + i] = 1.0;
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(CholeskyLower<N>(nan));
}

TEST(SmallDenseKernels, AllFiniteFindsEveryNonFiniteEntry) {
  for (int n : {0, 1, 2, 5, 10, 11}) {
    std::vector<double> v(n, 1.5);
    EXPECT_TRUE(AllFinite(v.data(), n)) << n;
    for (int at = 0; at < n; ++at) {
      for (double bad : {std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
        std::vector<double> w = v;
        w[at] = bad;
        EXPECT_FALSE(AllFinite(w.data(), n)) << n << " " << at << " " << bad;
      }
    }
  }
  const double large[2] = {1e308, -1e308};  // huge but finite
  EXPECT_TRUE(AllFinite(large, 2));
  // Finite entries whose sum overflows take the exact path.
  const double overflow[5] = {1e308, 1e308, 1e308, 1e308, 1e308};
  EXPECT_TRUE(AllFinite(overflow, 5));
  const double overflow_nan[5] = {1e308, 1e308, 1e308, 1e308,
                                  std::numeric_limits<double>::quiet_NaN()};
  EXPECT_FALSE(AllFinite(overflow_nan, 5));
}

template <int Count>
void CheckFixedCountFinite() {
  // Aligned (Eigen's storage) and misaligned by one entry.
  alignas(16) double storage[Count + 1];
  for (double* v : {storage, storage + 1}) {
    for (int e = 0; e < Count; ++e) v[e] = 0.5 + e;
    EXPECT_TRUE(AllFinite<Count>(v)) << Count;
    for (int at = 0; at < Count; ++at) {
      for (double bad : {std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
        const double keep = v[at];
        v[at] = bad;
        EXPECT_FALSE(AllFinite<Count>(v)) << Count << " " << at << " " << bad;
        v[at] = keep;
      }
    }
    for (int e = 0; e < Count; ++e) v[e] = 1e308;  // the sum overflows
    EXPECT_TRUE(AllFinite<Count>(v)) << Count;
  }
}

TEST(SmallDenseKernels, FixedCountAllFiniteAgreesAtEverySize) {
  CheckFixedCountFinite<1>();
  CheckFixedCountFinite<4>();
  CheckFixedCountFinite<10>();
  CheckFixedCountFinite<11>();
  CheckFixedCountFinite<36>();
  CheckFixedCountFinite<100>();
  CheckFixedCountFinite<144>();
}

}  // namespace
}  // namespace herdbench::small_dense
