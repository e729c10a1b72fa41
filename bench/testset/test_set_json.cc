#include "bench/testset/test_set_json.h"

#include <map>

#include <nlohmann/json.hpp>

#include <herdbench/sim/output/atomic_file.h>

namespace herdbench::testset {
namespace {

using Json = nlohmann::ordered_json;

Json Vector(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json Evader(const EvaderParameters& e) {
  Json j;
  if (e.kind == EvaderModelKind::kInverse) {
    j["model"] = "inverse";
    j["gamma"] = e.gamma;
  } else {
    j["model"] = "exponential";
    j["alpha"] = e.alpha;
    j["beta"] = e.beta;
    j["sigma"] = e.sigma;
    j["scare_radius"] = e.scare_radius;
  }
  return j;
}

Json Equations() {
  Json e;
  e["documentation"] =
      "docs/mathematics.md sections 2-3 (models, residual, Jacobians) and "
      "docs/testset.md (this file) of the herdbench repository";
  e["layout"] =
      "x = [p_1x, p_1y, ..., p_mx, p_my] (evaders), u = [h_1x, h_1y, ..., "
      "h_nx, h_ny] (herders), metres; d_ij = p_j - h_i, r_ij = |d_ij|";
  e["residual"] =
      "h(u) = f(x, u) - f_star with f_star = -k_f (x - x_star); solve "
      "h(u) = 0 for u from u0";
  e["inverse"] = "f_j = gamma_j * sum_i d_ij / r_ij^3";
  e["exponential"] =
      "f_j = g_j * sum_i d_ij * exp(-r_ij^2 / sigma_j^2), g_j = alpha_j if "
      "some r_ij <= scare_radius_j (scared) else beta_j * alpha_j";
  e["jacobian"] =
      "J_u = df/du, 2x2 blocks df_j/dh_i = -B_ij with inverse: B = gamma (I "
      "/ r^3 - 3 d d^T / r^5), exponential: B = g exp(-r^2/sigma^2) (I - 2 d "
      "d^T / sigma^2), the scared switch held constant";
  e["convergence"] =
      "the benchmark counts a solve as solved when ||h(u)||_2 <= 1e-3 m/s";
  e["distance"] = "start_distance = max_i |u0_i - u_star_i| (metres)";
  return e;
}

}  // namespace

std::string TestSetToJson(const TestSet& set) {
  Json root;
  root["format"] = "herdbench-testset";
  root["format_version"] = 1;
  root["name"] = set.name;
  root["seed"] = set.seed;
  root["generator_version"] = set.generator_version;
  root["root_tolerance"] = kRootTolerance;
  root["equations"] = Equations();
  std::map<std::string, int> counts;
  for (const TestProblem& p : set.problems) {
    ++counts["model:" + std::string(ToString(p.model))];
    ++counts["origin:" + std::string(ToString(p.origin))];
    ++counts["distance:" + std::string(ToString(p.distance_class))];
    ++counts["shape:" + std::string(p.shape())];
    ++counts["size:" + p.size_class()];
  }
  Json composition;
  composition["problems"] = set.problems.size();
  for (const auto& [k, v] : counts) composition[k] = v;
  root["composition"] = composition;
  Json problems = Json::array();
  for (const TestProblem& p : set.problems) {
    Json j;
    j["id"] = p.id;
    j["index"] = p.index;
    j["labels"] = {{"model", ToString(p.model)},
                   {"size_class", p.size_class()},
                   {"shape", p.shape()},
                   {"distance_class", ToString(p.distance_class)},
                   {"origin", ToString(p.origin)},
                   {"instance", p.instance}};
    j["m"] = p.num_evaders();
    j["n"] = p.num_herders;
    j["k_f"] = p.k_f;
    Json evaders = Json::array();
    for (const EvaderParameters& e : p.evaders) evaders.push_back(Evader(e));
    j["evaders"] = evaders;
    j["x"] = Vector(p.x);
    j["x_star"] = Vector(p.x_star);
    j["f_star"] = Vector(p.f_star);
    j["u0"] = Vector(p.u0);
    j["u_star"] = Vector(p.u_star);
    j["root_residual"] = p.root_residual;
    j["start_distance"] = p.start_distance;
    j["start_residual"] = p.start_residual;
    problems.push_back(j);
  }
  root["problems"] = problems;
  return root.dump(1) + "\n";
}

void ExportTestSet(const TestSet& set, const std::string& path) {
  WriteFileAtomically(path, TestSetToJson(set));
}

}  // namespace herdbench::testset
