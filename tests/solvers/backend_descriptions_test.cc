// One description per backend, read by the real class and its stub alike.
#include "solvers/backend_descriptions.h"

#include <gtest/gtest.h>

#include <string>

#include "solvers/solver_errors.h"
#include "solvers/solver_registry.h"
#include "solvers/unavailable_root_solver.h"

namespace herdbench {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool SameCapabilities(const SolverCapabilities& a,
                      const SolverCapabilities& b) {
  return a.wide_systems == b.wide_systems &&
         a.needs_jacobian == b.needs_jacobian &&
         a.thread_safe == b.thread_safe &&
         a.allocation_free == b.allocation_free && a.bounds == b.bounds &&
         a.tall_systems == b.tall_systems;
}

TEST(BackendDescriptions, TheRegistryHasExactlyTheDescribedBackendsInOrder) {
  const auto& names = RegisteredSolverNames();
  ASSERT_EQ(names.size(), kAllBackends.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], kAllBackends[i].name);
  }
}

TEST(BackendDescriptions, EveryBuiltSolverReportsItsDescription) {
  for (const BackendDescription& d : kAllBackends) {
    const auto solver = MakeRootSolver(d.name);
    ASSERT_NE(solver, nullptr) << d.name;
    EXPECT_EQ(solver->name(), d.name);
    // ceres-tiny refines allocation_free once set up; before, it is the
    // description's value like every other backend's.
    EXPECT_TRUE(SameCapabilities(solver->capabilities(), d.capabilities))
        << d.name;
    if (d.cmake_option.empty()) {
      EXPECT_TRUE(solver->available()) << d.name << " is always built in";
    }
  }
}

TEST(BackendDescriptions, AStubIsTheBackendWithoutItsLibrary) {
  for (const BackendDescription& d : kAllBackends) {
    if (d.cmake_option.empty()) continue;
    UnavailableRootSolver stub(d);
    EXPECT_EQ(stub.name(), d.name);
    EXPECT_TRUE(SameCapabilities(stub.capabilities(), d.capabilities));
    EXPECT_FALSE(stub.available());
    const std::string reason = stub.CannotSolve({4, 4});
    EXPECT_TRUE(Contains(reason, "not built into this binary")) << reason;
    EXPECT_TRUE(Contains(reason, "-D" + std::string(d.cmake_option) + "=ON"))
        << reason;
    try {
      stub.Setup({4, 4}, CommonOptions{});
      ADD_FAILURE() << d.name << ": a stub set up";
    } catch (const CannotSolveError& e) {
      EXPECT_EQ(std::string(e.what()), reason);
    }
    EXPECT_FALSE(stub.is_set_up());
  }
}

TEST(OptionError, EveryOptionProblemNamesItsOption) {
  BackendOptions options({{"lambda", "x"},
                          {"count", "2.5"},
                          {"flag", "maybe"},
                          {"kind", "c"},
                          {"extra", "1"}});
  try {
    options.GetDouble("lambda", 0.1, 0.0, 1.0);
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "lambda");
    EXPECT_FALSE(e.is_common());
    EXPECT_TRUE(Contains(e.what(), "option 'lambda'")) << e.what();
  }
  EXPECT_THROW(
      try { options.GetInt("count", 1, 0, 10); } catch (const OptionError& e) {
        EXPECT_EQ(e.option(), "count");
        throw;
      },
      OptionError);
  EXPECT_THROW(
      try { options.GetBool("flag", true); } catch (const OptionError& e) {
        EXPECT_EQ(e.option(), "flag");
        throw;
      },
      OptionError);
  EXPECT_THROW(
      try {
        options.GetChoice("kind", "a", {"a", "b"});
      } catch (const OptionError& e) {
        EXPECT_EQ(e.option(), "kind");
        throw;
      },
      OptionError);
  try {
    options.RejectUnknown("test");
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "extra");  // the one nobody read
  }
  CommonOptions common;
  common.time_limit_s = -1.0;
  try {
    ValidateCommonOptions(common);
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "time_limit_s");
    EXPECT_TRUE(e.is_common());
  }
}

}  // namespace
}  // namespace herdbench
