// The closed sets of words of a scenario as enums: each enum's ToString is
// the spelling of the files and outputs, its Parse the exact inverse, and a
// scenario file (or --set) with each spelling gives that enum value.
#include <herdbench/sim/scenario/scenario_choices.h>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <herdbench/control/controller_choices.h>
#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench {
namespace {

// ToString gives exactly `spellings` (in the enum's order), Parse inverts
// it, and anything else (other case, a space, empty) parses to nothing.
template <typename Enum, std::size_t N>
void ExpectRoundTrip(const std::array<Enum, N>& all,
                     std::optional<Enum> (*parse)(std::string_view),
                     const std::vector<std::string>& spellings) {
  ASSERT_EQ(all.size(), spellings.size());
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(ToString(all[i]), spellings[i]);
    EXPECT_EQ(parse(spellings[i]), all[i]) << spellings[i];
    EXPECT_TRUE(seen.insert(ToString(all[i])).second)
        << "two values spelt " << spellings[i];
    std::string upper = spellings[i];
    upper[0] = static_cast<char>(upper[0] - 'a' + 'A');
    EXPECT_EQ(parse(upper), std::nullopt) << upper;
    EXPECT_EQ(parse(spellings[i] + " "), std::nullopt);
  }
  EXPECT_EQ(parse(""), std::nullopt);
  EXPECT_EQ(parse("unknown"), std::nullopt);
}

TEST(ScenarioChoices, EveryEnumRoundTripsThroughItsSpelling) {
  ExpectRoundTrip(kControllerDesigns, ParseControllerDesign,
                  {"implicit", "explicit"});
  ExpectRoundTrip(kExplicitIntegrators, ParseExplicitIntegrator,
                  {"euler", "rk4", "adaptive"});
  ExpectRoundTrip(kPredictors, ParsePredictor,
                  {"herders", "previous", "linear", "quadratic", "tangent",
                   "nearest"});
  ExpectRoundTrip(kStepLimits, ParseStepLimit,
                  {"none", "reachable-box", "penalty"});
  ExpectRoundTrip(kReferenceKinds, ParseReferenceKind,
                  {"static", "sinusoid", "waypoints"});
  ExpectRoundTrip(kReferenceAssignments, ParseReferenceAssignment,
                  {"given", "hungarian"});
  ExpectRoundTrip(kRobotModels, ParseRobotModel,
                  {"single-integrator", "unicycle"});
  ExpectRoundTrip(kSiToUnicycleMethods, ParseSiToUnicycleMethod,
                  {"projection", "near-identity"});
  ExpectRoundTrip(kBarrierCertificates, ParseBarrierCertificates,
                  {"single-integrator", "unicycle", "both"});
}

const char kScenario[] = R"(T: 0.01
duration: 1
evaders:
  - position: [0.5, 0.2]
herders:
  - [-0.5, 0.0]
reference:
  type: static
  targets: [[0.0, 0.0]]
)";

Scenario WithSet(const std::string& path, std::string_view value) {
  return ParseScenario(kScenario, "choices.yaml", {{path, std::string(value)}});
}

