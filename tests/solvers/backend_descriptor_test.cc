// One descriptor per backend, read by the registry, the real class and its
// stub alike.
#include <herdbench/solvers/backend_descriptor.h>

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <herdbench/solvers/backend_table.h>
#include <herdbench/solvers/builtin_backends.h>
#include <herdbench/solvers/solver_errors.h>
#include <herdbench/solvers/solver_registry.h>
#include <herdbench/solvers/unavailable_root_solver.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BackendDescriptors, TheRegistryStartsWithTheBuiltInBackendsInOrder) {
  const auto& names = RegisteredSolverNames();
  const auto& builtin = BuiltInBackends();
  ASSERT_GE(names.size(), builtin.size());
  for (std::size_t i = 0; i < builtin.size(); ++i) {
    EXPECT_EQ(names[i], builtin[i]->name);
    EXPECT_EQ(FindBackend(names[i]), builtin[i]);
  }
}

TEST(BackendDescriptors, EveryBuiltSolverReportsItsDescriptor) {
  for (const BackendDescriptor* d : BuiltInBackends()) {
    const auto solver = MakeRootSolver(d->name);
    ASSERT_NE(solver, nullptr) << d->name;
    EXPECT_EQ(solver->name(), d->name);
    EXPECT_EQ(solver->available(), d->available()) << d->name;
    EXPECT_EQ(solver->library_version(), d->LibraryVersion()) << d->name;
    // ceres-tiny refines allocation_free once set up; before, it is the
    // descriptor's value like every other backend's.
    EXPECT_TRUE(solver->capabilities() == d->capabilities) << d->name;
    if (d->cmake_option.empty()) {
      EXPECT_TRUE(solver->available()) << d->name << " is always built in";
    }
    if (d->library.empty()) {
      EXPECT_EQ(d->make_direct, nullptr) << d->name << ": no library to call";
    }
  }
}

// The option schema is what DoSetup reads: every option it lists is accepted
// (with its example value), and the options a default Setup reads are
// exactly the listed ones that have a default.
TEST(BackendDescriptors, TheOptionSchemaIsWhatSetupReads) {
  for (const BackendDescriptor* d : BuiltInBackends()) {
    if (!d->available()) continue;
    for (const SettingsProfile profile :
         {SettingsProfile::kWarmStart, SettingsProfile::kLibraryDefaults}) {
      CommonOptions common;
      common.profile = profile;
      auto solver = MakeRootSolver(d->name);
      solver->Setup({4, 4}, common);
      std::set<std::string> read, listed;
      for (const auto& [name, value] : solver->effective_options()) {
        read.insert(name);
      }
      for (const OptionSpec& o : d->options) {
        const std::string_view def = profile == SettingsProfile::kWarmStart
                                         ? o.warm_start_default
                                         : o.library_default;
        if (!def.empty()) listed.insert(std::string(o.name));
      }
      EXPECT_EQ(read, listed) << d->name;
    }
    for (const OptionSpec& o : d->options) {
      auto solver = MakeRootSolver(d->name);
      EXPECT_NO_THROW(
          solver->Setup({4, 4}, CommonOptions{},
                        BackendOptions(std::map<std::string, std::string>{
                            {std::string(o.name), std::string(o.example)}})))
          << d->name << " option " << o.name << " = " << o.example;
    }
  }
}

TEST(BackendDescriptors, AStubIsTheBackendWithoutItsLibrary) {
  for (const BackendDescriptor* d : BuiltInBackends()) {
    if (d->cmake_option.empty()) continue;
    UnavailableRootSolver stub(*d);
    EXPECT_EQ(stub.name(), d->name);
    EXPECT_TRUE(stub.capabilities() == d->capabilities);
    EXPECT_FALSE(stub.available());
    const auto refusal = stub.CannotSolve({4, 4});
    ASSERT_TRUE(refusal.has_value());
    EXPECT_EQ(refusal->cause, SolveRefusal::Cause::kNotBuiltIn);
    const std::string reason = refusal->Message();
    EXPECT_TRUE(Contains(reason, "not built into this binary")) << reason;
    EXPECT_TRUE(Contains(reason, "-D" + std::string(d->cmake_option) + "=ON"))
        << reason;
    try {
      stub.Setup({4, 4}, CommonOptions{});
      ADD_FAILURE() << d->name << ": a stub set up";
    } catch (const CannotSolveError& e) {
      EXPECT_EQ(std::string(e.what()), reason);
    }
    EXPECT_FALSE(stub.is_set_up());
  }
}

