// TestSetRunner and its summaries, the results label, and the JSON export
// evaluated independently of the library (the export must suffice to
// compute h in another tool).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/testset/test_set.h"
#include "bench/testset/test_set_json.h"
#include "bench/testset/test_set_results.h"
#include "bench/testset/test_set_runner.h"
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::testset {
namespace {

TEST(ShiftedGeometricMean, KnownValues) {
  EXPECT_DOUBLE_EQ(ShiftedGeometricMean({}, 1), 0.0);
  EXPECT_NEAR(ShiftedGeometricMean({1, 7}, 1), std::sqrt(16.0) - 1, 1e-12);
  EXPECT_NEAR(ShiftedGeometricMean({3, 3, 3}, kTimeShift), 3, 1e-12);
}

TEST(Summarise, FailuresEnterAtTheLimitsAndNotApplicableIsApart) {
  const TestSet& set = DefaultTestSet();
  RunSettings settings;
  settings.time_limit_s = 1.0;
  settings.iteration_cap = 1000;
  std::vector<ProblemResult> r(3);
  r[0] = {0, true, true, 1e-4, 4};
  r[1] = {1, true, false, 2e-4, 7};  // failed: enters at 1 s, 1000 iterations
  r[2] = {2, false, false, 0, 0};    // not applicable
  const ClassStats s = Summarise(set, r, settings);
  EXPECT_EQ(s.problems, 3);
  EXPECT_EQ(s.not_applicable, 1);
  EXPECT_EQ(s.applicable, 2);
  EXPECT_EQ(s.solved, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  EXPECT_NEAR(s.sgm_time_s,
              std::sqrt((1e-4 + kTimeShift) * (1.0 + kTimeShift)) - kTimeShift,
              1e-12);
  EXPECT_NEAR(s.sgm_time_solved_s, 1e-4, 1e-12);
  EXPECT_NEAR(s.sgm_iterations, std::sqrt(5.0 * 1001.0) - 1, 1e-9);
}

TEST(TestSetRunner, LmSolvesTheNearPlantedSquareProblemsAndSkipsNothing) {
  const TestSet& set = DefaultTestSet();
  std::vector<int> chosen;
  for (const TestProblem& p : set.problems) {
    if (p.origin == Origin::kPlanted &&
        p.distance_class == DistanceClass::kNear && !p.wide() &&
        p.num_evaders() <= 5 && p.model == ModelClass::kInverse) {
      chosen.push_back(p.index);
    }
  }
  ASSERT_EQ(chosen.size(), 6u);  // sizes 2, 3, 5 x 2 instances
  RunSettings settings;
  settings.solver = "lm";
  TestSetRunner runner(set, chosen, settings);
  std::vector<ProblemResult> results;
  runner.RunPass(&results);
  ASSERT_EQ(results.size(), chosen.size());
  for (const ProblemResult& r : results) {
    EXPECT_TRUE(r.applicable);
    EXPECT_TRUE(r.solved) << set.problems[r.index].id;
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.time_s, 0);
  }
  // The same verdicts and iteration counts in a second pass.
  std::vector<ProblemResult> again;
  runner.RunPass(&again);
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(again[i].iterations, results[i].iterations);
  }
}

TEST(TestSetRunner, SquareOnlyBackendMarksWideProblemsNotApplicable) {
  std::string square_only;
  for (const std::string& name : RegisteredSolverNames()) {
    auto s = MakeRootSolverOrThrow(name);
    if (s->available() && !s->capabilities().Has(Capability::kWideSystems)) square_only = name;
  }
  if (square_only.empty()) GTEST_SKIP() << "no square-only backend built in";
  const TestSet& set = DefaultTestSet();
  std::vector<int> chosen;
  for (const TestProblem& p : set.problems) {
    if (p.num_evaders() == 2 && p.distance_class == DistanceClass::kNear &&
        p.instance == 0 && p.model == ModelClass::kInverse) {
      chosen.push_back(p.index);
    }
  }
  RunSettings settings;
  settings.solver = square_only;
  TestSetRunner runner(set, chosen, settings);
  std::vector<ProblemResult> results;
  runner.RunPass(&results);
  for (const ProblemResult& r : results) {
    EXPECT_EQ(r.applicable, !set.problems[r.index].wide());
  }
  const ClassStats s = Summarise(set, results, settings);
  EXPECT_EQ(s.not_applicable, 2);  // 2x4 planted and snapshot
  EXPECT_EQ(s.applicable, 2);
}

TEST(ResultsLabel, RoundTrip) {
  const TestSet& set = DefaultTestSet();
  std::vector<ProblemResult> r = {{0, true, true, 12.5e-6, 4},
                                  {5, true, false, 1.0, 1000},
                                  {7, false, false, 0, 0}};
  const std::string label = FormatResultsLabel(set, "Lib 1.2 | x", r);
  LabelledResults back;
  std::string error;
  // A library text with " | " would be ambiguous: not what backends write,
  // and then the parser takes the first two separators.
  ASSERT_TRUE(
      ParseResultsLabel(FormatResultsLabel(set, "Lib 1.2", r), &back, &error))
      << error;
  EXPECT_EQ(back.set, "herd-v1");
  EXPECT_EQ(back.seed, 1u);
  EXPECT_EQ(back.generator, kGeneratorVersion);
  EXPECT_EQ(back.library, "Lib 1.2");
  ASSERT_EQ(back.results.size(), 3u);
  EXPECT_TRUE(back.results[0].solved);
  EXPECT_NEAR(back.results[0].time_s, 12.5e-6, 1e-12);
  EXPECT_EQ(back.results[1].iterations, 1000);
  EXPECT_FALSE(back.results[1].solved);
  EXPECT_FALSE(back.results[2].applicable);
  EXPECT_EQ(back.results[2].index, 7);
  EXPECT_FALSE(ParseResultsLabel("lm 1.0", &back, &error));
  EXPECT_FALSE(ParseResultsLabel("herd-v1 seed=1 generator=g | l | results 3:X",
                                 &back, &error));
  EXPECT_FALSE(ParseResultsLabel(
      "herd-v1 seed=1 generator=g | l | results 3:S:4:5x", &back, &error));
  (void)label;
}

/// f_j of one evader from the exported fields (docs/mathematics.md §2).
Eigen::Vector2d Velocity(const nlohmann::json& e, const Eigen::Vector2d& p,
                         const std::vector<Eigen::Vector2d>& herders) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (e["model"] == "inverse") {
    for (const auto& h : herders) {
      const Eigen::Vector2d d = p - h;
      f += e["gamma"].get<double>() * d / std::pow(d.norm(), 3);
    }
    return f;
  }
  bool scared = false;
  for (const auto& h : herders) {
    scared = scared || (p - h).norm() <= e["scare_radius"].get<double>();
  }
  const double g =
      e["alpha"].get<double>() * (scared ? 1.0 : e["beta"].get<double>());
  const double s2 = std::pow(e["sigma"].get<double>(), 2);
  for (const auto& h : herders) {
    const Eigen::Vector2d d = p - h;
    f += g * d * std::exp(-d.squaredNorm() / s2);
  }
  return f;
}

