// The robot sections of the scenario format (robot, arena, barrier) and
// reference.assignment.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <herdbench/control/target_assignment.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench {
namespace {

const char kSource[] = "robots.yaml";

std::string Base(const std::string& extra = "",
                 const std::string& reference_extra = "") {
  return R"(T: 0.033
duration: 1
v_max: 0.2
evaders:
  - position: [0.7, 0.2]
  - position: [-0.4, -0.4]
herders:
  - [-1.4, 0.0]
  - [0.0, -0.8]
reference:
  type: static
  targets: [[-0.2, -0.3], [0.6, -0.15]]
)" + reference_extra +
         extra;
}

Scenario Parse(const std::string& text,
               const std::vector<ScenarioOverride>& overrides = {}) {
  return ParseScenario(text, kSource, overrides);
}

void ExpectError(const std::string& text, const std::string& field,
                 const std::vector<std::string>& parts,
                 const std::vector<ScenarioOverride>& overrides = {}) {
  try {
    Parse(text, overrides);
    ADD_FAILURE() << "no error for field " << field;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kSource);
    EXPECT_EQ(e.field(), field) << e.what();
    for (const auto& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  }
}

TEST(RobotScenarioFile, DefaultsArePointRobotsWithoutArenaOrBarrier) {
  const Scenario s = Parse(Base());
  EXPECT_EQ(s.robot.model, RobotModel::kSingleIntegrator);
  EXPECT_FALSE(s.arena.enabled);
  EXPECT_FALSE(s.barrier.enabled);
  EXPECT_EQ(s.reference.assignment, ReferenceAssignment::kGiven);
  EXPECT_EQ(s.reference.assigned, (std::vector<int>{0, 1}));
}

