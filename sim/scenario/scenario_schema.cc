// The scenario schema (sim/scenario/scenario_schema.h): one short Read*
// function per section of the format (docs/scenarios.md), reading through the
// cursor of sim/scenario/scenario_field.h, and the checks that span sections.
// Every closed set of words becomes its enum here, once.
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <system_error>
#include <utility>

#include <herdbench/control/implicit_controller.h>
#include <herdbench/sim/scenario/robot_scenario_file.h>
#include <herdbench/sim/scenario/scenario_cost.h>
#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/scenario/scenario_schema.h>
#include <herdbench/sim/scenario/scenarios_directory.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::scenario_reading {
namespace {

namespace fs = std::filesystem;

constexpr double kMinHerderEvaderDistance = 1e-6;  // metres

// Size limits (docs/scenarios.md, "Limits"): refused at validation rather
// than found out by running out of memory or time.
constexpr std::size_t kMaxAgents = 256;          // evaders, herders
constexpr double kMaxDuration = 1e9;             // seconds
constexpr double kMinRelativeTolerance = 1e-14;  // adaptive integrator

// The values of the enums of models/ that a scenario names, in the order
// messages list them.
constexpr std::array<EvaderModelKind, 2> kEvaderModelKinds = {
    EvaderModelKind::kInverse, EvaderModelKind::kExponential};
constexpr std::array<JacobianMethod, 3> kJacobianMethods = {
    JacobianMethod::kAnalytic, JacobianMethod::kCentralDifference,
    JacobianMethod::kAutoDiff};

const Names& TopLevelNames() {
  static const Names names = {
      "name",           "description", "T",        "duration",       "v_max",
      "success_radius", "seed",        "defaults", "evaders",        "herders",
      "reference",      "controller",  "solver",   "stop_at_success"};
  static const Names with_robots = [] {
    Names out = names;
    out.insert(out.end(), RobotSectionNames().begin(),
               RobotSectionNames().end());
    return out;
  }();
  return with_robots;
}

const Names& ModelNames() {
  static const Names names = {"model", "gamma", "alpha",
                              "beta",  "sigma", "scare_radius"};
  return names;
}

const Names& EvaderNames() {
  static const Names names = [] {
    Names out = {"position"};
    out.insert(out.end(), ModelNames().begin(), ModelNames().end());
    out.push_back("estimate");
    return out;
  }();
  return names;
}

const Names& ControllerNames() {
  static const Names names = {"design",
                              "K_f",
                              "K_h",
                              "mu",
                              "integrator",
                              "abs_tol",
                              "rel_tol",
                              "jacobian",
                              "predictor",
                              "warm_start",
                              "step_limit",
                              "step_limit_factor",
                              "penalty_weight",
                              "multistart_starts",
                              "multistart_radius"};
  return names;
}

const Names& SolverNames() {
  static const Names names = {
      "name",       "k_max",   "step_tolerance", "residual_tolerance",
      "time_limit", "profile", "options"};
  return names;
}

std::string DefaultName(const std::string& source) {
  const fs::path file(source);
  std::error_code ec_dir, ec_file;
  const fs::path dir = fs::weakly_canonical(ScenariosDirectory(), ec_dir);
  const fs::path full = fs::weakly_canonical(file, ec_file);
  if (!ec_dir && !ec_file) {
    fs::path relative = full.lexically_relative(dir);
    if (!relative.empty() && *relative.begin() != ".." &&
        *relative.begin() != ".") {
      if (relative.extension() == ".yaml" || relative.extension() == ".yml") {
        relative.replace_extension();
      }
      return relative.generic_string();
    }
  }
  return file.stem().string();
}

void ReadHeader(const Field& top, Scenario& s) {
  const Field name = top.At("name");
  s.name = name.present() ? name.Text("a name such as 'paper/table1-inverse'")
                          : DefaultName(s.source_file);
  const Field description = top.At("description");
  if (description.present()) s.description = description.Text("a line of text");

  s.T = Required(top, "T", "the sample time in seconds, a finite number > 0")
            .Number(Bound::kPositive);
  const Field duration = Required(
      top, "duration", "the simulated time in seconds, a finite number >= T");
  s.duration = duration.Number(Bound::kPositive);
  if (s.duration < s.T) {
    duration.Fail("expected a duration >= T (" + FormatNumber(s.T) +
                  " s), got " + FormatNumber(s.duration));
  }
  if (s.duration > kMaxDuration) {
    duration.Fail("expected a duration of at most " +
                  FormatNumber(kMaxDuration) + " s, got " +
                  FormatNumber(s.duration));
  }
  if (std::round(s.duration / s.T) > kMaxSamples) {
    duration.Fail("duration / T = " + FormatNumber(s.duration / s.T) +
                  " samples, more than a run may have (at most " +
                  FormatNumber(kMaxSamples) +
                  "); raise T or shorten the duration");
  }
  s.v_max = OptionalNumber(top, "v_max", Bound::kPositive, s.v_max);
  s.success_radius =
      OptionalNumber(top, "success_radius", Bound::kPositive, s.success_radius);
  const Field seed = top.At("seed");
  if (seed.present()) s.seed = seed.WholeNumber(0, UINT64_MAX);
  const Field stop = top.At("stop_at_success");
  if (stop.present()) s.stop_at_success = stop.Flag();
}

/// Reads the model fields present in `map` over `base`.
EvaderParameters ReadModelFields(const Field& map, EvaderParameters p) {
  const Field model = map.At("model");
  if (model.present())
    p.kind = model.Choice(kEvaderModelKinds, ParseEvaderModelKind);
  p.gamma = OptionalNumber(map, "gamma", Bound::kPositive, p.gamma);
  p.alpha = OptionalNumber(map, "alpha", Bound::kPositive, p.alpha);
  p.beta = OptionalNumber(map, "beta", Bound::kOpenUnit, p.beta);
  p.sigma = OptionalNumber(map, "sigma", Bound::kPositive, p.sigma);
  p.scare_radius =
      OptionalNumber(map, "scare_radius", Bound::kPositive, p.scare_radius);
  return p;
}

const char kModelSectionWhat[] =
    "a map of evader model fields (model, gamma, alpha, beta, sigma, "
    "scare_radius)";

void ReadEvaders(const Field& top, Scenario& s) {
  EvaderParameters defaults;
  const Field defaults_field = top.At("defaults");
  if (OpenSection(defaults_field, ModelNames(), kModelSectionWhat)) {
    defaults = ReadModelFields(defaults_field, defaults);
  }
  const Field list = Required(
      top, "evaders", "a list of evaders, each a map with a 'position'");
  const std::size_t m =
      list.ExpectList("a list of evaders, each a map with a 'position'");
  if (m == 0)
    list.Fail("at least one evader is needed (m >= 1), got an empty list");
  if (m > kMaxAgents) {
    list.Fail("at most " + std::to_string(kMaxAgents) +
              " evaders are supported (each sample "
              "solves a dense system of 2n unknowns), got " +
              std::to_string(m));
  }
  for (std::size_t j = 0; j < m; ++j) {
    const Field entry = list.Element(j);
    entry.ExpectMap(
        "an evader: a map with 'position' and optional model fields");
    entry.AllowOnly(EvaderNames());
    ScenarioEvader evader;
    evader.position = Required(entry, "position", PointSyntax()).Point();
    evader.plant = ReadModelFields(entry, defaults);
    evader.model = evader.plant;
    const Field estimate = entry.At("estimate");
    if (OpenSection(estimate, ModelNames(), kModelSectionWhat)) {
      evader.model = ReadModelFields(estimate, evader.plant);
    }
    s.evaders.push_back(evader);
  }
}

void ReadHerders(const Field& top, Scenario& s) {
  const std::string what =
      "a list of herder start positions, each " + PointSyntax();
  const Field list = Required(top, "herders", what);
  const std::size_t n = list.ExpectList(what);
  if (n == 0)
    list.Fail("at least one herder is needed (n >= 1), got an empty list");
  if (n > kMaxAgents) {
    list.Fail("at most " + std::to_string(kMaxAgents) +
              " herders are supported (each sample "
              "solves a dense system of 2n unknowns), got " +
              std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i)
    s.herders.push_back(list.Element(i).Point());
}

JacobianMethod ReadJacobian(const Field& field) {
  const JacobianMethod method =
      field.Choice(kJacobianMethods, ParseJacobianMethod);
  if (!IsJacobianMethodAvailable(method)) {
    field.Fail(
        "jacobian '" + std::string(ToString(method)) +
        "' is not built into this binary (it needs Ceres); reconfigure with "
        "-DHERDBENCH_WITH_CERES=ON, or use 'analytic' or 'numeric'");
  }
  return method;
}

void ReadController(const Field& top, ScenarioController& c) {
  const Field section = top.At("controller");
  if (!OpenSection(section, ControllerNames(), "a map of controller settings"))
    return;
  c.design = OptionalChoice(section, "design", kControllerDesigns,
                            ParseControllerDesign, c.design);
  c.k_f = OptionalNumber(section, "K_f", Bound::kPositive, c.k_f);
  c.k_h = OptionalNumber(section, "K_h", Bound::kPositive, c.k_h);
  c.mu = OptionalNumber(section, "mu", Bound::kNonNegative, c.mu);
  c.integrator = OptionalChoice(section, "integrator", kExplicitIntegrators,
                                ParseExplicitIntegrator, c.integrator);
  c.integrator_abs_tol = OptionalNumber(section, "abs_tol", Bound::kPositive,
                                        c.integrator_abs_tol);
  c.integrator_rel_tol = OptionalNumber(section, "rel_tol", Bound::kPositive,
                                        c.integrator_rel_tol);
  if (c.integrator_rel_tol < kMinRelativeTolerance) {
    section.At("rel_tol").Fail(
        "expected a relative tolerance >= " +
        FormatNumber(kMinRelativeTolerance) +
        " (doubles resolve about 1e-16; a smaller one cannot be met), got " +
        FormatNumber(c.integrator_rel_tol));
  }
  const Field jacobian = section.At("jacobian");
  if (jacobian.present()) c.jacobian = ReadJacobian(jacobian);
  // `warm_start` is the older name of `predictor` (its two values
  // herders | previous mean the same); one of the two at most.
  const Field predictor = section.At("predictor");
  const Field warm_start = section.At("warm_start");
  if (predictor.present() && warm_start.present()) {
    warm_start.Fail(
        "give controller.predictor only: warm_start is its older name");
  }
  if (warm_start.present()) {
    c.predictor = OptionalChoice(
        section, "warm_start",
        std::array<Predictor, 2>{Predictor::kHerders, Predictor::kPrevious},
        ParsePredictor, c.predictor);
  }
  c.predictor = OptionalChoice(section, "predictor", kPredictors,
                               ParsePredictor, c.predictor);
  c.step_limit = OptionalChoice(section, "step_limit", kStepLimits,
                                ParseStepLimit, c.step_limit);
  c.step_limit_factor = OptionalNumber(section, "step_limit_factor",
                                       Bound::kPositive, c.step_limit_factor);
  c.penalty_weight = OptionalNumber(section, "penalty_weight", Bound::kPositive,
                                    c.penalty_weight);
  const Field starts = section.At("multistart_starts");
  if (starts.present()) {
    c.multistart_starts = static_cast<int>(starts.WholeNumber(2, 4096));
  }
  c.multistart_radius = OptionalNumber(section, "multistart_radius",
                                       Bound::kPositive, c.multistart_radius);
}

Names BuiltInSolvers() {
  Names built;
  for (const auto& name : RegisteredSolverNames()) {
    const auto solver = MakeRootSolver(name);
    if (solver && solver->available()) built.push_back(name);
  }
  return built;
}

std::string ReadSolverName(const Field& field) {
  const Names& registered = RegisteredSolverNames();
  const std::string name =
      field.Text("a solver name, one of: " + JoinNames(registered));
  if (!MakeRootSolver(name)) {
    field.Fail("unknown solver '" + name + "'; expected one of: " +
               JoinNames(registered) + Suggestion(name, registered));
  }
  return name;
}

/// The implicit design runs the root solver: it must be built in and accept
/// the herd's system (wide when n > m).
void CheckSolverFitsHerd(const Field& top, const Scenario& s) {
  if (s.controller.design != ControllerDesign::kImplicit) return;
  const Field field(YAML::Node(), "solver.name", top.file());
  const auto solver = MakeRootSolver(s.solver.name);
  const auto refusal =
      solver->CannotSolve({kDim * s.num_herders(), kDim * s.num_evaders()});
  if (!refusal) return;
  const std::string reason = refusal->Message();
  if (!solver->available()) {
    field.Fail(reason + "; built-in solvers: " + JoinNames(BuiltInSolvers()));
  }
  field.Fail(reason + ": the herd has " + std::to_string(s.num_herders()) +
             " herders for " + std::to_string(s.num_evaders()) +
             " evaders; or use the explicit design");
}

/// A step limit needs a solver that can do it: bounds for reachable-box, a
/// least-squares method (m + n equations in n unknowns) for penalty.
void CheckSolverTakesStepLimit(const Field& top, const Scenario& s) {
  if (s.controller.design != ControllerDesign::kImplicit) return;
  const Field field(YAML::Node(), "controller.step_limit", top.file());
  const auto solver = MakeRootSolver(s.solver.name);
  const int n = kDim * s.num_herders(), m = kDim * s.num_evaders();
  const auto capable = [&] {
    Names names;
    for (const auto& name : RegisteredSolverNames()) {
      const auto other = MakeRootSolver(name);
      if (other &&
          TakesStepLimit(other->capabilities(), s.controller.step_limit)) {
        names.push_back(name);
      }
    }
    return JoinNames(names);
  };
  switch (s.controller.step_limit) {
    case StepLimit::kNone:
      return;
    case StepLimit::kReachableBox:
      if (TakesStepLimit(solver->capabilities(), s.controller.step_limit)) {
        return;
      }
      field.Fail("reachable-box needs a solver that takes bounds; '" +
                 s.solver.name +
                 "' does not (solvers with bounds: " + capable() + ")");
    case StepLimit::kPenalty: {
      const auto refusal = solver->CannotSolve({n, m + n});
      if (!refusal) return;
      const std::string reason = refusal->Message();
      field.Fail("penalty solves " + std::to_string(m + n) +
                 " equations (h and the penalty) in " + std::to_string(n) +
                 " unknowns, a least-squares problem; " + reason +
                 " (solvers for it: " + capable() + ")");
    }
  }
}

void ReadBackendOptions(const Field& field,
                        std::map<std::string, std::string>& options) {
  if (field.empty_section()) return;
  field.ExpectMap("a map of option names to values, e.g. {lambda: 0.1}");
  field.ForEachEntry([&](const std::string& key, const Field& value) {
    options[key] =
        value.Text("a single value (a number, a word or true/false)");
  });
}

/// solver.options: backend name -> that backend's options.
void ReadSolverOptions(
    const Field& field,
    std::map<std::string, std::map<std::string, std::string>>& options) {
  if (field.empty_section()) return;
  field.ExpectMap(
      "a map from backend names to their options, e.g. {lm: {lambda: 0.1}}");
  const Names& registered = RegisteredSolverNames();
  field.ForEachEntry([&](const std::string& backend, const Field& value) {
    if (std::find(registered.begin(), registered.end(), backend) ==
        registered.end()) {
      value.Fail("unknown solver '" + backend +
                 "' (options are grouped by backend name; known: " +
                 JoinNames(registered) + ")");
    }
    ReadBackendOptions(value, options[backend]);
  });
}

void ReadSolver(const Field& top, ScenarioSolver& s) {
  const Field section = top.At("solver");
  if (!OpenSection(section, SolverNames(), "a map of solver settings")) return;
  const Field name = section.At("name");
  if (name.present()) s.name = ReadSolverName(name);
  const Field k_max = section.At("k_max");
  if (k_max.present())
    s.k_max = static_cast<int>(k_max.WholeNumber(1, INT_MAX));
  s.step_tolerance = OptionalNumber(section, "step_tolerance",
                                    Bound::kNonNegative, s.step_tolerance);
  s.residual_tolerance = OptionalNumber(section, "residual_tolerance",
                                        Bound::kPositive, s.residual_tolerance);
  s.time_limit =
      OptionalNumber(section, "time_limit", Bound::kNonNegative, s.time_limit);
  const Field profile = section.At("profile");
  if (profile.present()) {
    const char* expected = "a settings profile: library-defaults or warm-start";
    const std::string text = profile.Text(expected);
    if (!ParseSettingsProfile(text, &s.profile)) {
      profile.Fail(std::string("expected ") + expected + ", got '" + text +
                   "'");
    }
  }
  ReadSolverOptions(section.At("options"), s.options);
}

std::string FormatPoint(const std::array<double, kDim>& p) {
  std::string out = "(";
  for (int d = 0; d < kDim; ++d) out += (d ? ", " : "") + FormatNumber(p[d]);
  return out + ")";
}

void CheckHerd(const Field& top, const Scenario& s) {
  const int m = s.num_evaders();
  const int n = s.num_herders();
  const Field herders = top.At("herders");
  if (n < m) {
    herders.Fail("fewer herders (n = " + std::to_string(n) +
                 ") than evaders (m = " + std::to_string(m) +
                 "): the controller needs n >= m");
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      double squared = 0.0;
      for (int d = 0; d < kDim; ++d) {
        const double diff = s.herders[i][d] - s.evaders[j].position[d];
        squared += diff * diff;
      }
      const double distance = std::sqrt(squared);
      if (distance <= kMinHerderEvaderDistance) {
        herders.Element(i).Fail(
            "herder " + std::to_string(i) + " starts on top of evader " +
            std::to_string(j) + " (evaders." + std::to_string(j) +
            ".position " + FormatPoint(s.evaders[j].position) + "), " +
            FormatNumber(distance) +
            " m apart; expected more than 1e-06 m (the models are singular "
            "there)");
      }
    }
  }
}

}  // namespace

Scenario BuildScenario(const YAML::Node& root, const std::string& source) {
  const Field top(root, "", source);
  if (!root.IsDefined() || root.IsNull()) {
    top.Fail(
        "the file is empty; a scenario needs at least T, duration, evaders, "
        "herders and "
        "reference");
  }
  top.ExpectMap("a map of scenario fields at the top level");
  top.AllowOnly(TopLevelNames());
  Scenario s;
  s.source_file = source;
  ReadHeader(top, s);
  ReadEvaders(top, s);
  ReadHerders(top, s);
  CheckHerd(top, s);
  ReadReference(top, s);
  ReadController(top, s.controller);
  ReadSolver(top, s.solver);
  CheckSolverFitsHerd(top, s);
  CheckSolverTakesStepLimit(top, s);
  ReadRobotSections(root, source, s);
  ReadAndApplyAssignment(root, source, s);
  CheckRunCost(s, source);
  return s;
}

}  // namespace herdbench::scenario_reading
