#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <herdbench/models/jacobian_method.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
const char kSource[] = "test.yaml";

// Two evaders, two herders, a static reference: every required field once.
std::string Minimal() {
  return R"(T: 0.01
duration: 1
evaders:
  - position: [2.1, 0.7]
  - position: [-0.8, -1.4]
herders:
  - [-3.0, 0.0]
  - [-1.5, 3.0]
reference:
  type: static
  targets: [[1.3, 0.5], [-1.5, -0.9]]
)";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Scenario Parse(const std::string& text, const std::vector<ScenarioOverride>& overrides = {}) {
  return ParseScenario(text, kSource, overrides);
}

// Parses `text`, expects a ScenarioError for `field` whose message holds
// every string of `parts`; returns the error for further checks.
std::optional<ScenarioError> ExpectError(const std::string& text, const std::string& field,
                                         const std::vector<std::string>& parts = {},
                                         const std::vector<ScenarioOverride>& overrides = {}) {
  try {
    Parse(text, overrides);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kSource);
    EXPECT_EQ(e.field(), field) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(kSource), std::string::npos) << what;
    if (!field.empty()) {
      EXPECT_NE(what.find("'" + field + "'"), std::string::npos) << what;
    }
    for (const auto& part : parts) {
      EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
    }
    return e;
  }
  ADD_FAILURE() << "no ScenarioError for field '" << field << "'";
  return std::nullopt;
}

// ---- Valid files -----------------------------------------------------------

TEST(ScenarioFileTest, FullFileParsesEveryField) {
  const std::string text = R"(# a comment at the top
name: custom/full   # trailing comment
description: "every field"
T: 0.02
duration: 3
v_max: 0.3
success_radius: 0.1
seed: 42
defaults:
  model: exponential
  gamma: 2.0
  alpha: 0.7
  beta: 0.4
  sigma: 1.5
  scare_radius: 0.8
evaders:
  - position: [2.1, 0.7]
    model: inverse
    gamma: 1.5
    estimate: {gamma: 1.2}
  - position: [-0.8, -1.4]
    alpha: 0.9
    beta: 0.3
    sigma: 2.5
    scare_radius: 1.1
herders:
  - [-3.0, 0.0]
  - [-1.5, 3.0]
  - [3.0, 0.0]
reference:
  type: static
  targets: [[1.3, 0.5], [-1.5, -0.9]]
controller:
  design: explicit
  K_f: 0.5
  K_h: 40
  mu: 0
  integrator: adaptive
  abs_tol: 1e-9
  rel_tol: 1e-7
  jacobian: numeric
  warm_start: previous
solver:
  name: lm-adaptive
  k_max: 1e4
  step_tolerance: 0
  residual_tolerance: 1e-6
  time_limit: 0.5
  options: {lm-adaptive: {lambda: 0.2, rule: nielsen}, lm: {lambda: 0.3}}
)";
  const Scenario s = Parse(text);
  EXPECT_EQ(s.name, "custom/full");
  EXPECT_EQ(s.description, "every field");
  EXPECT_EQ(s.source_file, kSource);
  EXPECT_DOUBLE_EQ(s.T, 0.02);
  EXPECT_DOUBLE_EQ(s.duration, 3.0);
  EXPECT_EQ(s.steps(), 150);
  EXPECT_DOUBLE_EQ(s.v_max, 0.3);
  EXPECT_DOUBLE_EQ(s.success_radius, 0.1);
  EXPECT_EQ(s.seed, 42u);
  ASSERT_EQ(s.num_evaders(), 2);
  ASSERT_EQ(s.num_herders(), 3);

  const ScenarioEvader& e0 = s.evaders[0];
  EXPECT_DOUBLE_EQ(e0.position[0], 2.1);
  EXPECT_DOUBLE_EQ(e0.position[1], 0.7);
  EXPECT_EQ(e0.plant.kind, EvaderModelKind::kInverse);
  EXPECT_DOUBLE_EQ(e0.plant.gamma, 1.5);
  EXPECT_DOUBLE_EQ(e0.plant.alpha, 0.7);  // from defaults
  EXPECT_DOUBLE_EQ(e0.model.gamma, 1.2);  // estimate
  EXPECT_EQ(e0.model.kind, EvaderModelKind::kInverse);
  EXPECT_DOUBLE_EQ(e0.model.alpha, 0.7);

  const ScenarioEvader& e1 = s.evaders[1];
  EXPECT_EQ(e1.plant.kind, EvaderModelKind::kExponential);
  EXPECT_DOUBLE_EQ(e1.plant.gamma, 2.0);
  EXPECT_DOUBLE_EQ(e1.plant.alpha, 0.9);
  EXPECT_DOUBLE_EQ(e1.plant.beta, 0.3);
  EXPECT_DOUBLE_EQ(e1.plant.sigma, 2.5);
  EXPECT_DOUBLE_EQ(e1.plant.scare_radius, 1.1);
  EXPECT_DOUBLE_EQ(e1.model.alpha, 0.9);  // no estimate: model == plant

  EXPECT_DOUBLE_EQ(s.herders[2][0], 3.0);
  EXPECT_EQ(s.reference.type, ReferenceKind::kStatic);
  EXPECT_EQ(s.reference.targets, (std::vector<double>{1.3, 0.5, -1.5, -0.9}));

  const ScenarioController& c = s.controller;
  EXPECT_EQ(c.design, ControllerDesign::kExplicit);
  EXPECT_DOUBLE_EQ(c.k_f, 0.5);
  EXPECT_DOUBLE_EQ(c.k_h, 40.0);
  EXPECT_DOUBLE_EQ(c.mu, 0.0);
  EXPECT_EQ(c.integrator, ExplicitIntegrator::kAdaptive);
  EXPECT_DOUBLE_EQ(c.integrator_abs_tol, 1e-9);
  EXPECT_DOUBLE_EQ(c.integrator_rel_tol, 1e-7);
  EXPECT_EQ(c.jacobian, JacobianMethod::kCentralDifference);
  EXPECT_EQ(c.predictor, Predictor::kPrevious);  // from warm_start

  EXPECT_EQ(s.solver.name, "lm-adaptive");
  EXPECT_EQ(s.solver.k_max, 10000);
  EXPECT_DOUBLE_EQ(s.solver.step_tolerance, 0.0);
  EXPECT_DOUBLE_EQ(s.solver.residual_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(s.solver.time_limit, 0.5);
  EXPECT_EQ(s.solver.SelectedOptions(),
            (std::map<std::string, std::string>{{"lambda", "0.2"}, {"rule", "nielsen"}}));
  EXPECT_EQ(s.solver.options.at("lm").at("lambda"), "0.3");
}

