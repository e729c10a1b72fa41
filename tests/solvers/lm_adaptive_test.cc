// lm-adaptive's two evaluation orders: with a Jacobian that comes with the
// residual (ResidualFunction::JacobianComesWithResidual) it asks for J at
// every trial point; otherwise only once a trial is accepted. The iterates
// must not depend on which: same u bit for bit, same iterations and
// residual evaluations, on the fixed-size path (10 x 10), the dynamic one
// (30 x 30) and the wide dual form (4 x 8).
#include <gtest/gtest.h>

#include <memory>

#include <herdbench/solvers/root_solver.h>
#include <herdbench/solvers/solver_registry.h>
#include <herdbench/tests/support/planted_problems.h>

namespace herdbench {
namespace {

using testing::PlantedProblem;

/// A planted problem that says its Jacobian comes with the residual, or not.
class FlaggedProblem final : public ResidualFunction {
 public:
  FlaggedProblem(PlantedProblem& inner, bool comes_with_residual)
      : inner_(inner), comes_with_residual_(comes_with_residual) {}
  int num_unknowns() const override { return inner_.num_unknowns(); }
  int num_equations() const override { return inner_.num_equations(); }
  bool Evaluate(const double* u, double* h, double* J) override {
    return inner_.Evaluate(u, h, J);
  }
  bool JacobianComesWithResidual() const override {
    return comes_with_residual_;
  }

 private:
  PlantedProblem& inner_;
  bool comes_with_residual_;
};

TEST(LmAdaptive, JacobianAtTheTrialPointGivesTheSameIterates) {
  struct Size {
    int m, n;
  };
  for (const Size size : {Size{10, 10}, Size{30, 30}, Size{4, 8}}) {
    for (const double distance : {0.3, 2.0}) {
      PlantedProblem problem(size.m, size.n, 17);
      const Eigen::VectorXd start = problem.StartAtDistance(distance, 5);
      SolveReport reports[2];
      Eigen::VectorXd ends[2];
      for (int fused = 0; fused < 2; ++fused) {
        std::unique_ptr<RootSolver> solver =
            MakeRootSolverOrThrow("lm-adaptive");
        CommonOptions options;
        options.residual_tolerance = 1e-10;
        options.max_iterations = 200;
        ProblemSize problem_size;
        problem_size.num_equations = size.m;
        problem_size.num_unknowns = size.n;
        solver->Setup(problem_size, options);
        FlaggedProblem flagged(problem, fused == 1);
        ends[fused] = start;
        reports[fused] = solver->Solve(flagged, ends[fused]);
      }
      const std::string where = std::to_string(size.m) + "x" +
                                std::to_string(size.n) + " from " +
                                std::to_string(distance);
      EXPECT_EQ(reports[0].status, SolveStatus::kConverged) << where;
      EXPECT_EQ(reports[1].status, reports[0].status) << where;
      EXPECT_EQ(reports[1].iterations, reports[0].iterations) << where;
      EXPECT_EQ(reports[1].residual_evaluations,
                reports[0].residual_evaluations)
          << where;
      for (int i = 0; i < size.n; ++i) {
        EXPECT_EQ(ends[1][i], ends[0][i]) << where << ", entry " << i;
      }
      // Fused: J at the start and at every trial; otherwise at the start and
      // after every accepted trial that did not end the solve.
      EXPECT_EQ(reports[1].jacobian_evaluations,
                reports[1].residual_evaluations)
          << where;
      EXPECT_LT(reports[0].jacobian_evaluations,
                reports[0].residual_evaluations)
          << where;
      EXPECT_GE(reports[0].jacobian_evaluations, 1) << where;
    }
  }
}

}  // namespace
}  // namespace herdbench
