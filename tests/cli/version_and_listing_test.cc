// `herdbench --version` and `herdbench list --json`: what programs read
// about a build (version, commit, compiler, backends) and its listing as
// one JSON document.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

/// The command of this build with `args`; stdout in out.
testing::CommandResult RunCli(const std::vector<std::string>& args) {
  return testing::RunCommand(testing::CliPath(), args);
}

TEST(VersionFlag, NamesVersionCommitCompilerAndEveryBackend) {
  const testing::CommandResult r = RunCli({"--version"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("herdbench 0.1.0 (commit ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nbuilt with "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nbackends:\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  lm: built-in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  eigen-hybrid: "), std::string::npos) << r.out;
  // Every backend the listing knows has its line.
  const nlohmann::json listing =
      nlohmann::json::parse(RunCli({"list", "--json"}).out);
  for (const auto& solver : listing.at("solvers")) {
    const std::string line = "\n  " + solver.at("name").get<std::string>() +
                             ": " +
                             solver.at("library_version").get<std::string>();
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
  }
}

TEST(ListJson, IsOneDocumentWithEverySection) {
  const testing::CommandResult r = RunCli({"list", "--json"});
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("herdbench_version"), "0.1.0");
  EXPECT_FALSE(j.at("herdbench_commit").get<std::string>().empty());

  bool table1 = false;
  for (const auto& s : j.at("scenarios")) {
    if (s.at("name") == "paper/table1-inverse") {
      table1 = true;
      EXPECT_TRUE(s.at("valid").get<bool>());
      EXPECT_FALSE(s.at("description").get<std::string>().empty());
    }
  }
  EXPECT_TRUE(table1);

  std::set<std::string> names;
  for (const auto& s : j.at("solvers")) {
    names.insert(s.at("name").get<std::string>());
    for (const char* capability :
         {"wide_systems", "needs_jacobian", "thread_safe", "allocation_free",
          "bounds", "tall_systems"}) {
      EXPECT_TRUE(s.at("capabilities").at(capability).is_boolean())
          << s.at("name") << " " << capability;
    }
    if (s.at("name") == "lm") {
      EXPECT_TRUE(s.at("available").get<bool>());
      EXPECT_TRUE(s.at("capabilities").at("bounds").get<bool>());
      EXPECT_EQ(s.at("library_version").get<std::string>().rfind("built-in", 0),
                0u);
    }
    if (s.at("name") == "eigen-hybrid") {
      EXPECT_FALSE(s.at("capabilities").at("bounds").get<bool>());
      EXPECT_FALSE(s.at("options").empty());
    }
  }
  for (const char* expected :
       {"lm", "lm-adaptive", "eigen-hybrid", "ceres", "ceres-tiny",
        "nlopt-slsqp", "nlopt-lsq", "ipopt", "kinsol"}) {
    EXPECT_EQ(names.count(expected), 1u)
        << expected;  // listed when not built too
  }
  EXPECT_EQ(j.at("integrators"), nlohmann::json({"euler", "rk4", "adaptive"}));
  EXPECT_EQ(j.at("jacobian_methods").at(0).at("name"), "analytic");
  EXPECT_TRUE(j.at("jacobian_methods").at(0).at("available").get<bool>());

  bool final_error = false;
  for (const auto& m : j.at("metrics")) {
    if (m.at("name") == "final_error_max") {
      final_error = true;
      EXPECT_EQ(m.at("unit"), "m");
      EXPECT_EQ(m.at("summary_key"), "final_error_max");
    }
  }
  EXPECT_TRUE(final_error);
}

TEST(ListJson, CannotBeCombinedWithMetrics) {
  EXPECT_EQ(RunCli({"list", "--json", "--metrics"}).exit_code, 2);
}

}  // namespace
}  // namespace herdbench