TEST(ScenarioFileTest, MinimalFileKeepsDefaults) {
  const Scenario s = Parse(Minimal());
  EXPECT_EQ(s.name, "test");  // file stem
  EXPECT_EQ(s.description, "");
  EXPECT_DOUBLE_EQ(s.v_max, 0.4);
  EXPECT_DOUBLE_EQ(s.success_radius, 0.05);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.steps(), 100);
  const EvaderParameters defaults;
  EXPECT_EQ(s.evaders[1].plant.kind, defaults.kind);
  EXPECT_DOUBLE_EQ(s.evaders[1].plant.gamma, defaults.gamma);
  EXPECT_DOUBLE_EQ(s.evaders[1].model.beta, defaults.beta);
  const ScenarioController controller;
  EXPECT_EQ(s.controller.design, controller.design);
  EXPECT_DOUBLE_EQ(s.controller.k_f, controller.k_f);
  EXPECT_EQ(s.controller.jacobian, JacobianMethod::kAnalytic);
  EXPECT_EQ(s.solver.name, "lm");
  EXPECT_EQ(s.solver.k_max, 20);
  EXPECT_TRUE(s.solver.options.empty());
}

TEST(ScenarioFileTest, EmptyOptionalSectionsKeepDefaults) {
  const Scenario s = Parse(Minimal() + "controller:\nsolver:\ndefaults:\n");
  EXPECT_EQ(s.controller.design, ControllerDesign::kImplicit);
  EXPECT_EQ(s.solver.name, "lm");
}

TEST(ScenarioFileTest, StepsRoundDurationOverT) {
  const Scenario s = Parse(Replace(Minimal(), "T: 0.01", "T: 0.03"));
  EXPECT_EQ(s.steps(), 33);  // round(1 / 0.03)
  Scenario manual;
  manual.T = 0.1;
  manual.duration = 500;
  EXPECT_EQ(manual.steps(), 5000);
}

TEST(ScenarioFileTest, DefaultsOverridesAndEstimate) {
  const std::string text = Replace(Minimal(), "evaders:\n  - position: [2.1, 0.7]\n",
                                   R"(defaults: {model: exponential, alpha: 0.5}
evaders:
  - position: [2.1, 0.7]
    alpha: 0.8
    estimate: {model: inverse, gamma: 3}
)");
  const Scenario s = Parse(text);
  EXPECT_EQ(s.evaders[0].plant.kind, EvaderModelKind::kExponential);
  EXPECT_DOUBLE_EQ(s.evaders[0].plant.alpha, 0.8);
  EXPECT_EQ(s.evaders[0].model.kind, EvaderModelKind::kInverse);
  EXPECT_DOUBLE_EQ(s.evaders[0].model.gamma, 3.0);
  EXPECT_DOUBLE_EQ(s.evaders[0].model.alpha, 0.8);  // estimate starts from the plant
  EXPECT_EQ(s.evaders[1].plant.kind, EvaderModelKind::kExponential);
  EXPECT_DOUBLE_EQ(s.evaders[1].plant.alpha, 0.5);
  EXPECT_DOUBLE_EQ(s.evaders[1].model.alpha, 0.5);
}

