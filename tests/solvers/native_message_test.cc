// The report owns the library's message: it survives the solver that wrote
// it, and a message longer than the inline capacity keeps its beginning.
#include <herdbench/solvers/native_message.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <herdbench/solvers/solver_registry.h>
#include <herdbench/tests/support/planted_problems.h>

namespace herdbench {
namespace {

TEST(NativeMessage, CopiesItsText) {
  std::string source = "KIN_LINESEARCH_NONCONV";
  NativeMessage m = source;
  source.assign(source.size(), 'x');  // the library reuses its storage
  EXPECT_EQ(m, "KIN_LINESEARCH_NONCONV");
  EXPECT_EQ(m.size(), 22u);
  std::ostringstream out;
  out << m;
  EXPECT_EQ(out.str(), "KIN_LINESEARCH_NONCONV");
  EXPECT_TRUE(NativeMessage().empty());
}

TEST(NativeMessage, LongTextKeepsItsBeginning) {
  const std::string text(NativeMessage::kCapacity + 50, 'a');
  const NativeMessage m = std::string_view(text);
  EXPECT_EQ(m.size(), NativeMessage::kCapacity);
  EXPECT_EQ(m.view(),
            std::string_view(text).substr(0, NativeMessage::kCapacity));
}

TEST(NativeMessage, OutlivesTheSolverThatWroteIt) {
  // Every backend that is built in: the report is read after its solver is
  // destroyed (under the sanitizers a view into the solver's storage would
  // be a use after free).
  for (const std::string& name : RegisteredSolverNames()) {
    SolveReport report;
    std::string while_alive;
    {
      auto solver = MakeRootSolverOrThrow(name);
      if (!solver->available()) continue;
      testing::PlantedProblem problem(4, 4, 7);
      solver->Setup({4, 4}, CommonOptions(), BackendOptions());
      Eigen::VectorXd u = problem.StartAtDistance(0.5, 3);
      report = solver->Solve(problem, u);
      while_alive = std::string(report.native_message);
    }
    EXPECT_EQ(std::string(report.native_message), while_alive) << name;
  }
}

}  // namespace
}  // namespace herdbench
