#include <herdbench/sim/output/run_outputs.h>

#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include <herdbench/models/dimension.h>
#include <herdbench/models/jacobian_method.h>
#include <herdbench/sim/build_info.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/output/run_scene.h>
#include <herdbench/sim/robotarium/robot_summary.h>
#include <herdbench/sim/closed_loop/run_metric_values.h>

namespace herdbench {
namespace {

void AppendNumber(std::string& out, double v, int digits = 17) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  out += buffer;
}

const char* kAxes[] = {"x", "y", "z"};

void AppendAgentHeaders(std::string& out, char prefix, int count) {
  for (int a = 1; a <= count; ++a) {
    for (int c = 0; c < kDim; ++c) {
      out += ',';
      out += prefix;
      out += std::to_string(a) + "_" + kAxes[c];
    }
  }
}

/// The RunMetrics rows of the metric schema that have a summary key, in the
/// schema's order: a number, a whole number, a boolean or null, and the
/// records.
void AddRunMetrics(const RunMetrics& m, nlohmann::ordered_json& j) {
  using metrics::Metric;
  for (const metrics::MetricSpec& spec : metrics::kMetricSchema) {
    if (*spec.summary_key == '\0') continue;
    nlohmann::ordered_json& out = j[spec.summary_key];
    if (spec.type == metrics::ValueType::kRecord) {
      switch (spec.id) {
        case Metric::kErrorAt:
          out = nlohmann::ordered_json::object();
          for (const auto& [second, value] : m.error_at) {
            out[std::to_string(second)] = value;
          }
          break;
        case Metric::kStatusCounts:
          out = m.status_counts;
          break;
        case Metric::kRunStatus:
          out = m.non_finite_state ? "non_finite_state" : "completed";
          break;
        case Metric::kStoppedBy:
          out = m.stopped_by;
          break;
        default:
          throw std::logic_error(std::string("summary.json: no writer for ") +
                                 spec.name);
      }
      continue;
    }
    const std::optional<double> value = metrics::RunMetricValue(spec.id, m);
    if (!value) {
      out = nullptr;
    } else if (spec.type == metrics::ValueType::kFlag) {
      out = *value != 0;
    } else if (spec.type == metrics::ValueType::kCount) {
      out = static_cast<long long>(*value);
    } else {
      out = *value;
    }
  }
}

}  // namespace

// ---- trajectory.csv -------------------------------------------------------

std::string TrajectoryCsvHeader(int num_evaders, int num_herders,
                                bool unicycle) {
  std::string out = "t";
  AppendAgentHeaders(out, 'p', num_evaders);
  AppendAgentHeaders(out, 'h', num_herders);
  AppendAgentHeaders(out, 'r', num_evaders);
  out += ",iterations,residual,solve_time_s,status,root_jump";
  if (unicycle) {
    const auto robot = [&](int r) {
      return r < num_evaders ? "p" + std::to_string(r + 1)
                             : "h" + std::to_string(r - num_evaders + 1);
    };
    const int robots = num_evaders + num_herders;
    for (int r = 0; r < robots; ++r) out += "," + robot(r) + "_th";
    for (int r = 0; r < robots; ++r)
      out += "," + robot(r) + "_v," + robot(r) + "_omega";
  }
  out += "\n";
  return out;
}

void AppendTrajectoryCsvRow(std::string& out, const ClosedLoopSample& s,
                            int digits) {
  AppendNumber(out, s.t, digits);
  for (const Eigen::VectorXd* block : {s.x, s.u, s.reference}) {
    for (Eigen::Index r = 0; r < block->size(); ++r) {
      out += ',';
      AppendNumber(out, (*block)[r], digits);
    }
  }
  if (s.report != nullptr) {
    const SolveReport& rep = *s.report;
    out += ',' + std::to_string(rep.iterations) + ',';
    AppendNumber(out, rep.residual_norm, digits);
    out += ',';
    AppendNumber(out, rep.solve_time_s, digits);
    out += ',';
    out += ToString(rep.status);
  } else {
    out += s.non_finite_end ? ",0,nan,0,non_finite" : ",0,nan,0,end";
  }
  out += ',';
  if (s.tracking != nullptr) {
    AppendNumber(out, s.tracking->root_jump_m, digits);
  } else {
    out += "nan";
  }
  if (s.headings != nullptr) {
    for (Eigen::Index r = 0; r < s.headings->size(); ++r) {
      out += ',';
      AppendNumber(out, (*s.headings)[r], digits);
    }
    for (Eigen::Index r = 0; r < 2 * s.headings->size(); ++r) {
      out += s.unicycle_command != nullptr ? "," : ",nan";
      if (s.unicycle_command != nullptr)
        AppendNumber(out, (*s.unicycle_command)[r], digits);
    }
  }
  out += '\n';
}