TEST(ScenarioFileTest, SinusoidReference) {
  const std::string text = Replace(Minimal(), "  type: static\n  targets: [[1.3, 0.5], [-1.5, -0.9]]\n",
                                   R"(  type: sinusoid
  tracks:
    - {start: [1.3, 0.5], speed: 0.05, frequency: 0.05}
    - start: [-1.5, -0.9]
      amplitude: 0.2
      phase: 1
)");
  const Scenario s = Parse(text);
  EXPECT_EQ(s.reference.type, ReferenceKind::kSinusoid);
  ASSERT_EQ(s.reference.tracks.size(), 2u);
  const auto& t0 = s.reference.tracks[0];
  EXPECT_DOUBLE_EQ(t0.start[0], 1.3);
  EXPECT_DOUBLE_EQ(t0.start[1], 0.5);
  EXPECT_DOUBLE_EQ(t0.speed, 0.05);
  EXPECT_DOUBLE_EQ(t0.frequency, 0.05);
  EXPECT_DOUBLE_EQ(t0.amplitude, 0.5);
  EXPECT_DOUBLE_EQ(t0.phase, 2 * kPi / 1);
  const auto& t1 = s.reference.tracks[1];
  EXPECT_DOUBLE_EQ(t1.speed, 0.0);
  EXPECT_DOUBLE_EQ(t1.frequency, 0.0);
  EXPECT_DOUBLE_EQ(t1.amplitude, 0.2);
  EXPECT_DOUBLE_EQ(t1.phase, 1.0);
  const Scenario defaults = Parse(Replace(text, "      phase: 1\n", ""));
  EXPECT_DOUBLE_EQ(defaults.reference.tracks[1].phase, 2 * kPi / 2);
}

std::string Waypoints(const std::string& times_and_targets) {
  return Replace(Minimal(), "  type: static\n  targets: [[1.3, 0.5], [-1.5, -0.9]]\n",
                 "  type: waypoints\n  waypoints:\n" + times_and_targets);
}

