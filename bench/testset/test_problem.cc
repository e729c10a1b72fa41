#include "bench/testset/test_problem.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <herdbench/models/static_reference.h>

namespace herdbench::testset {

const char* ToString(ModelClass c) {
  switch (c) {
    case ModelClass::kInverse:
      return "inverse";
    case ModelClass::kExponential:
      return "exponential";
    case ModelClass::kMixed:
      return "mixed";
  }
  return "?";
}

const char* ToString(Origin c) {
  return c == Origin::kPlanted ? "planted" : "snapshot";
}

const char* ToString(DistanceClass c) {
  switch (c) {
    case DistanceClass::kNear:
      return "near";
    case DistanceClass::kMid:
      return "mid";
    case DistanceClass::kFar:
      return "far";
  }
  return "?";
}

void DistanceBounds(DistanceClass c, double* low, double* high) {
  switch (c) {
    case DistanceClass::kNear:
      *low = 0.0;
      *high = 0.1;
      return;
    case DistanceClass::kMid:
      *low = 0.1;
      *high = 0.5;
      return;
    case DistanceClass::kFar:
      *low = 0.5;
      *high = 3.0;
      return;
  }
}

std::string TestProblem::size_class() const {
  return "m:" + std::to_string(num_evaders()) +
         ",n:" + std::to_string(num_herders);
}

std::unique_ptr<HerdingProblem> MakeHerdingProblem(const TestProblem& p) {
  const int m = p.num_evaders();
  if (p.x.size() != kDim * m || p.x_star.size() != kDim * m ||
      p.u0.size() != kDim * p.num_herders ||
      p.u_star.size() != kDim * p.num_herders) {
    throw std::invalid_argument("test problem " + p.id +
                                ": inconsistent sizes");
  }
  auto reference = std::make_shared<StaticReference>(
      std::vector<double>(p.x_star.data(), p.x_star.data() + p.x_star.size()));
  auto problem = std::make_unique<HerdingProblem>(
      Herd(p.evaders), p.num_herders, reference, p.k_f,
      JacobianMethod::kAnalytic);
  problem->SetSample(p.x, 0.0);
  return problem;
}

double ResidualNorm(HerdingProblem& problem, const Eigen::VectorXd& u) {
  Eigen::VectorXd h(problem.state_size());
  if (!problem.Evaluate(u.data(), h.data())) {
    return std::numeric_limits<double>::infinity();
  }
  const double norm = h.norm();
  return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
}

double MaxHerderDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double worst = 0;
  for (Eigen::Index i = 0; i + 1 < a.size(); i += kDim) {
    worst = std::max(worst, (a.segment<kDim>(i) - b.segment<kDim>(i)).norm());
  }
  return worst;
}

}  // namespace herdbench::testset