// Each spelling, given through --set (the CLI flags become the same
// overrides), is read into its enum value.
TEST(ScenarioChoices, EachSpellingReadsIntoItsValue) {
  for (const ControllerDesign design : kControllerDesigns) {
    EXPECT_EQ(WithSet("controller.design", ToString(design)).controller.design,
              design);
  }
  for (const ExplicitIntegrator integrator : kExplicitIntegrators) {
    EXPECT_EQ(WithSet("controller.integrator", ToString(integrator))
                  .controller.integrator,
              integrator);
  }
  for (const Predictor predictor : kPredictors) {
    EXPECT_EQ(WithSet("controller.predictor", ToString(predictor))
                  .controller.predictor,
              predictor);
  }
  for (const StepLimit limit : kStepLimits) {
    EXPECT_EQ(WithSet("controller.step_limit", ToString(limit))
                  .controller.step_limit,
              limit);
  }
  // The older name takes its two values.
  EXPECT_EQ(WithSet("controller.warm_start", "previous").controller.predictor,
            Predictor::kPrevious);
  for (const RobotModel model : kRobotModels) {
    EXPECT_EQ(WithSet("robot.model", ToString(model)).robot.model, model);
  }
  for (const SiToUnicycleMethod mapping : kSiToUnicycleMethods) {
    EXPECT_EQ(WithSet("robot.mapping", ToString(mapping)).robot.mapping,
              mapping);
  }
  for (const BarrierCertificates certificates : kBarrierCertificates) {
    const Scenario s = ParseScenario(
        kScenario, "choices.yaml",
        {{"robot.model", "unicycle"},
         {"robot.initialise", "false"},
         {"barrier.certificate", std::string(ToString(certificates))}});
    EXPECT_EQ(s.barrier.certificate, certificates);
  }
  EXPECT_EQ(WithSet("reference.assignment", "given").reference.assignment,
            ReferenceAssignment::kGiven);
  const Scenario sinusoid = ParseScenario(
      kScenario, "choices.yaml",
      {{"reference", "{type: sinusoid, tracks: [{start: [0, 0]}]}"}});
  EXPECT_EQ(sinusoid.reference.type, ReferenceKind::kSinusoid);
  const Scenario waypoints = ParseScenario(
      kScenario, "choices.yaml",
      {{"reference",
        "{type: waypoints, waypoints: [{time: 0, targets: [[0, 0]]}]}"}});
  EXPECT_EQ(waypoints.reference.type, ReferenceKind::kWaypoints);
}

// A bad word is refused where it is read, naming the file, the field, the
// allowed spellings (from ToString) and the override it came from.
TEST(ScenarioChoices, BadWordsNameTheFieldAndTheAllowedSpellings) {
  struct Case {
    std::string path, value, message;
  };
  const std::vector<Case> cases = {
      {"controller.design", "implicitt",
       "choices.yaml: field 'controller.design': expected one of: implicit, "
       "explicit; got "
       "'implicitt'; did you mean 'implicit'? (from --set "
       "controller.design=implicitt)"},
      {"controller.integrator", "rk45",
       "choices.yaml: field 'controller.integrator': expected one of: euler, "
       "rk4, adaptive; got "
       "'rk45'; did you mean 'rk4'? (from --set controller.integrator=rk45)"},
      {"controller.warm_start", "zero",
       "choices.yaml: field 'controller.warm_start': expected one of: herders, "
       "previous; got "
       "'zero' (from --set controller.warm_start=zero)"},
      {"controller.predictor", "cubic",
       "choices.yaml: field 'controller.predictor': expected one of: herders, "
       "previous, linear, quadratic, tangent, nearest; got "
       "'cubic' (from --set controller.predictor=cubic)"},
      {"reference.type", "circle",
       "choices.yaml: field 'reference.type': expected one of: static, "
       "sinusoid, waypoints; got "
       "'circle' (from --set reference.type=circle)"},
      {"reference.assignment", "greedy",
       "choices.yaml: field 'reference.assignment': expected one of: given, "
       "hungarian; got "
       "'greedy' (from --set reference.assignment=greedy)"},
      {"robot.model", "bicycle",
       "choices.yaml: field 'robot.model': expected one of: single-integrator, "
       "unicycle; got "
       "'bicycle'; did you mean 'unicycle'? (from --set robot.model=bicycle)"},
      {"robot.mapping", "identity",
       "choices.yaml: field 'robot.mapping': expected one of: projection, "
       "near-identity; got "
       "'identity' (from --set robot.mapping=identity)"},
      {"barrier.certificate", "cbf",
       "choices.yaml: field 'barrier.certificate': expected one of: "
       "single-integrator, "
       "unicycle, both; got 'cbf' (from --set barrier.certificate=cbf)"},
  };
  for (const Case& c : cases) {
    try {
      WithSet(c.path, c.value);
      ADD_FAILURE() << "no error for " << c.path << "=" << c.value;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
      EXPECT_EQ(e.field(), c.path);
    }
  }
}

}  // namespace
}  // namespace herdbench