TEST(ScenarioFileTest, WaypointsReference) {
  const Scenario s = Parse(Waypoints(R"(    - {time: 0, targets: [[1, 1], [2, 2]]}
    - {time: 0.5, targets: [[3, 3], [4, 4]]}
)"));
  EXPECT_EQ(s.reference.type, ReferenceKind::kWaypoints);
  ASSERT_EQ(s.reference.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.reference.waypoints[1].time, 0.5);
  EXPECT_EQ(s.reference.waypoints[1].targets, (std::vector<double>{3, 3, 4, 4}));
}

TEST(ScenarioFileTest, SolverOptionsAreKeptAsText) {
  const Scenario s =
      Parse(Minimal() + "solver:\n  options: {lm: {lambda: 1e-1, flag: true, rule: \"a b\"}}\n");
  EXPECT_EQ(s.solver.SelectedOptions().at("lambda"), "1e-1");
  EXPECT_EQ(s.solver.SelectedOptions().at("flag"), "true");
  EXPECT_EQ(s.solver.SelectedOptions().at("rule"), "a b");
}

TEST(ScenarioFileTest, SolverOptionsAreGroupedByKnownBackends) {
  ExpectError(Minimal() + "solver: {options: {lamb: {lambda: 1}}}\n", "solver.options.lamb",
              {"unknown solver 'lamb'"});
  ExpectError(Minimal() + "solver: {options: {lambda: 0.1}}\n", "solver.options.lambda",
              {"unknown solver 'lambda'"});
}

TEST(ScenarioFileTest, AutodiffJacobianFollowsTheBuild) {
  const std::string text = Minimal() + "controller: {jacobian: autodiff}\n";
  if (IsJacobianMethodAvailable(JacobianMethod::kAutoDiff)) {
    EXPECT_EQ(Parse(text).controller.jacobian, JacobianMethod::kAutoDiff);
  } else {
    ExpectError(text, "controller.jacobian", {"not built", "HERDBENCH_WITH_CERES"});
  }
}

// ---- Unknown, missing, wrongly typed fields -------------------------------

TEST(ScenarioFileTest, UnknownFieldAtTheTopLevel) {
  ExpectError(Minimal() + "durations: 3\n", "durations",
              {"unknown field 'durations'", "allowed:", "duration", "did you mean 'duration'"});
}

TEST(ScenarioFileTest, UnknownFieldInASection) {
  ExpectError(Minimal() + "controller:\n  Kf: 0.3\n", "controller.Kf",
              {"unknown field 'Kf'", "in 'controller'", "K_f, K_h", "did you mean 'K_f'"});
  ExpectError(Minimal() + "solver: {kmax: 3}\n", "solver.kmax", {"k_max"});
  ExpectError(Minimal() + "defaults: {delta: 1}\n", "defaults.delta", {"scare_radius"});
}

TEST(ScenarioFileTest, UnknownFieldDeepInLists) {
  ExpectError(Replace(Minimal(), "  - position: [-0.8, -1.4]\n",
                      "  - position: [-0.8, -1.4]\n    estimate: {gama: 2}\n"),
              "evaders.1.estimate.gama", {"did you mean 'gamma'"});
  ExpectError(Replace(Minimal(), "  - position: [-0.8, -1.4]\n",
                      "  - position: [-0.8, -1.4]\n    velocity: [0, 0]\n"),
              "evaders.1.velocity", {"position", "estimate"});
  ExpectError(Waypoints("    - {time: 0, targets: [[1, 1], [2, 2]], hold: 3}\n"),
              "reference.waypoints.0.hold", {"time, targets"});
}

TEST(ScenarioFileTest, ReferenceFieldsDependOnItsType) {
  ExpectError(Minimal() + "  tracks: []\n", "reference.tracks",
              {"for reference type 'static'", "allowed: type, targets"});
}

TEST(ScenarioFileTest, DuplicateField) {
  ExpectError(Minimal() + "T: 0.02\n", "T", {"given twice"});
}

TEST(ScenarioFileTest, MissingRequiredFields) {
  ExpectError(Replace(Minimal(), "T: 0.01\n", ""), "T", {"missing required field", "> 0"});
  ExpectError(Replace(Minimal(), "duration: 1\n", ""), "duration", {"missing"});
  ExpectError(Replace(Minimal(), "  type: static\n", ""), "reference.type",
              {"missing", "static, sinusoid, waypoints"});
  ExpectError(Replace(Minimal(), "  targets: [[1.3, 0.5], [-1.5, -0.9]]\n", ""),
              "reference.targets", {"missing"});
  ExpectError(Replace(Minimal(), "  - position: [-0.8, -1.4]\n", "  - gamma: 2\n"),
              "evaders.1.position", {"missing", "[x, y]"});
  const std::string no_herders = Minimal().substr(0, Minimal().find("herders:")) +
                                 Minimal().substr(Minimal().find("reference:"));
  ExpectError(no_herders, "herders", {"missing"});
  ExpectError(Replace(Minimal(), "reference:\n  type: static\n  targets: [[1.3, 0.5], [-1.5, -0.9]]\n", ""),
              "reference", {"missing"});
}

TEST(ScenarioFileTest, WrongTypes) {
  ExpectError(Replace(Minimal(), "T: 0.01", "T: fast"), "T", {"expected a finite number > 0", "'fast'"});
  ExpectError(Replace(Minimal(), "T: 0.01", "T: [0.01]"), "T", {"got a list"});
  ExpectError(Replace(Minimal(), "T: 0.01", "T: \"0.01\""), "T", {"quoted text"});
  ExpectError(Replace(Minimal(), "T: 0.01", "T:"), "T", {"got nothing"});
  ExpectError(Replace(Minimal(), "  - [-3.0, 0.0]\n", "  - 3\n"), "herders.0",
              {"expected [x, y]", "got '3'"});
  ExpectError(Replace(Minimal(), "  - [-3.0, 0.0]\n", "  - [1, 2, 3]\n"), "herders.0",
              {"got a list of 3"});
  ExpectError(Replace(Minimal(), "  - [-3.0, 0.0]\n", "  - [1, x]\n"), "herders.0.1", {"'x'"});
  ExpectError(Minimal() + "controller: {K_f: {a: 1}}\n", "controller.K_f", {"got a map"});
  ExpectError(Minimal() + "solver: [lm]\n", "solver", {"expected a map", "got a list"});
  ExpectError(Minimal() + "solver: {options: {lm: {lambda: [1, 2]}}}\n", "solver.options.lm.lambda",
              {"a single value", "got a list"});
  const std::string evaders_as_map =
      Replace(Minimal(), "evaders:\n  - position: [2.1, 0.7]\n  - position: [-0.8, -1.4]\n",
              "evaders: {position: [2.1, 0.7]}\n");
  ExpectError(evaders_as_map, "evaders", {"expected a list", "got a map"});
  ExpectError(Minimal() + "seed: 1.5\n", "seed", {"whole number >= 0"});
  ExpectError(Minimal() + "seed: -1\n", "seed", {"whole number >= 0"});
  ExpectError(Minimal() + "solver: {k_max: 0}\n", "solver.k_max", {"whole number >= 1"});
}

TEST(ScenarioFileTest, NonFiniteNumbers) {
  for (const char* bad : {".nan", ".inf", "-.inf", ".NaN", "inf", "nan"}) {
    ExpectError(Replace(Minimal(), "T: 0.01", std::string("T: ") + bad), "T",
                {"not a finite number"});
  }
  ExpectError(Replace(Minimal(), "T: 0.01", "T: 1e999"), "T", {"outside the range"});
  ExpectError(Replace(Minimal(), "[2.1, 0.7]", "[2.1, .nan]"), "evaders.0.position.1",
              {"not a finite number"});
}

TEST(ScenarioFileTest, OutOfRangeNumbers) {
  ExpectError(Replace(Minimal(), "T: 0.01", "T: 0"), "T", {"> 0", "got 0"});
  ExpectError(Minimal() + "v_max: -0.4\n", "v_max", {"> 0"});
  ExpectError(Minimal() + "defaults: {beta: 1}\n", "defaults.beta", {"0 < value < 1"});
  ExpectError(Minimal() + "defaults: {gamma: 0}\n", "defaults.gamma", {"> 0"});
  ExpectError(Minimal() + "controller: {mu: -1e-3}\n", "controller.mu", {">= 0"});
  ExpectError(Minimal() + "solver: {residual_tolerance: 0}\n", "solver.residual_tolerance", {"> 0"});
  ExpectError(Replace(Minimal(), "duration: 1", "duration: 0.001"), "duration",
              {"duration >= T"});
}

// ---- Semantic checks --------------------------------------------------------

TEST(ScenarioFileTest, NoEvaders) {
  const std::string text =
      Replace(Replace(Minimal(), "evaders:\n  - position: [2.1, 0.7]\n  - position: [-0.8, -1.4]\n",
                      "evaders: []\n"),
              "[[1.3, 0.5], [-1.5, -0.9]]", "[]");
  ExpectError(text, "evaders", {"at least one evader", "m >= 1"});
}

TEST(ScenarioFileTest, NoHerders) {
  ExpectError(Replace(Minimal(), "herders:\n  - [-3.0, 0.0]\n  - [-1.5, 3.0]\n", "herders: []\n"),
              "herders", {"at least one herder"});
}

TEST(ScenarioFileTest, FewerHerdersThanEvaders) {
  ExpectError(Replace(Minimal(), "  - [-1.5, 3.0]\n", ""), "herders",
              {"fewer herders (n = 1) than evaders (m = 2)", "n >= m"});
  // Both designs need n >= m.
  ExpectError(Replace(Minimal(), "  - [-1.5, 3.0]\n", "") + "controller: {design: explicit}\n",
              "herders", {"n >= m"});
}

TEST(ScenarioFileTest, HerderOnTopOfAnEvader) {
  ExpectError(Replace(Minimal(), "  - [-1.5, 3.0]\n", "  - [2.1, 0.7000000001]\n"), "herders.1",
              {"on top of evader 0", "evaders.0"});
}

TEST(ScenarioFileTest, ReferenceSizeMustMatchTheEvaders) {
  ExpectError(Replace(Minimal(), "[[1.3, 0.5], [-1.5, -0.9]]", "[[1.3, 0.5]]"),
              "reference.targets", {"one target per evader (m = 2)", "got 1"});
  ExpectError(Replace(Minimal(), "  type: static\n  targets: [[1.3, 0.5], [-1.5, -0.9]]\n",
                      "  type: sinusoid\n  tracks: [{start: [0, 0]}]\n"),
              "reference.tracks", {"one track per evader"});
  ExpectError(Waypoints("    - {time: 0, targets: [[1, 1], [2, 2]]}\n"
                        "    - {time: 1, targets: [[1, 1]]}\n"),
              "reference.waypoints.1.targets", {"one target per evader"});
}

TEST(ScenarioFileTest, WaypointTimes) {
  ExpectError(Waypoints("    - {time: 1, targets: [[1, 1], [2, 2]]}\n"),
              "reference.waypoints.0.time", {"first waypoint must be at time 0"});
  ExpectError(Waypoints("    - {time: 0, targets: [[1, 1], [2, 2]]}\n"
                        "    - {time: 0, targets: [[1, 1], [2, 2]]}\n"),
              "reference.waypoints.1.time", {"strictly increasing"});
  ExpectError(Waypoints("    []\n"), "reference.waypoints", {"at least one waypoint"});
}

TEST(ScenarioFileTest, UnknownChoices) {
  ExpectError(Minimal() + "solver: {name: lmm}\n", "solver.name",
              {"unknown solver 'lmm'", "lm-adaptive", "did you mean 'lm'"});
  ExpectError(Minimal() + "controller: {design: implicitt}\n", "controller.design",
              {"implicit, explicit"});
  ExpectError(Minimal() + "controller: {integrator: rk45}\n", "controller.integrator",
              {"euler, rk4, adaptive"});
  ExpectError(Minimal() + "controller: {jacobian: exact}\n", "controller.jacobian",
              {"analytic, numeric, autodiff"});
  ExpectError(Minimal() + "controller: {warm_start: zero}\n", "controller.warm_start",
              {"herders, previous"});
  ExpectError(Minimal() + "controller: {warm_start: linear}\n", "controller.warm_start",
              {"herders, previous"});
  ExpectError(Minimal() + "controller: {predictor: cubic}\n", "controller.predictor",
              {"herders, previous, linear, quadratic, tangent, nearest"});
  ExpectError(Minimal() + "controller: {predictor: linear, warm_start: herders}\n",
              "controller.warm_start", {"give controller.predictor only"});
  ExpectError(Minimal() + "defaults: {model: linear}\n", "defaults.model",
              {"inverse, exponential"});
  ExpectError(Replace(Minimal(), "type: static", "type: circle"), "reference.type",
              {"static, sinusoid, waypoints"});
}

TEST(ScenarioFileTest, UnavailableSolverForTheImplicitDesign) {
  std::string missing;
  for (const auto& name : RegisteredSolverNames()) {
    if (!MakeRootSolver(name)->available()) missing = name;
  }
  if (missing.empty()) GTEST_SKIP() << "every backend is built in";
  ExpectError(Minimal() + "solver: {name: " + missing + "}\n", "solver.name",
              {"not built into this binary", "-DHERDBENCH_WITH_", "built-in solvers: lm"});
  // The explicit design does not use the root solver: the name is enough.
  EXPECT_EQ(Parse(Minimal() + "solver: {name: " + missing + "}\ncontroller: {design: explicit}\n")
                .solver.name,
            missing);
}

TEST(ScenarioFileTest, StepLimitsAndTheirSolvers) {
  ExpectError(Minimal() + "controller: {step_limit: tight}\n", "controller.step_limit",
              {"none, reachable-box, penalty"});
  ExpectError(Minimal() + "controller: {step_limit: reachable-box, step_limit_factor: -1}\n",
              "controller.step_limit_factor", {"-1"});
  ExpectError(Minimal() + "controller: {step_limit: penalty, penalty_weight: -0.5}\n",
              "controller.penalty_weight", {"-0.5"});
  ExpectError(Minimal() + "controller: {penalty_weight: 0}\n", "controller.penalty_weight",
              {"0"});
  const Scenario box =
      Parse(Minimal() + "controller: {step_limit: reachable-box, step_limit_factor: 3}\n");
  EXPECT_EQ(box.controller.step_limit, StepLimit::kReachableBox);
  EXPECT_EQ(box.controller.step_limit_factor, 3.0);
  const Scenario penalty =
      Parse(Minimal() + "controller: {step_limit: penalty, penalty_weight: 0.01}\n");
  EXPECT_EQ(penalty.controller.step_limit, StepLimit::kPenalty);
  EXPECT_EQ(penalty.controller.penalty_weight, 0.01);
  // A box on a backend without bounds, a penalty on one that is no
  // least-squares method: refused, naming the field and the capable ones.
  for (const auto& name : RegisteredSolverNames()) {
    const auto solver = MakeRootSolver(name);
    if (!solver->available()) continue;
    SCOPED_TRACE(name);
    const std::string with = Minimal() + "solver: {name: " + name + "}\n";
    if (!solver->capabilities().Has(Capability::kBounds)) {
      ExpectError(with + "controller: {step_limit: reachable-box}\n", "controller.step_limit",
                  {"takes bounds", "'" + name + "' does not", "lm, lm-adaptive"});
    } else {
      EXPECT_NO_THROW(Parse(with + "controller: {step_limit: reachable-box}\n"));
    }
    if (!solver->capabilities().Has(Capability::kTallSystems)) {
      ExpectError(with + "controller: {step_limit: penalty}\n", "controller.step_limit",
                  {"least-squares", "8 equations", "lm, lm-adaptive"});
    } else {
      EXPECT_NO_THROW(Parse(with + "controller: {step_limit: penalty}\n"));
    }
  }
}

TEST(ScenarioFileTest, SquareOnlySolverNeedsASquareHerd) {
  std::string square_only;
  for (const auto& name : RegisteredSolverNames()) {
    const auto solver = MakeRootSolver(name);
    if (solver->available() && !solver->capabilities().Has(Capability::kWideSystems)) square_only = name;
  }
  if (square_only.empty()) GTEST_SKIP() << "no square-only backend is built in";
  const std::string wide = Replace(Minimal(), "  - [-1.5, 3.0]\n", "  - [-1.5, 3.0]\n  - [3.0, 0.0]\n");
  ExpectError(wide + "solver: {name: " + square_only + "}\n", "solver.name",
              {"square systems only", "3 herders for 2 evaders"});
  EXPECT_EQ(Parse(Minimal() + "solver: {name: " + square_only + "}\n").solver.name, square_only);
}

// ---- Whole-document problems ---------------------------------------------

TEST(ScenarioFileTest, YamlSyntaxError) {
  const auto error = ExpectError("T: 0.01\nevaders: [1, 2\nherders: 3\n", "");
  ASSERT_TRUE(error);
  const std::string what = error->what();
  EXPECT_EQ(what.rfind("test.yaml: line ", 0), 0u) << what;
  EXPECT_NE(what.find("column"), std::string::npos) << what;
}

TEST(ScenarioFileTest, EmptyFileAndWrongTopLevel) {
  ExpectError("", "", {"empty"});
  ExpectError("# only a comment\n", "", {"empty"});
  ExpectError("- 1\n- 2\n", "", {"expected a map of scenario fields", "got a list"});
  ExpectError(Minimal() + "---\n" + Minimal(), "", {"more than one YAML document"});
}

TEST(ScenarioFileTest, ErrorTextFormat) {
  EXPECT_STREQ(ScenarioError("a.yaml", "solver.k_max", "bad").what(),
               "a.yaml: field 'solver.k_max': bad");
  EXPECT_STREQ(ScenarioError("a.yaml", "", "bad").what(), "a.yaml: bad");
}

// ---- --set overrides ---------------------------------------------------------

TEST(ScenarioFileTest, ParseOverride) {
  const ScenarioOverride a = ParseOverride("solver.k_max=10");
  EXPECT_EQ(a.path, "solver.k_max");
  EXPECT_EQ(a.value, "10");
  const ScenarioOverride b = ParseOverride("solver.options={lambda: 0.5, rule: a=b}");
  EXPECT_EQ(b.path, "solver.options");
  EXPECT_EQ(b.value, "{lambda: 0.5, rule: a=b}");
  EXPECT_EQ(ParseOverride("description=").value, "");
  for (const char* bad : {"solver.k_max", "=3", " =3", "solver..k_max=3", ".T=1", "T.=1"}) {
    try {
      ParseOverride(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), "--set") << bad;
      EXPECT_EQ(std::string(e.what()).rfind("--set: ", 0), 0u) << e.what();
    }
  }
}