TEST(RobotScenarioFile, ReadsEverySection) {
  const Scenario s = Parse(Base(R"(robot:
  model: unicycle
  mapping: near-identity
  projection_distance: 0.04
  start_heading: 1.0
  initialise: false
arena: {width: 3.0, height: 1.8, margin_x: 1.4, margin_y: 0.8}
barrier: {certificate: unicycle, safety_radius: 0.17, gain: 100}
)"));
  EXPECT_TRUE(s.robot.unicycle());
  EXPECT_EQ(s.robot.mapping, SiToUnicycleMethod::kNearIdentity);
  EXPECT_DOUBLE_EQ(s.robot.projection_distance, 0.04);
  EXPECT_DOUBLE_EQ(s.robot.start_heading, 1.0);
  EXPECT_FALSE(s.robot.initialise);
  EXPECT_TRUE(s.arena.enabled);  // a given section is on unless enabled: false
  EXPECT_DOUBLE_EQ(s.arena.half_width, 1.5);
  EXPECT_DOUBLE_EQ(s.arena.half_height, 0.9);
  EXPECT_DOUBLE_EQ(s.arena.margin_x, 1.4);
  EXPECT_TRUE(s.barrier.enabled);
  EXPECT_TRUE(s.barrier.unicycle());
  EXPECT_FALSE(s.barrier.single_integrator());
  EXPECT_DOUBLE_EQ(s.barrier.safety_radius, 0.17);
  EXPECT_DOUBLE_EQ(s.barrier.gain, 100.0);
}

TEST(RobotScenarioFile, UnknownFieldsAreErrorsNamingTheField) {
  ExpectError(Base("robot: {modle: unicycle}\n"), "robot.modle",
              {"unknown field 'modle'", "allowed:", "model"});
  ExpectError(Base("arena: {size: 3}\n"), "arena.size",
              {"unknown field 'size'"});
  ExpectError(Base("barrier: {radius: 0.1}\n"), "barrier.radius",
              {"safety_radius"});
  ExpectError(Base("", "  assignement: hungarian\n"), "reference.assignement",
              {"unknown field"});
}

TEST(RobotScenarioFile, BadValuesAreErrorsSayingWhatWasExpected) {
  ExpectError(Base("robot: {model: bicycle}\n"), "robot.model",
              {"single-integrator", "unicycle", "'bicycle'"});
  ExpectError(Base("robot: {mapping: identity}\n"), "robot.mapping",
              {"near-identity"});
  ExpectError(Base("robot: {diameter: -0.1}\n"), "robot.diameter", {"> 0"});
  ExpectError(Base("robot: {diameter: \"0.11\"}\n"), "robot.diameter",
              {"quoted"});
  ExpectError(Base("robot: {start_heading: 4}\n"), "robot.start_heading",
              {"<= 3.14"});
  ExpectError(Base("robot: {initialise: maybe}\n"), "robot.initialise",
              {"true or false"});
  ExpectError(Base("robot: [unicycle]\n"), "robot", {"expected a map"});
  ExpectError(Base("arena: {margin_x: 1.7}\n"), "arena.margin_x",
              {"<= width / 2"});
  ExpectError(Base("arena: {width: .inf}\n"), "arena.width", {"finite"});
  ExpectError(Base("barrier: {certificate: cbf}\n"), "barrier.certificate",
              {"both"});
  ExpectError(Base("barrier: {gain: 0}\n"), "barrier.gain", {"> 0"});
  ExpectError(Base("barrier: {qp_solver: quadprog}\n"), "barrier.qp_solver",
              {"active-set"});
  ExpectError(Base("", "  assignment: greedy\n"), "reference.assignment",
              {"hungarian"});
}

TEST(RobotScenarioFile, TheUnicycleCertificateNeedsUnicycleRobots) {
  ExpectError(Base("barrier: {certificate: both}\n"), "barrier.certificate",
              {"robot.model is 'single-integrator'"});
  EXPECT_NO_THROW(Parse(Base("barrier: {certificate: single-integrator}\n")));
}

TEST(RobotScenarioFile, StartsMustLieInsideTheArena) {
  ExpectError(Base("arena: {enabled: true}\n"), "herders.0",
              {"outside the arena", "1.5"}, {{"herders.0", "[-1.55, 0.0]"}});
  ExpectError(Base("arena: {enabled: true}\n"), "evaders.1.position",
              {"outside the arena"}, {{"evaders.1.position", "[0.0, 0.95]"}});
  EXPECT_NO_THROW(Parse(Base("arena: {enabled: false}\n"),
                        {{"herders.0", "[-1.55, 0.0]"}}));
}

TEST(RobotScenarioFile, OverridesReachTheNewSections) {
  const Scenario s =
      Parse(Base("robot: {model: unicycle}\n"),
            {{"barrier.enabled", "true"}, {"barrier.gain", "100"}});
  EXPECT_TRUE(s.barrier.enabled);
  EXPECT_DOUBLE_EQ(s.barrier.gain, 100.0);
  ExpectError(Base(), "robot.model", {"(from --set robot.model=car)"},
              {{"robot.model", "car"}});
}

TEST(RobotScenarioFile, GivenAssignmentKeepsTheListedOrder) {
  const Scenario s = Parse(Base("", "  assignment: given\n"));
  EXPECT_EQ(s.reference.targets, (std::vector<double>{-0.2, -0.3, 0.6, -0.15}));
}

TEST(RobotScenarioFile, HungarianAssignmentGivesEachEvaderItsNearestTargetSet) {
  if (!TargetAssignmentAvailable()) {
    ExpectError(Base("", "  assignment: hungarian\n"), "reference.assignment",
                {"dlib"});
    return;
  }
  // Evader 0 starts at (0.7, 0.2), evader 1 at (-0.4, -0.4): the listed
  // order pairs each with the far target (cost 1.5725 + 1.1125 = 2.685
  // m^2); swapping costs 0.1325 + 0.05 = 0.1825.
  const Scenario s = Parse(Base("", "  assignment: hungarian\n"));
  EXPECT_EQ(s.reference.assigned, (std::vector<int>{1, 0}));
  EXPECT_EQ(s.reference.targets, (std::vector<double>{0.6, -0.15, -0.2, -0.3}));
}

TEST(RobotScenarioFile, HungarianAssignmentReordersSinusoidTracks) {
  if (!TargetAssignmentAvailable()) GTEST_SKIP() << "built without dlib";
  const std::string text = R"(T: 0.033
duration: 1
evaders:
  - position: [0.7, 0.2]
  - position: [-0.4, -0.4]
herders: [[-1.4, 0.0], [0.0, -0.8]]
reference:
  type: sinusoid
  assignment: hungarian
  tracks:
    - {start: [-0.2, -0.3], speed: 0.01}
    - {start: [0.6, -0.15], speed: 0.02}
)";
  const Scenario s = Parse(text);
  ASSERT_EQ(s.reference.tracks.size(), 2u);
  EXPECT_DOUBLE_EQ(s.reference.tracks[0].start[0], 0.6);
  EXPECT_DOUBLE_EQ(s.reference.tracks[0].speed, 0.02);
  EXPECT_DOUBLE_EQ(s.reference.tracks[1].speed, 0.01);
}

}  // namespace
}  // namespace herdbench
