// The suite's shared inputs (bench/suite/problem_sets.h): seeded random herds
// with a known root near the start (scaling family) and the cached reference
// sequence of a Table I run (replay, direct/wrapped families).
#include "bench/suite/problem_sets.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <herdbench/control/herding_residual.h>
#include <herdbench/models/dimension.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {
namespace {

struct HerdSize {
  int m, n;
};

std::string SizeName(const ::testing::TestParamInfo<HerdSize>& info) {
  return "m" + std::to_string(info.param.m) + "n" +
         std::to_string(info.param.n);
}

/// h(x, u) of the problem at its sample.
Eigen::VectorXd Residual(HerdingProblem& problem, const Eigen::VectorXd& u) {
  HerdingResidual residual(problem);
  Eigen::VectorXd h(residual.num_equations());
  EXPECT_TRUE(residual.Evaluate(u.data(), h.data(), nullptr));
  return h;
}

class RandomHerdProblemTest : public ::testing::TestWithParam<HerdSize> {};

TEST_P(RandomHerdProblemTest, HasTheDocumentedSizes) {
  const auto [m, n] = GetParam();
  const RandomHerdProblem p = MakeRandomHerdProblem(m, n, 42);
  ASSERT_NE(p.problem, nullptr);
  EXPECT_EQ(p.problem->num_evaders(), m);
  EXPECT_EQ(p.problem->num_herders(), n);
  EXPECT_EQ(p.problem->x().size(), kDim * m);
  EXPECT_EQ(p.root.size(), kDim * n);
  EXPECT_EQ(p.start.size(), kDim * n);
  EXPECT_DOUBLE_EQ(p.problem->k_f(), 0.25);
}

TEST_P(RandomHerdProblemTest, ResidualVanishesAtTheRoot) {
  const auto [m, n] = GetParam();
  RandomHerdProblem p = MakeRandomHerdProblem(m, n, 7);
  EXPECT_LT(Residual(*p.problem, p.root).lpNorm<Eigen::Infinity>(), 1e-12);
  // ... and not at the start, so a solver has work to do.
  EXPECT_GT(Residual(*p.problem, p.start).norm(), 1e-3);
}

TEST_P(RandomHerdProblemTest, StartIsTenCentimetresPerHerderFromTheRoot) {
  const auto [m, n] = GetParam();
  const RandomHerdProblem p = MakeRandomHerdProblem(m, n, 3);
  for (int i = 0; i < n; ++i) {
    const double d = (p.start.segment<kDim>(kDim * i) -
                      p.root.segment<kDim>(kDim * i))
                         .norm();
    EXPECT_NEAR(d, 0.1, 1e-12) << "herder " << i;
  }
  EXPECT_NEAR((p.start - p.root).norm(), 0.1 * std::sqrt(n), 1e-12);
}

TEST_P(RandomHerdProblemTest, SameSeedGivesTheSameProblem) {
  const auto [m, n] = GetParam();
  RandomHerdProblem a = MakeRandomHerdProblem(m, n, 1234);
  RandomHerdProblem b = MakeRandomHerdProblem(m, n, 1234);
  EXPECT_EQ(a.problem->x(), b.problem->x());
  EXPECT_EQ(a.root, b.root);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.problem->reference_position(), b.problem->reference_position());
  EXPECT_EQ(Residual(*a.problem, a.start), Residual(*b.problem, b.start));
}

TEST_P(RandomHerdProblemTest, DifferentSeedsGiveDifferentProblems) {
  const auto [m, n] = GetParam();
  const RandomHerdProblem a = MakeRandomHerdProblem(m, n, 1);
  const RandomHerdProblem b = MakeRandomHerdProblem(m, n, 2);
  EXPECT_NE(a.problem->x(), b.problem->x());
  EXPECT_NE(a.root, b.root);
  EXPECT_NE(a.start, b.start);
}

