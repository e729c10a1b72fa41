#pragma once

// One root problem of a test set: h(u) = f(x, u) - f*(x) = 0 for the herder
// positions u, with f* = -K_f (x - x*) of a static reference x*, a warm
// start u0 and a verified root u*. Everything needed to evaluate h and J_u
// is stored; nothing refers to a scenario file or a backend.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <herdbench/models/evader_parameters.h>
#include <herdbench/models/herding_problem.h>

namespace herdbench::testset {

/// Model class of a herd: all Inverse, all Exponential, or mixed.
enum class ModelClass { kInverse, kExponential, kMixed };
/// Where a problem comes from: a planted root (u* chosen, then f* :=
/// f(x, u*)) or a snapshot (x_k, u_k) of a closed loop with a solved root.
enum class Origin { kPlanted, kSnapshot };
/// Distance class of the warm start: max over herders of |u0_i - u*_i|.
enum class DistanceClass { kNear, kMid, kFar };

const char* ToString(ModelClass c);
const char* ToString(Origin c);
const char* ToString(DistanceClass c);

/// The interval (low, high] of a distance class in metres: near (0, 0.1],
/// mid (0.1, 0.5], far (0.5, 3].
void DistanceBounds(DistanceClass c, double* low, double* high);

struct TestProblem {
  int index = 0;   ///< position in the set, 0-based
  std::string id;  ///< "<set name>/<index, 3 digits>", e.g. "herd-v1/017"
  ModelClass model = ModelClass::kInverse;
  Origin origin = Origin::kPlanted;
  DistanceClass distance_class = DistanceClass::kNear;
  int instance = 0;  ///< 0, 1, ... within its combination of labels
  /// Herd: one entry per evader (its model and parameters); m = size.
  std::vector<EvaderParameters> evaders;
  int num_herders = 0;        ///< n
  double k_f = 0.25;          ///< K_f (times the identity)
  Eigen::VectorXd x;          ///< evader positions (2m)
  Eigen::VectorXd x_star;     ///< static reference (2m)
  Eigen::VectorXd f_star;     ///< -K_f (x - x*) (2m), stored for convenience
  Eigen::VectorXd u0;         ///< warm start (2n)
  Eigen::VectorXd u_star;     ///< the verified root (2n)
  double root_residual = 0;   ///< ||h(u*)||_2 as verified at generation
  double start_distance = 0;  ///< max_i |u0_i - u*_i| (metres)
  double start_residual = 0;  ///< ||h(u0)||_2

  int num_evaders() const { return static_cast<int>(evaders.size()); }
  bool wide() const { return num_herders > num_evaders(); }
  /// "square" or "wide".
  const char* shape() const { return wide() ? "wide" : "square"; }
  /// "m:<m>,n:<n>" (the size class).
  std::string size_class() const;
};

/// The problem as a HerdingProblem with its sample (x, t = 0) set, analytic
/// Jacobian. Throws std::invalid_argument on inconsistent sizes.
std::unique_ptr<HerdingProblem> MakeHerdingProblem(const TestProblem& p);

/// ||h(u)||_2 of `problem` at its current sample (+inf when not finite).
double ResidualNorm(HerdingProblem& problem, const Eigen::VectorXd& u);

/// max over herders of the distance between a_i and b_i (metres).
double MaxHerderDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace herdbench::testset