double ExportedResidual(const nlohmann::json& p, const char* which) {
  std::vector<Eigen::Vector2d> herders;
  const auto& u = p[which];
  for (std::size_t i = 0; i + 1 < u.size(); i += 2) {
    herders.emplace_back(u[i].get<double>(), u[i + 1].get<double>());
  }
  double sum = 0;
  const double k_f = p["k_f"];
  for (std::size_t j = 0; j < p["evaders"].size(); ++j) {
    const Eigen::Vector2d x(p["x"][2 * j].get<double>(),
                            p["x"][2 * j + 1].get<double>());
    const Eigen::Vector2d xs(p["x_star"][2 * j].get<double>(),
                             p["x_star"][2 * j + 1].get<double>());
    const Eigen::Vector2d h =
        Velocity(p["evaders"][j], x, herders) + k_f * (x - xs);
    sum += h.squaredNorm();
  }
  return std::sqrt(sum);
}

TEST(TestSetJson, ExportSufficesToEvaluateTheResidual) {
  const TestSet& set = DefaultTestSet();
  const nlohmann::json j = nlohmann::json::parse(TestSetToJson(set));
  EXPECT_EQ(j["format"], "herdbench-testset");
  EXPECT_EQ(j["name"], "herd-v1");
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["generator_version"], kGeneratorVersion);
  EXPECT_EQ(j["composition"]["problems"], 324);
  EXPECT_TRUE(j["equations"].contains("inverse"));
  ASSERT_EQ(j["problems"].size(), set.problems.size());
  for (std::size_t i = 0; i < set.problems.size(); ++i) {
    const auto& p = j["problems"][i];
    EXPECT_EQ(p["id"], set.problems[i].id);
    for (const char* key :
         {"model", "size_class", "shape", "distance_class", "origin"}) {
      EXPECT_TRUE(p["labels"].contains(key)) << key;
    }
    // Our own evaluation of the exported numbers: the roots hold.
    EXPECT_LE(ExportedResidual(p, "u_star"), 10 * kRootTolerance) << p["id"];
    EXPECT_NEAR(ExportedResidual(p, "u0"), set.problems[i].start_residual,
                1e-9 * (1 + set.problems[i].start_residual));
    // Round-trip precision of the doubles.
    EXPECT_EQ(p["u0"][0].get<double>(), set.problems[i].u0[0]);
  }
}

}  // namespace
}  // namespace herdbench::testset
