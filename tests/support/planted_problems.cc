#include <herdbench/tests/support/planted_problems.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace herdbench::testing {
namespace {

Eigen::MatrixXd Gaussian(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd g(rows, cols);
  // Fill column by column in a fixed order so results depend on the seed only.
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) g(i, j) = normal(rng);
  }
  return g;
}

Eigen::VectorXd RandomUnit(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Eigen::VectorXd d = Gaussian(n, 1, rng);
  while (d.norm() == 0.0) d = Gaussian(n, 1, rng);
  return d / d.norm();
}

Eigen::MatrixXd RandomOrthogonal(int n, std::mt19937& rng) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Gaussian(n, n, rng));
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

void CheckSizes(int m, int n) {
  if (m < 1 || n < m) {
    throw std::invalid_argument("planted problem needs 1 <= m <= n");
  }
}

}  // namespace

// ---- PlantedProblem ---------------------------------------------------------

PlantedProblem::PlantedProblem(int num_equations, int num_unknowns,
                               std::uint32_t seed, double c)
    : c_(c) {
  const int m = num_equations, n = num_unknowns;
  CheckSizes(m, n);
  std::mt19937 rng(seed);
  const double scale = 1.0 / std::sqrt(static_cast<double>(n));
  A_ = 0.5 * scale * Gaussian(m, n, rng);
  A_.leftCols(m).diagonal().array() += 2.0;
  B_ = scale * Gaussian(m, n, rng);
  root_ = Gaussian(n, 1, rng);
  bu_.resize(m);
  b_.resize(m);
  MoveRoot(Eigen::VectorXd::Zero(n));
}

void PlantedProblem::MoveRoot(const Eigen::Ref<const Eigen::VectorXd>& delta) {
  root_ += delta;
  bu_.noalias() = B_ * root_;
  b_.noalias() = A_ * root_;
  b_ += c_ * bu_.array().tanh().matrix();
}

bool PlantedProblem::Evaluate(const double* u, double* h, double* J) {
  const int m = num_equations(), n = num_unknowns();
  const Eigen::Map<const Eigen::VectorXd> x(u, n);
  bu_.noalias() = B_ * x;
  bu_ = bu_.array().tanh().matrix();
  bool finite = true;
  if (h != nullptr) {
    Eigen::Map<Eigen::VectorXd> hv(h, m);
    hv.noalias() = A_ * x;
    hv += c_ * bu_ - b_;
    finite = finite && hv.allFinite();
  }
  if (J != nullptr) {
    Eigen::Map<Eigen::MatrixXd> Jm(J, m, n);
    Jm = A_;
    for (int i = 0; i < m; ++i) {
      Jm.row(i) += (c_ * (1.0 - bu_[i] * bu_[i])) * B_.row(i);
    }
    finite = finite && Jm.allFinite();
  }
  return finite;
}

Eigen::VectorXd PlantedProblem::StartAtDistance(double distance,
                                                std::uint32_t seed) const {
  return root_ + distance * RandomUnit(num_unknowns(), seed);
}

// ---- SingularAtRootProblem --------------------------------------------------

SingularAtRootProblem::SingularAtRootProblem(int n, std::uint32_t seed)
    : inner_(n, n, seed) {
  root_ = inner_.root();
  inner_.MoveRoot(-inner_.root());  // inner root at w = 0
  w_.resize(n);
}

bool SingularAtRootProblem::Evaluate(const double* u, double* h, double* J) {
  const int n = num_unknowns();
  w_ = Eigen::Map<const Eigen::VectorXd>(u, n) - root_;
  if (!inner_.Evaluate(w_.data(), h, J)) return false;
  if (h != nullptr) h[0] = w_[0] * w_[0];
  if (J != nullptr) {
    Eigen::Map<Eigen::MatrixXd> Jm(J, n, n);
    Jm.row(0).setZero();
    Jm(0, 0) = 2.0 * w_[0];
  }
  return true;
}

Eigen::VectorXd SingularAtRootProblem::StartAtDistance(
    double distance, std::uint32_t seed) const {
  return root_ + distance * RandomUnit(num_unknowns(), seed);
}

// ---- NearSingularProblem ----------------------------------------------------

NearSingularProblem::NearSingularProblem(int n, std::uint32_t seed,
                                         double condition) {
  CheckSizes(n, n);
  std::mt19937 rng(seed);
  const Eigen::MatrixXd Q = RandomOrthogonal(n, rng);
  const Eigen::MatrixXd R = RandomOrthogonal(n, rng);
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) {
    const double f = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
    s[i] = std::pow(condition, -f);  // 1 ... 1/condition
  }
  M_ = Q * s.asDiagonal() * R.transpose();
  root_ = Gaussian(n, 1, rng);
  w_.resize(n);
}

bool NearSingularProblem::Evaluate(const double* u, double* h, double* J) {
  const int n = num_unknowns();
  w_ = Eigen::Map<const Eigen::VectorXd>(u, n) - root_;
  if (h != nullptr) {
    Eigen::Map<Eigen::VectorXd> hv(h, n);
    hv.noalias() = M_ * w_;
    hv += q_ * w_.cwiseAbs2();
  }
  if (J != nullptr) {
    Eigen::Map<Eigen::MatrixXd> Jm(J, n, n);
    Jm = M_;
    Jm.diagonal() += 2.0 * q_ * w_;
  }
  return w_.allFinite();
}

Eigen::VectorXd NearSingularProblem::StartAtDistance(
    double distance, std::uint32_t seed) const {
  return root_ + distance * RandomUnit(num_unknowns(), seed);
}

// ---- FailingProblem ---------------------------------------------------------

FailingProblem::FailingProblem(int num_equations, int num_unknowns,
                               std::uint32_t seed, Mode mode,
                               int fail_from_call)
    : inner_(num_equations, num_unknowns, seed),
      mode_(mode),
      fail_from_call_(fail_from_call) {}

bool FailingProblem::Evaluate(const double* u, double* h, double* J) {
  ++calls_;
  if (calls_ < fail_from_call_) return inner_.Evaluate(u, h, J);
  if (mode_ == Mode::kReturnFalse) return false;
  if (mode_ == Mode::kThrow) {
    throw std::runtime_error("planted evaluation failure");
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int m = num_equations(), n = num_unknowns();
  if (h != nullptr) Eigen::Map<Eigen::VectorXd>(h, m).setConstant(nan);
  if (J != nullptr) Eigen::Map<Eigen::MatrixXd>(J, m, n).setConstant(nan);
  return true;  // the NaN is for the solver to notice
}

// ---- UnreachableRootProblem -------------------------------------------------

bool UnreachableRootProblem::Evaluate(const double* u, double* h, double* J) {
  const Eigen::Map<const Eigen::VectorXd> x(u, n_);
  if (h != nullptr) {
    Eigen::Map<Eigen::VectorXd>(h, n_) = x.cwiseAbs2().array() + 1.0;
  }
  if (J != nullptr) {
    Eigen::Map<Eigen::MatrixXd> Jm(J, n_, n_);
    Jm.setZero();
    Jm.diagonal() = 2.0 * x;
  }
  return x.allFinite();
}

Eigen::VectorXd UnreachableRootProblem::Start(std::uint32_t seed) const {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  Eigen::VectorXd u(n_);
  for (int i = 0; i < n_; ++i) u[i] = uniform(rng);
  return u;
}

}  // namespace herdbench::testing