TEST(ScenarioFileTest, OverridesChangeTheTree) {
  const Scenario s = Parse(Minimal(), {ParseOverride("T=0.1"), ParseOverride("solver.k_max=10000"),
                                       ParseOverride("evaders.1.gamma=2"),
                                       ParseOverride("herders.0=[-4, 0.5]"),
                                       ParseOverride("solver.options={lm: {lambda: 0.5}}"),
                                       ParseOverride("controller.K_f=0.3"),
                                       ParseOverride("controller.K_f=0.4"),
                                       ParseOverride("evaders.0.estimate.gamma=0.9")});
  EXPECT_DOUBLE_EQ(s.T, 0.1);
  EXPECT_EQ(s.steps(), 10);
  EXPECT_EQ(s.solver.k_max, 10000);
  EXPECT_DOUBLE_EQ(s.evaders[1].plant.gamma, 2.0);
  EXPECT_DOUBLE_EQ(s.herders[0][0], -4.0);
  EXPECT_DOUBLE_EQ(s.herders[0][1], 0.5);
  EXPECT_EQ(s.solver.SelectedOptions().at("lambda"), "0.5");
  EXPECT_DOUBLE_EQ(s.controller.k_f, 0.4);  // the later --set wins
  EXPECT_DOUBLE_EQ(s.evaders[0].plant.gamma, 1.0);
  EXPECT_DOUBLE_EQ(s.evaders[0].model.gamma, 0.9);
}

