// What one run of a scenario may cost (sim/scenario/scenario_cost.h).
#include <cmath>

#include <herdbench/sim/scenario/scenario_cost.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_field.h>

namespace herdbench::scenario_reading {
namespace {

bool HasInitialisation(const Scenario& s) {
  return s.robot.unicycle() && s.robot.initialise;
}

bool RunsBarrier(const Scenario& s) {
  return s.barrier.single_integrator() ||
         (s.barrier.unicycle() && s.robot.unicycle());
}

double ControllerWork(const Scenario& s) {
  const double m2 = 2.0 * s.num_evaders();
  const double n2 = 2.0 * s.num_herders();
  if (s.controller.design == ControllerDesign::kImplicit)
    return s.solver.k_max * n2 * n2 * (m2 + n2);
  double evaluations = 1.0;
  switch (s.controller.integrator) {
    case ExplicitIntegrator::kEuler:
      break;
    case ExplicitIntegrator::kRk4:
      evaluations = 4.0;
      break;
    case ExplicitIntegrator::kAdaptive:
      evaluations = 6.0;
      break;
  }
  return evaluations * m2 * m2 * (m2 + n2);
}

std::string Describe(const Scenario& s) {
  return std::to_string(s.num_evaders()) + " evaders and " +
         std::to_string(s.num_herders()) + " herders";
}

}  // namespace

double TotalSteps(const Scenario& s) {
  double steps = std::round(s.duration / s.T);
  if (HasInitialisation(s))
    steps += std::round(s.robot.initialisation_timeout / s.T);
  return steps;
}

double EstimatedSampleWork(const Scenario& s) {
  double work = ControllerWork(s);
  if (RunsBarrier(s)) {
    const double robots = s.num_evaders() + s.num_herders();
    work += 2.0 * robots * robots * robots * (robots - 1.0);
  }
  return work;
}

void CheckRunCost(const Scenario& s, const std::string& source) {
  const double samples = std::round(s.duration / s.T);
  const double steps = TotalSteps(s);
  if (steps > kMaxSamples) {
    throw ScenarioError(
        source, "robot.initialisation_timeout",
        "the initialisation may take initialisation_timeout / T = " +
            FormatNumber(steps - samples) + " steps before the run's " +
            FormatNumber(samples) + " samples, " + FormatNumber(steps) +
            " in all, more than a run may have (at most " +
            FormatNumber(kMaxSamples) +
            "); raise T, lower robot.initialisation_timeout or set "
            "robot.initialise: false");
  }
  const int robots = s.num_evaders() + s.num_herders();
  if (RunsBarrier(s) && robots > kMaxBarrierRobots) {
    const long long constraints =
        static_cast<long long>(robots) * (robots - 1) / 2;
    throw ScenarioError(
        source, "barrier",
        "a barrier certificate over " + std::to_string(robots) +
            " robots solves a dense QP of " + std::to_string(constraints) +
            " constraints on " + std::to_string(2 * robots) +
            " velocities every sample; at most " +
            std::to_string(kMaxBarrierRobots) +
            " robots (evaders + herders) may run with a certificate");
  }
  const bool implicit = s.controller.design == ControllerDesign::kImplicit;
  const std::string field = implicit ? "solver.k_max" : "duration";
  const std::string knob =
      implicit ? "lower solver.k_max, use a smaller herd or shorten the run"
               : "use a smaller herd or shorten the run";
  const double sample = EstimatedSampleWork(s);
  if (sample > kMaxSampleWork) {
    throw ScenarioError(
        source, field,
        "one sample with " + Describe(s) +
            (implicit ? " and k_max " + std::to_string(s.solver.k_max) : "") +
            " may cost about " + FormatNumber(sample) +
            " operations, more than a sample may (at most " +
            FormatNumber(kMaxSampleWork) + "); " + knob);
  }
  const double run = sample * steps;
  if (run > kMaxRunWork) {
    throw ScenarioError(
        source, field,
        FormatNumber(steps) + " samples with " + Describe(s) +
            (implicit ? " and k_max " + std::to_string(s.solver.k_max) : "") +
            " may cost about " + FormatNumber(run) +
            " operations, more than a run may (at most " +
            FormatNumber(kMaxRunWork) + "); " + knob);
  }
}

}  // namespace herdbench::scenario_reading
