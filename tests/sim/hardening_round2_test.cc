// Second round of hardening of the scenario reader (the hostile-input
// issue's scenario items): --set through YAML aliases, the Robotarium
// initialisation in the sample limit, the cost of one sample (barrier size,
// k_max times the herd), CR-only line endings and NUL bytes, tags on text
// fields, and scenario paths that exist but are not files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

template <typename Parse>
std::string ErrorOf(Parse parse) {
  try {
    parse();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string LoadError(const std::string& relative,
                      const std::vector<ScenarioOverride>& overrides) {
  return ErrorOf(
      [&] { LoadScenario(testing::SourcePath(relative), overrides); });
}

bool Has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// Two evaders and two herders, each second one an alias of the first.
const char kAliased[] =
    "T: &t 0.01\n"
    "duration: *t\n"
    "evaders: [&e0 {position: [1, 0.5]}, *e0]\n"
    "herders: [&h0 [-2.5, 0], *h0]\n"
    "reference: {type: static, targets: [[0, 0], [0, 1]]}\n";

TEST(OverrideThroughAlias, ChangesOnlyTheListElementItNames) {
  const Scenario s =
      ParseScenario(kAliased, "a.yaml", {{"herders.1", "[2.5, 0]"}});
  ASSERT_EQ(s.num_herders(), 2);
  EXPECT_EQ(s.herders[0][0], -2.5);
  EXPECT_EQ(s.herders[1][0], 2.5);
}

TEST(OverrideThroughAlias, ChangesOnlyTheFieldOfTheElementItNames) {
  const Scenario s =
      ParseScenario(kAliased, "a.yaml", {{"evaders.1.position", "[-1, 0.5]"}});
  ASSERT_EQ(s.num_evaders(), 2);
  EXPECT_EQ(s.evaders[0].position[0], 1.0);
  EXPECT_EQ(s.evaders[1].position[0], -1.0);
  // A deeper path through the alias: one coordinate of one position.
  const Scenario t =
      ParseScenario(kAliased, "a.yaml", {{"evaders.0.position.1", "0.75"}});
  EXPECT_EQ(t.evaders[0].position[1], 0.75);
  EXPECT_EQ(t.evaders[1].position[1], 0.5);
}

TEST(OverrideThroughAlias, ChangesOnlyTheScalarItNames) {
  const Scenario s = ParseScenario(kAliased, "a.yaml", {{"T", "0.005"}});
  EXPECT_EQ(s.T, 0.005);
  EXPECT_EQ(s.duration, 0.01);
}

TEST(OverrideThroughAlias, FieldsGivenTwiceAreStillFound) {
  const std::string text = std::string(kAliased) + "v_max: 0.4\nv_max: 0.5\n";
  const std::string message = ErrorOf([&] {
    ParseScenario(text, "a.yaml", {{"v_max", "0.3"}});
  });
  EXPECT_TRUE(Has(message, "given twice")) << message;
}

TEST(OverrideThroughAlias, RobotScenarioToo) {
  const std::string text =
      "T: 0.033\nduration: 0.1\n"
      "evaders: [&e0 {position: [0.7, 0.2]}, *e0]\n"
      "herders: [&h0 [-1.4, 0], *h0]\n"
      "reference: {type: static, targets: [[0, 0], [0, 1]]}\n"
      "robot: {model: unicycle, initialise: false}\n"
      "arena: {enabled: true}\n"
      "barrier: {enabled: true, certificate: both}\n";
  const Scenario s =
      ParseScenario(text, "r.yaml", {{"herders.1", "[1.2, 0.8]"}});
  EXPECT_EQ(s.herders[0][0], -1.4);
  EXPECT_EQ(s.herders[1][0], 1.2);
  const Scenario t =
      ParseScenario(text, "r.yaml", {{"evaders.0.position", "[0, -0.5]"}});
  EXPECT_EQ(t.evaders[0].position[0], 0.0);
  EXPECT_EQ(t.evaders[1].position[0], 0.7);
}

TEST(RobotInitialisation, CountsTowardTheSampleLimit) {
  const std::string message = LoadError("scenarios/robotarium/fig5a.yaml",
                                        {{"T", "1e-8"}, {"duration", "1e-8"}});
  EXPECT_TRUE(Has(message, "field 'robot.initialisation_timeout'")) << message;
  EXPECT_TRUE(Has(message, "steps")) << message;
  // Without the initialisation the same T is only a short run.
  EXPECT_EQ(
      LoadError(
          "scenarios/robotarium/fig5a.yaml",
          {{"T", "1e-8"}, {"duration", "1e-8"}, {"robot.initialise", "false"}}),
      "");
}

std::string ManyRobots(int m, int n, const std::string& extra) {
  std::string text = "T: 0.01\nduration: 0.01\nevaders:\n";
  for (int j = 0; j < m; ++j)
    text += "  - {position: [" + std::to_string(0.01 * j) + ", 0.5]}\n";
  text += "herders:\n";
  for (int i = 0; i < n; ++i)
    text += "  - [" + std::to_string(0.01 * i) + ", -0.5]\n";
  text += "reference: {type: static, targets: [";
  for (int j = 0; j < m; ++j) text += std::string(j ? ", " : "") + "[0, 0]";
  return text + "]}\n" + extra;
}

TEST(SampleCost, BarrierOverTooManyRobotsIsRefused) {
  const std::string barrier = "barrier: {certificate: single-integrator}\n";
  const std::string message = ErrorOf(
      [&] { ParseScenario(ManyRobots(256, 256, barrier), "big.yaml"); });
  EXPECT_TRUE(Has(message, "field 'barrier'")) << message.substr(0, 400);
  EXPECT_TRUE(Has(message, "512 robots")) << message.substr(0, 400);
  // The same herd without a certificate is still a valid scenario.
  EXPECT_EQ(ErrorOf([&] {
              ParseScenario(ManyRobots(4, 4, ""), "small.yaml",
                            {{"controller.design", "explicit"}});
            }),
            "");
  EXPECT_EQ(
      ErrorOf([&] { ParseScenario(ManyRobots(20, 20, barrier), "ok.yaml"); }),
      "");
}

TEST(SampleCost, UnboundedIterationBudgetIsRefused) {
  const std::string message =
      LoadError("scenarios/paper/table1-inverse.yaml",
                {{"solver.k_max", "2147483647"},
                 {"solver.residual_tolerance", "1e-300"},
                 {"solver.step_tolerance", "0"}});
  EXPECT_TRUE(Has(message, "field 'solver.k_max'")) << message;
  // The benchmark suite's settings stay valid: k_max 1000 on Table I at
  // T = 10 ms (and on Fig. 4's 500 s).
  for (const char* file : {"scenarios/paper/table1-inverse.yaml",
                           "scenarios/paper/table1-exponential.yaml",
                           "scenarios/paper/fig4-time-varying.yaml"}) {
    EXPECT_EQ(LoadError(file, {{"solver.k_max", "1000"},
                               {"solver.residual_tolerance", "1e-3"},
                               {"solver.step_tolerance", "1e-6"}}),
              "")
        << file;
  }
}

TEST(SampleCost, LargeHerdWithManyIterationsIsRefused) {
  const std::string message = ErrorOf([&] {
    ParseScenario(ManyRobots(256, 256, ""), "big.yaml",
                  {{"duration", "20"}, {"solver.k_max", "20"}});
  });
  EXPECT_TRUE(Has(message, "field 'solver.k_max'")) << message.substr(0, 400);
}

TEST(SampleCost, EveryShippedScenarioStaysValid) {
  int count = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(testing::SourcePath("scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_EQ(ErrorOf([&] { LoadScenario(entry.path().string()); }), "")
        << entry.path();
  }
  EXPECT_GE(count, 13);
}

TEST(ScenarioText, CarriageReturnLineEndingsAreNamed) {
  const std::string text =
      "T: 0.01\rduration: 1\revaders: [{position: [1, 0]}]\rherders: [[-1, "
      "0]]\r"
      "reference: {type: static, targets: [[0, 0]]}\r";
  const std::string message = ErrorOf([&] { ParseScenario(text, "cr.yaml"); });
  EXPECT_TRUE(Has(message, "cr.yaml")) << message;
  EXPECT_TRUE(Has(message, "line endings")) << message;
  EXPECT_FALSE(Has(message, "illegal map value")) << message;
  // Windows line endings (CR LF) are fine.
  std::string crlf;
  for (char c : text)
    crlf += c == '\r' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(ErrorOf([&] { ParseScenario(crlf, "crlf.yaml"); }), "");
}

TEST(ScenarioText, NulByteIsNamed) {
  std::string text = "T: 0.01\nname: \"a";
  text += '\0';
  text += "b\"\n";
  const std::string message = ErrorOf([&] { ParseScenario(text, "nul.yaml"); });
  EXPECT_TRUE(Has(message, "NUL")) << message;
  EXPECT_TRUE(Has(message, "line 2")) << message;
  EXPECT_FALSE(Has(message, "unknown escape")) << message;
}

TEST(ScenarioText, TagsOnTextFieldsAreRefused) {
  const std::string table = "scenarios/paper/table1-inverse.yaml";
  const std::string binary = LoadError(table, {{"name", "!!binary aGVsbG8="}});
  EXPECT_TRUE(Has(binary, "field 'name'")) << binary;
  EXPECT_TRUE(Has(binary, "tag")) << binary;
  EXPECT_TRUE(Has(LoadError(table, {{"solver.name", "!custom lm"}}),
                  "field 'solver.name'"));
  EXPECT_TRUE(
      Has(LoadError(table, {{"solver.options.lm.lambda", "!!binary MC4x"}}),
          "field 'solver.options.lm.lambda'"));
  // !!str says what plain text says.
  EXPECT_EQ(LoadError(table, {{"name", "!!str plain"}}), "");
}

class ScenarioPaths : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("scenario-paths"); }
  void TearDown() override { fs::remove_all(dir_); }
  /// The error of resolving and loading `path`, in a bounded child (a FIFO
  /// opened for reading would wait for a writer for ever).
  std::string Refusal(const std::string& path) {
    std::string message;
    const auto r = testing::RunBounded(
        [&] {
          const std::string e =
              ErrorOf([&] { LoadScenario(ResolveScenarioPath(path)); });
          std::ofstream(dir_ + "/message.txt") << e;
          return e.empty() ? 1 : 0;
        },
        60, 1024);
    EXPECT_TRUE(r.finished) << path << " timed out: " << r.timed_out;
    EXPECT_EQ(r.exit_code, 0) << path << " was accepted";
    std::ifstream in(dir_ + "/message.txt");
    std::getline(in, message);
    return message;
  }
  std::string dir_;
};

TEST_F(ScenarioPaths, AFifoIsNamedAsSuch) {
  const std::string fifo = dir_ + "/pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string message = Refusal(fifo);
  EXPECT_TRUE(Has(message, "FIFO")) << message;
  EXPECT_FALSE(Has(message, "no such")) << message;
}

TEST_F(ScenarioPaths, ADeviceIsNamedAsSuch) {
  const std::string message = Refusal("/dev/zero");
  EXPECT_TRUE(Has(message, "character device")) << message;
  EXPECT_FALSE(Has(message, "no such")) << message;
}

TEST_F(ScenarioPaths, ASymlinkLoopIsNamedAsSuch) {
  const std::string loop = dir_ + "/loop.yaml";
  fs::create_symlink(loop, loop);
  const std::string message = Refusal(loop);
  EXPECT_TRUE(Has(message, "symbolic link")) << message;
  EXPECT_FALSE(Has(message, "no such")) << message;
}

TEST_F(ScenarioPaths, LoadScenarioRefusesAFifoWithoutOpeningIt) {
  const std::string fifo = dir_ + "/pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = testing::RunBounded(
      [&] {
        return ErrorOf([&] { LoadScenario(fifo); }).find("FIFO") !=
                       std::string::npos
                   ? 0
                   : 1;
      },
      60, 1024);
  EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out;
  EXPECT_EQ(r.exit_code, 0);
}

}  // namespace
}  // namespace herdbench