TEST(ScenarioFileTest, OverrideIntoAnEmptySection) {
  const Scenario s = Parse(Minimal() + "controller:\n", {ParseOverride("controller.design=explicit")});
  EXPECT_EQ(s.controller.design, ControllerDesign::kExplicit);
}

TEST(ScenarioFileTest, OverrideCreatingAnUnknownField) {
  ExpectError(Minimal(), "solver.kmax", {"unknown field 'kmax'", "(from --set solver.kmax=3)"},
              {ParseOverride("solver.kmax=3")});
  ExpectError(Minimal(), "Tx", {"(from --set Tx=1)"}, {ParseOverride("Tx=1")});
}

TEST(ScenarioFileTest, OverrideWithAnInvalidValue) {
  ExpectError(Minimal(), "T", {"> 0", "(from --set T=-1)"}, {ParseOverride("T=-1")});
  ExpectError(Minimal(), "solver.k_max", {"(from --set solver={k_max: 0})"},
              {ParseOverride("solver={k_max: 0}")});
}

TEST(ScenarioFileTest, OverrideIndexOutOfRange) {
  ExpectError(Minimal(), "evaders.5", {"--set evaders.5.gamma=2", "out of range", "0 to 1"},
              {ParseOverride("evaders.5.gamma=2")});
  ExpectError(Minimal(), "herders.2", {"out of range"}, {ParseOverride("herders.2=[1, 1]")});
}