std::string FormatTrajectoryCsv(const Trajectory& tr) {
  return FormatTrajectoryCsv(tr, CsvFormat{});
}

std::string FormatTrajectoryCsv(const Trajectory& tr, const CsvFormat& format) {
  const int every = format.every < 1 ? 1 : format.every;
  std::string out = TrajectoryCsvHeader(tr.num_evaders, tr.num_herders);
  out.reserve(out.size() * 4 * (tr.steps / every + 2));
  ForEachRecordedSample(tr, every, [&](const ClosedLoopSample& sample) {
    AppendTrajectoryCsvRow(out, sample, format.significant_digits);
  });
  return out;
}

// ---- summary.json -------------------------------------------------------

std::string FormatSummaryJson(const Scenario& s, const RunMetrics& m,
                              const RunIdentity& id,
                              const RobotRunReport* robot) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["controller"] = std::string(ToString(s.controller.design));
  j["solver"] = id.solver_name;
  j["integrator"] = id.integrator;
  j["T"] = s.T;
  j["steps"] = m.steps;
  j["m"] = static_cast<int>(m.final_p.size()) / kDim;
  j["n"] = static_cast<int>(m.final_h.size()) / kDim;
  j["final_p"] = m.final_p;
  j["final_h"] = m.final_h;
  AddRunMetrics(m, j);
  j["profile"] = s.controller.design == ControllerDesign::kImplicit
                     ? std::string(ToString(s.solver.profile))
                     : std::string("none");
  const bool implicit = s.controller.design == ControllerDesign::kImplicit;
  j["predictor"] = implicit ? std::string(ToString(s.controller.predictor))
                            : std::string("none");
  j["step_limit"] = implicit ? std::string(ToString(s.controller.step_limit))
                             : std::string("none");
  j["seed"] = s.seed;
  j["jacobian"] = std::string(ToString(s.controller.jacobian));
  j["solver_library"] = id.solver_library;
  j["herdbench_commit"] = BuildCommit();
  if (robot != nullptr && robot->used) AddRobotSummary(s, *robot, j);
  // Last, so the keys before it stay where they were.
  j["scene"] = RunSceneJson(s, robot);
  // Text fields are validated as UTF-8 when read; replace rather than throw
  // should anything else slip through.
  return j.dump(2, ' ', false,
                nlohmann::ordered_json::error_handler_t::replace) +
         "\n";
}

std::string FormatSummaryJson(const Scenario& s, const ExperimentResult& r) {
  return FormatSummaryJson(
      s, r.metrics, {r.solver_name, r.solver_library, r.integrator}, &r.robot);
}

// ---- Writing ------------------------------------------------------------

void WriteRunOutputs(const std::string& directory, const Scenario& s,
                     const ExperimentResult& r) {
  const Trajectory& tr = r.trajectory;
  RunOutputWriter writer(directory, tr.num_evaders, tr.num_herders);
  ForEachRecordedSample(
      tr, 1, [&](const ClosedLoopSample& sample) { writer.OnSample(sample); });
  writer.Commit(FormatSummaryJson(s, r));
}

// ---- One line -------------------------------------------------------------

std::string FormatOneLineSummary(const Scenario& s, const RunMetrics& m,
                                 const RunIdentity& id) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %s/%s %s final_error_max=%.4g m k_mean=%.3g "
                "eta_mean=%.3g tau_mean=%.3g us failures=%d",
                s.name.c_str(),
                std::string(ToString(s.controller.design)).c_str(),
                s.controller.design == ControllerDesign::kExplicit
                    ? id.integrator.c_str()
                    : id.solver_name.c_str(),
                m.success ? "success" : "FAILED", m.final_error_max, m.k_mean,
                m.eta_mean, m.tau_mean_s * 1e6, m.failures);
  std::string out = line;
  if (m.non_finite_state) {
    char tail[128];
    std::snprintf(tail, sizeof tail,
                  " (the state became non-finite after %d samples, t=%.6g s)",
                  m.steps, m.steps * s.T);
    out += tail;
  }
  return out;
}

std::string FormatOneLineSummary(const Scenario& s, const ExperimentResult& r) {
  return FormatOneLineSummary(s, r.metrics,
                              {r.solver_name, r.solver_library, r.integrator});
}

}  // namespace herdbench