TEST(SolveRefusal, NamesTheMissingCapability) {
  for (const BackendDescriptor* d : BuiltInBackends()) {
    if (!d->available()) continue;
    const auto solver = MakeRootSolver(d->name);
    const auto wide = solver->CannotSolve({8, 4});
    EXPECT_EQ(wide.has_value(), !d->capabilities.Has(Capability::kWideSystems));
    if (wide) {
      EXPECT_EQ(wide->missing, Capability::kWideSystems);
      EXPECT_TRUE(
          Contains(wide->Message(), std::string(RefusalReason(wide->missing))));
    }
    const auto tall = solver->CannotSolve({4, 8});
    EXPECT_EQ(tall.has_value(), !d->capabilities.Has(Capability::kTallSystems));
    if (tall) {
      EXPECT_EQ(tall->missing, Capability::kTallSystems);
    }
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

namespace herdbench {
namespace {

// docs/solvers.md's backend table is the one the descriptors give.
TEST(BackendDescriptors, TheDocsBackendTableIsCurrent) {
  std::ifstream in(testing::SourcePath("docs/solvers.md"));
  ASSERT_TRUE(in) << "docs/solvers.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string docs = text.str();
  const std::string begin = "<!-- backend-table: generated -->\n";
  const std::string end = "<!-- backend-table: end -->";
  const auto a = docs.find(begin);
  const auto b = docs.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string expected = MarkdownBackendTable(BuiltInBackends());
  EXPECT_EQ(docs.substr(a + begin.size(), b - a - begin.size()), expected)
      << "replace the table in docs/solvers.md with:\n"
      << expected;
}

}  // namespace
}  // namespace herdbench

namespace herdbench {
namespace {

/// A backend registered at run time (what a project using the package does).
class RegisteredSolver final : public RootSolver {
 public:
  std::string_view name() const override { return "test-registered"; }
  CapabilitySet capabilities() const override {
    return {Capability::kNeedsJacobian};
  }
  std::string library_version() const override { return "test 1"; }

 private:
  void DoSetup(const ProblemSize&, const CommonOptions&,
               BackendOptions&) override {}
  void DoSolve(ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
               SolveReport& report) override {
    report.status = SolveStatus::kStalled;
  }
};

TEST(RegisterRootSolver, AddsABackendAfterTheBuiltInOnesAndRefusesDuplicates) {
  BackendDescriptor d{"test-registered",
                      "",
                      "",
                      {Capability::kNeedsJacobian},
                      [] { return std::string("test 1"); },
                      &MakeSolverOf<RegisteredSolver>,
                      {},
                      nullptr};
  const std::size_t before = RegisteredSolverNames().size();
  RegisterRootSolver(d);
  ASSERT_EQ(RegisteredSolverNames().size(), before + 1);
  EXPECT_EQ(RegisteredSolverNames().back(), "test-registered");
  EXPECT_EQ(RegisteredBackends().back()->name, "test-registered");
  const auto solver = MakeRootSolver("test-registered");
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(solver->name(), "test-registered");
  EXPECT_TRUE(solver->available());
  try {
    RegisterRootSolver(d);
    ADD_FAILURE() << "a duplicate name was registered";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "already registered")) << e.what();
  }
  d.name = BuiltInBackends().front()->name;  // a built-in name
  EXPECT_THROW(RegisterRootSolver(d), std::invalid_argument);
  d.name = "test-no-factory";
  d.make_solver = nullptr;
  EXPECT_THROW(RegisterRootSolver(d), std::invalid_argument);
  EXPECT_EQ(RegisteredSolverNames().size(), before + 1);
}

}  // namespace
}  // namespace herdbench