TEST(ScenarioFileTest, OverrideWithABadPath) {
  ExpectError(Minimal(), "herders.first", {"is a list", "index it with a number"},
              {ParseOverride("herders.first=[1, 1]")});
  ExpectError(Minimal(), "T", {"--set T.value=1", "single value"}, {ParseOverride("T.value=1")});
}

TEST(ScenarioFileTest, OverrideValueMustBeYaml) {
  try {
    Parse(Minimal(), {ParseOverride("herders=[[1, 2]")});
    ADD_FAILURE() << "accepted invalid YAML";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.field(), "herders");
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  }
}

// ---- Files and names -------------------------------------------------------

class ScenarioFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* old = std::getenv("HERDBENCH_SCENARIOS");
    if (old) saved_ = old;
    // One folder per test: ctest runs the tests of this fixture in parallel.
    dir_ = fs::path(testing::MakeTempDir(
        std::string("scenario-folder-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "group");
    std::ofstream(dir_ / "group" / "example.yaml") << Minimal();
    setenv("HERDBENCH_SCENARIOS", dir_.c_str(), 1);
  }
  void TearDown() override {
    if (saved_) {
      setenv("HERDBENCH_SCENARIOS", saved_->c_str(), 1);
    } else {
      unsetenv("HERDBENCH_SCENARIOS");
    }
    fs::remove_all(dir_);
  }
  fs::path dir_;
  std::optional<std::string> saved_;
};

TEST_F(ScenarioFolderTest, ScenariosDirectoryFollowsTheEnvironment) {
  EXPECT_EQ(ScenariosDirectory(), dir_.string());
}

TEST_F(ScenarioFolderTest, ResolvesNamesRelativeToTheFolder) {
  const std::string file = (dir_ / "group" / "example.yaml").string();
  EXPECT_EQ(fs::path(ResolveScenarioPath("group/example")), fs::path(file));
  EXPECT_EQ(fs::path(ResolveScenarioPath("group/example.yaml")), fs::path(file));
  EXPECT_EQ(ResolveScenarioPath(file), file);
}

TEST_F(ScenarioFolderTest, UnknownScenarioName) {
  try {
    ResolveScenarioPath("group/missing");
    ADD_FAILURE() << "resolved a missing scenario";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "group/missing");
    EXPECT_EQ(e.field(), "");
    const std::string what = e.what();
    EXPECT_NE(what.find("no such scenario file"), std::string::npos) << what;
    EXPECT_NE(what.find("herdbench list"), std::string::npos) << what;
  }
  EXPECT_THROW(ResolveScenarioPath("group"), ScenarioError);  // a folder
}

