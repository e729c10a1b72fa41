#pragma once

// Dense kernels of compile-time size N for the damped normal equations of
// small systems (the paper's 10 x 10 and its neighbours): the symmetric
// product, the Cholesky factorisation and the two triangular solves.
//
// Why these exist next to Eigen: at N = 10 Eigen::LLT on a fixed-size matrix
// still runs its dynamic-size unblocked kernels, and a lazy product of two
// fixed-size matrices is a sum of scalar dot products. Here the two O(N^3)
// / O(N^2) products are register-tiled on pairs of doubles (GCC/Clang vector
// extensions: one SSE2 register on x86-64, plain scalars elsewhere), while
// every entry is still accumulated in the order of the textbook scalar
// loops:
//   A(i, j) = sum_r K(i, r) K(j, r)                  r = 0, 1, ...
//   L(i, j) = (A(i, j) - sum_{k<j} L(i, k) L(j, k)) / L(j, j), k ascending
//   y(i)    = (b(i) - sum_{k<i} L(i, k) y(k)) / L(i, i),      k ascending
//   x(i)    = (y(i) - sum_{k>i} L(k, i) x(k)) / L(i, i),      k ascending
// so the results equal, bit for bit, those of scalar loops in that order
// (no fused multiply-add: the baseline x86-64 target has none, and GCC
// does not contract across these statements without -ffp-contract=fast on
// such targets).
//
// Storage: column-major with leading dimension N (A(i, j) at a[j * N + i],
// K(i, r) at k[r * N + i]); of the symmetric A and of L only the lower
// triangle is meaningful, the upper one is scratch. N must be even.
// Header-only; no allocation.

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace herdbench::small_dense {

/// Two doubles in one vector register.
typedef double Pair __attribute__((vector_size(16)));

/// A Pair that may alias doubles (as the SSE intrinsics' __m128d does),
/// for reading 16-byte aligned double arrays as pairs directly.
typedef double AliasedPair __attribute__((vector_size(16), may_alias));

inline Pair LoadPair(const double* p) {
  Pair v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void StorePair(double* p, Pair v) {
  __builtin_memcpy(p, &v, sizeof v);
}
inline Pair Broadcast(double x) {
  return Pair{x, x};
}

namespace internal {

/// SymmetricProductLower and, when kWithVector, g = K h summed in column
/// order (ProductWithVector) inside the last column pair's pass over K,
/// where only one accumulator pair of A is live: the loads of K are shared
/// and g costs no loop of its own.
template <int N, bool kWithVector>
inline void SymmetricProduct(const double* k, int cols, const double* h,
                             double* a, double* g) {
  static_assert(N % 2 == 0, "N must be even");
#pragma GCC unroll 16
  for (int j = 0; j < N; j += 2) {
    const bool with_vector = kWithVector && j == N - 2;
    // Columns j, j+1, rows j..N-1: one accumulator pair per row pair, so
    // each broadcast of K(j, r), K(j+1, r) serves the whole column.
    Pair col0[N / 2], col1[N / 2], acc[N / 2];
#pragma GCC unroll 16
    for (int p = j / 2; p < N / 2; ++p) col0[p] = col1[p] = Broadcast(0.0);
    if (with_vector) {
#pragma GCC unroll 16
      for (int p = 0; p < N / 2; ++p) acc[p] = Broadcast(0.0);
    }
    // The loop over r stays rolled: unrolled, GCC hoists every load of K
    // and spills (callgrind: 1495 instead of 1276 instructions at N = 10).
#pragma GCC unroll 1
    for (int r = 0; r < cols; ++r) {
      const double* kr = k + r * N;
      const Pair y = LoadPair(kr + j);
      const Pair b0 = Pair{y[0], y[0]}, b1 = Pair{y[1], y[1]};
#pragma GCC unroll 16
      for (int p = j / 2; p < N / 2; ++p) {
        const Pair x = LoadPair(kr + 2 * p);
        col0[p] += x * b0;
        col1[p] += x * b1;
      }
      if (with_vector) {
        const Pair hr = Broadcast(h[r]);
#pragma GCC unroll 16
        for (int p = 0; p < N / 2; ++p) acc[p] += LoadPair(kr + 2 * p) * hr;
      }
    }
#pragma GCC unroll 16
    for (int p = j / 2; p < N / 2; ++p) {
      StorePair(a + j * N + 2 * p, col0[p]);
      StorePair(a + (j + 1) * N + 2 * p, col1[p]);
    }
    if (with_vector) {
#pragma GCC unroll 16
      for (int p = 0; p < N / 2; ++p) StorePair(g + 2 * p, acc[p]);
    }
  }
}

}  // namespace internal

/// Lower triangle (and the upper halves of the diagonal 2 x 2 blocks) of
/// A = K K^T into a, K column-major N x cols (K(i, r) at k[r * N + i]).
/// With K = J^T this is J^T J; with K = J it is J J^T.
template <int N>
inline void SymmetricProductLower(const double* k, int cols, double* a) {
  internal::SymmetricProduct<N, false>(k, cols, nullptr, a, nullptr);
}

/// SymmetricProductLower(k, cols, a) and ProductWithVector(k, cols, h, g)
/// in one pass (the same bits as the two calls): with K = J^T, the normal
/// matrix J^T J and the gradient J^T h of one LM step.
template <int N>
inline void SymmetricProductLowerAndVector(const double* k, int cols,
                                           const double* h, double* a,
                                           double* g) {
  internal::SymmetricProduct<N, true>(k, cols, h, a, g);
}

/// t = J^T, J column-major rows x N (leading dimension rows); t column-major
/// N x rows (leading dimension N): row r of J is t[r * N .. r * N + N).
template <int N>
inline void Transpose(const double* j, int rows, double* t) {
#pragma GCC unroll 16
  for (int c = 0; c < N; ++c) {
    const double* jc = j + c * rows;
#pragma GCC unroll 16
    for (int r = 0; r < rows; ++r) t[r * N + c] = jc[r];
  }
}

/// g = K h (N entries), K column-major N x cols (leading dimension N): each
/// g(i) summed in column order. With K = J^T from Transpose, g = J^T h.
template <int N>
inline void ProductWithVector(const double* k, int cols, const double* h,
                              double* g) {
  static_assert(N % 2 == 0, "N must be even");
  Pair acc[N / 2];
#pragma GCC unroll 16
  for (int p = 0; p < N / 2; ++p) acc[p] = Broadcast(0.0);
#pragma GCC unroll 16
  for (int r = 0; r < cols; ++r) {
    const Pair hr = Broadcast(h[r]);
    const double* kr = k + r * N;
#pragma GCC unroll 16
    for (int p = 0; p < N / 2; ++p) acc[p] += LoadPair(kr + 2 * p) * hr;
  }
#pragma GCC unroll 16
  for (int p = 0; p < N / 2; ++p) StorePair(g + 2 * p, acc[p]);
}

/// g = J^T h, J column-major Rows x cols (leading dimension Rows): one dot
/// product per column, in row order.
template <int Rows>
inline void TransposeTimesVector(const double* j, int cols, const double* h,
                                 double* g) {
#pragma GCC unroll 16
  for (int c = 0; c < cols; ++c) {
    const double* jc = j + c * Rows;
    double sum = 0.0;
#pragma GCC unroll 16
    for (int r = 0; r < Rows; ++r) sum += jc[r] * h[r];
    g[c] = sum;
  }
}

/// y -= A x, A column-major N x cols (leading dimension N): one axpy per
/// column of A, in column order.
template <int N>
inline void SubtractProduct(const double* a, int cols, const double* x,
                            double* y) {
  static_assert(N % 2 == 0, "N must be even");
  Pair acc[N / 2];
#pragma GCC unroll 16
  for (int p = 0; p < N / 2; ++p) acc[p] = LoadPair(y + 2 * p);
#pragma GCC unroll 16
  for (int c = 0; c < cols; ++c) {
    const Pair xc = Broadcast(x[c]);
    const double* ac = a + c * N;
#pragma GCC unroll 16
    for (int p = 0; p < N / 2; ++p) acc[p] -= LoadPair(ac + 2 * p) * xc;
  }
#pragma GCC unroll 16
  for (int p = 0; p < N / 2; ++p) StorePair(y + 2 * p, acc[p]);
}

/// a += lambda I (diagonal of an N x N matrix).
template <int N>
inline void AddToDiagonal(double lambda, double* a) {
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) a[i * N + i] += lambda;
}

/// In place A = L L^T (lower triangle of a replaced by L). Left-looking:
/// column j is A(:, j) minus L(:, k) L(j, k) for k = 0..j-1, each column
/// pair of rows updated together (the row above the diagonal that an odd j
/// drags along is in the upper triangle, which is scratch). Returns false,
/// leaving a partly overwritten, when a pivot is not positive (where
/// Eigen::LLT reports NumericalIssue).
template <int N>
inline bool CholeskyLower(double* a) {
  static_assert(N % 2 == 0, "N must be even");
#pragma GCC unroll 16
  for (int j = 0; j < N; ++j) {
    double* aj = a + j * N;
    const int first = j & ~1;  // first row of the pair that holds row j
#pragma GCC unroll 16
    for (int i = first; i < N; i += 2) {
      Pair v = LoadPair(aj + i);
#pragma GCC unroll 16
      for (int k = 0; k < j; ++k) {
        v -= LoadPair(a + k * N + i) * Broadcast(a[k * N + j]);
      }
      StorePair(aj + i, v);
    }
    const double d = aj[j];
    if (!(d > 0.0)) return false;
    const double ljj = std::sqrt(d);
    aj[j] = ljj;
    const double inv = 1.0 / ljj;
#pragma GCC unroll 16
    for (int i = j + 1; i < N; ++i) aj[i] *= inv;
  }
  return true;
}

/// b <- (L L^T)^{-1} b with L from CholeskyLower. The forward solve runs
/// by columns of L on row pairs (y(k) = b(k) / L(k, k), then b(i) -=
/// L(i, k) y(k) for the rows below): each b(i) still receives its terms in
/// ascending k, the scalar row-by-row order. For an even k the pair of rows
/// k, k + 1 also updates row k, whose y(k) is already taken (y has its own
/// array).
/// The backward solve is one dot product per row (its order, k ascending
/// from the diagonal, does not pair).
template <int N>
inline void CholeskySolveInPlace(const double* l, double* b) {
  static_assert(N % 2 == 0, "N must be even");
  double y[N];
  Pair rest[N / 2];
#pragma GCC unroll 16
  for (int p = 0; p < N / 2; ++p) rest[p] = LoadPair(b + 2 * p);
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {  // L y = b
    y[k] = rest[k / 2][k % 2] / l[k * N + k];
    if (k + 1 == N) break;
    const Pair yk = Broadcast(y[k]);
#pragma GCC unroll 16
    for (int p = (k + 1) / 2; p < N / 2; ++p) {
      rest[p] -= LoadPair(l + k * N + 2 * p) * yk;
    }
  }
#pragma GCC unroll 16
  for (int i = N - 1; i >= 0; --i) {  // L^T x = y
    const double* li = l + i * N;
    double sum = y[i];
#pragma GCC unroll 16
    for (int k = i + 1; k < N; ++k) sum -= li[k] * b[k];
    b[i] = sum / li[i];
  }
}

/// True when every v[0..n) is finite (any size, any alignment), exactly.
/// The fast path sums the entries over two lanes: a NaN or an infinity
/// makes the sum NaN or infinite, so a finite sum proves every entry finite
/// with one add per pair (no compare-and-branch per entry as in Eigen's
/// allFinite; 16-byte aligned data, as Eigen's heap storage is, is added
/// straight from memory, eight entries per loop trip). Only a non-finite
/// sum (a bad entry, or finite entries whose sum overflows) takes the exact
/// check, entry times 0.0 (+-0 when finite, NaN otherwise).
inline bool AllFinite(const double* v, int n) {
  Pair acc0 = Broadcast(0.0), acc1 = Broadcast(0.0);
  int i = 0;
  if ((reinterpret_cast<std::uintptr_t>(v) & 15) == 0) {
    const AliasedPair* p =
        static_cast<const AliasedPair*>(__builtin_assume_aligned(v, 16));
    const AliasedPair* const end = p + n / 8 * 4;
    for (; p != end; p += 4) {
      acc0 += p[0];
      acc1 += p[1];
      acc0 += p[2];
      acc1 += p[3];
    }
    i = n / 8 * 8;
  }
  for (; i + 2 <= n; i += 2) acc0 += LoadPair(v + i);
  if (i < n) acc1[0] += v[i];
  const Pair acc = acc0 + acc1;
  const double sum = acc[0] + acc[1];
  if (sum - sum == 0.0) return true;
  double zero_or_nan = 0.0;
  for (int e = 0; e < n; ++e) zero_or_nan += v[e] * 0.0;
  return zero_or_nan == zero_or_nan;
}

/// AllFinite(v, Count) with the loop written out for a compile-time
/// Count (the fixed-size paths' h and J): the same result.
template <int Count>
inline bool AllFinite(const double* v) {
  if ((reinterpret_cast<std::uintptr_t>(v) & 15) != 0) {
    return AllFinite(v, Count);
  }
  const AliasedPair* a =
      static_cast<const AliasedPair*>(__builtin_assume_aligned(v, 16));
  Pair acc0 = Broadcast(0.0), acc1 = Broadcast(0.0);
#pragma GCC unroll 128
  for (int p = 0; p + 1 < Count / 2; p += 2) {
    acc0 += a[p];
    acc1 += a[p + 1];
  }
  if constexpr ((Count / 2) % 2 == 1) acc0 += a[Count / 2 - 1];
  if constexpr (Count % 2 == 1) acc1[0] += v[Count - 1];
  const Pair acc = acc0 + acc1;
  const double sum = acc[0] + acc[1];
  return sum - sum == 0.0 || AllFinite(v, Count);
}

/// The sizes these kernels are instantiated for: 4, 6, 8, 10 and 12 (2-6
/// agents of two coordinates), where they beat Eigen's dynamic kernels.
/// Calls f(std::integral_constant<int, N>{}) and returns true when n is one
/// of them; returns false (f not called) otherwise.
template <typename F>
inline bool WithFixedSize(int n, F&& f) {
  switch (n) {
    case 4:
      f(std::integral_constant<int, 4>{});
      return true;
    case 6:
      f(std::integral_constant<int, 6>{});
      return true;
    case 8:
      f(std::integral_constant<int, 8>{});
      return true;
    case 10:
      f(std::integral_constant<int, 10>{});
      return true;
    case 12:
      f(std::integral_constant<int, 12>{});
      return true;
    default:
      return false;
  }
}

}  // namespace herdbench::small_dense