TEST_P(RandomHerdProblemTest, LmAdaptiveConvergesFromTheStart) {
  const auto [m, n] = GetParam();
  for (std::uint32_t seed : {11u, 12u, 13u}) {
    RandomHerdProblem p = MakeRandomHerdProblem(m, n, seed);
    HerdingResidual residual(*p.problem);
    const auto solver = MakeRootSolverOrThrow("lm-adaptive");
    CommonOptions options;
    options.residual_tolerance = 1e-6;
    options.max_iterations = 1000;
    solver->Setup({kDim * n, kDim * m}, options);
    Eigen::VectorXd u = p.start;
    const SolveReport report = solver->Solve(residual, u);
    EXPECT_EQ(report.status, SolveStatus::kConverged)
        << "seed " << seed << ": " << ToString(report.status);
    EXPECT_LE(report.residual_norm, 1e-6) << "seed " << seed;
    EXPECT_LE(Residual(*p.problem, u).norm(), 1e-6) << "seed " << seed;
    // The root it found is the one near the start, not some far one.
    EXPECT_LT((u - p.start).norm(), 0.5 * std::sqrt(n)) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, RandomHerdProblemTest,
                         ::testing::Values(HerdSize{5, 5}, HerdSize{20, 20},
                                           HerdSize{5, 10}),
                         SizeName);

TEST(RandomHerdProblem, OneEvaderOneHerderIsAllowed) {
  RandomHerdProblem p = MakeRandomHerdProblem(1, 1, 5);
  EXPECT_LT(Residual(*p.problem, p.root).norm(), 1e-12);
}

TEST(RandomHerdProblem, RejectsFewerHerdersThanEvaders) {
  EXPECT_THROW(MakeRandomHerdProblem(5, 4, 1), std::invalid_argument);
  EXPECT_THROW(MakeRandomHerdProblem(2, 1, 1), std::invalid_argument);
}

TEST(RandomHerdProblem, RejectsNoEvaders) {
  EXPECT_THROW(MakeRandomHerdProblem(0, 0, 1), std::invalid_argument);
  EXPECT_THROW(MakeRandomHerdProblem(0, 3, 1), std::invalid_argument);
  EXPECT_THROW(MakeRandomHerdProblem(-1, 3, 1), std::invalid_argument);
}

TEST(ReferenceSequence, TableOneInverseStartsAtTheScenarioState) {
  const ReferenceSequence& seq = GetReferenceSequence("table1-inverse");
  ASSERT_EQ(seq.samples.size(), 2000u);
  const Scenario& s = seq.scenario;
  EXPECT_EQ(s.controller.design, ControllerDesign::kImplicit);
  EXPECT_EQ(s.solver.name, "lm");
  EXPECT_EQ(s.solver.k_max, 20);  // the paper's protocol, k_max kept
  const RecordedSample& first = seq.samples.front();
  ASSERT_EQ(first.x.size(), kDim * s.num_evaders());
  ASSERT_EQ(first.u.size(), kDim * s.num_herders());
  EXPECT_EQ(first.t, 0.0);
  for (int j = 0; j < s.num_evaders(); ++j) {
    EXPECT_EQ(first.x[kDim * j], s.evaders[j].position[0]) << "evader " << j;
    EXPECT_EQ(first.x[kDim * j + 1], s.evaders[j].position[1])
        << "evader " << j;
  }
  for (int i = 0; i < s.num_herders(); ++i) {
    EXPECT_EQ(first.u[kDim * i], s.herders[i][0]) << "herder " << i;
    EXPECT_EQ(first.u[kDim * i + 1], s.herders[i][1]) << "herder " << i;
  }
  // Samples are T apart and the herd moves.
  EXPECT_NEAR(seq.samples[1].t, s.T, 1e-15);
  EXPECT_NEAR(seq.samples.back().t, 1999 * s.T, 1e-9);
  EXPECT_NE(seq.samples.back().x, first.x);
}

TEST(ReferenceSequence, IsCached) {
  const ReferenceSequence& a = GetReferenceSequence("table1-inverse");
  const ReferenceSequence& b = GetReferenceSequence("table1-inverse");
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(&a.samples.front(), &b.samples.front());
}

TEST(ReferenceSequence, UnknownScenarioThrows) {
  EXPECT_THROW(GetReferenceSequence("no-such-scenario"), ScenarioError);
}

}  // namespace
}  // namespace herdbench::bench