TEST_F(ScenarioFolderTest, LoadNamesTheScenarioByItsPathInTheFolder) {
  const Scenario s = LoadScenario(ResolveScenarioPath("group/example"));
  EXPECT_EQ(s.name, "group/example");
  EXPECT_EQ(s.num_evaders(), 2);
  const fs::path outside = dir_.parent_path() / "herdbench_outside_scenario.yaml";
  std::ofstream(outside) << Minimal();
  EXPECT_EQ(LoadScenario(outside.string()).name, "herdbench_outside_scenario");
  fs::remove(outside);
}

TEST_F(ScenarioFolderTest, LoadAppliesOverridesAndNamesTheFile) {
  const std::string file = (dir_ / "group" / "example.yaml").string();
  EXPECT_DOUBLE_EQ(LoadScenario(file, {ParseOverride("T=0.5")}).T, 0.5);
  try {
    LoadScenario(file, {ParseOverride("controller.Kf=1")});
    ADD_FAILURE() << "accepted controller.Kf";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.field(), "controller.Kf");
  }
}

TEST_F(ScenarioFolderTest, MissingOrUnreadableFile) {
  const std::string missing = (dir_ / "nope.yaml").string();
  try {
    LoadScenario(missing);
    ADD_FAILURE() << "loaded a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadScenario(dir_.string()), ScenarioError);
}

#ifdef HERDBENCH_SOURCE_DIR
// Every scenario file shipped in the repository must load.
TEST(ScenarioFileTest, ShippedScenariosLoad) {
  const fs::path root = fs::path(HERDBENCH_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    try {
      const Scenario s = LoadScenario(entry.path().string());
      EXPECT_GE(s.num_herders(), s.num_evaders()) << entry.path();
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GT(count, 0);
}
#endif

}  // namespace
}  // namespace herdbench
