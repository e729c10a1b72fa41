#include "sim/run_outputs.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "models/dimension.h"
#include "models/jacobian_method.h"
#include "sim/atomic_file.h"

#ifndef HERDBENCH_GIT_COMMIT
#define HERDBENCH_GIT_COMMIT "unknown"
#endif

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

std::vector<double> Flat(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

std::string FormatTrajectoryCsv(const Trajectory& tr) {
  return FormatTrajectoryCsv(tr, CsvFormat{});
}

std::string FormatTrajectoryCsv(const Trajectory& tr, const CsvFormat& format) {
  const int every = format.every < 1 ? 1 : format.every;
  const int digits = format.significant_digits;
  std::string out = "t";
  AppendAgentHeaders(out, 'p', tr.num_evaders);
  AppendAgentHeaders(out, 'h', tr.num_herders);
  AppendAgentHeaders(out, 'r', tr.num_evaders);
  out += ",iterations,residual,solve_time_s,status\n";
  out.reserve(out.size() * 4 * (tr.steps / every + 2));
  for (int k = 0; k <= tr.steps; ++k) {
    if (k % every != 0 && k != tr.steps) continue;
    AppendNumber(out, tr.t[k], digits);
    for (const Eigen::MatrixXd* block : {&tr.evaders, &tr.herders, &tr.reference}) {
      for (int r = 0; r < block->rows(); ++r) {
        out += ',';
        AppendNumber(out, (*block)(r, k), digits);
      }
    }
    if (k < tr.steps) {
      const SolveReport& rep = tr.reports[k];
      out += ',' + std::to_string(rep.iterations) + ',';
      AppendNumber(out, rep.residual_norm, digits);
      out += ',';
      AppendNumber(out, rep.solve_time_s, digits);
      out += ',';
      out += ToString(rep.status);
    } else {
      out += ",0,nan,0,end";
    }
    out += '\n';
  }
  return out;
}

std::string FormatSummaryJson(const Scenario& s, const ExperimentResult& r) {
  const RunMetrics& m = r.metrics;
  const Trajectory& tr = r.trajectory;
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["controller"] = s.controller.design;
  j["solver"] = r.solver_name;
  j["integrator"] = r.integrator;
  j["T"] = s.T;
  j["steps"] = tr.steps;
  j["m"] = tr.num_evaders;
  j["n"] = tr.num_herders;
  j["final_p"] = Flat(tr.evaders.col(tr.steps));
  j["final_h"] = Flat(tr.herders.col(tr.steps));
  j["final_error_norm"] = m.final_error_norm;
  j["final_error_max"] = m.final_error_max;
  nlohmann::ordered_json error_at = nlohmann::ordered_json::object();
  for (const auto& [second, value] : m.error_at) {
    error_at[std::to_string(second)] = value;
  }
  j["error_at"] = error_at;
  j["settling_time_s"] = m.settling_time_s ? nlohmann::ordered_json(*m.settling_time_s)
                                           : nlohmann::ordered_json(nullptr);
  j["success"] = m.success;
  j["k_mean"] = m.k_mean;
  j["k_std"] = m.k_std;
  j["k_max_seen"] = m.k_max_seen;
  j["eta_mean"] = m.eta_mean;
  j["eta_std"] = m.eta_std;
  j["tau_mean_s"] = m.tau_mean_s;
  j["tau_std_s"] = m.tau_std_s;
  j["failures"] = m.failures;
  j["deadline_misses"] = m.deadline_misses;
  std::map<std::string, int> counts;
  for (const SolveReport& rep : tr.reports) ++counts[std::string(ToString(rep.status))];
  j["status_counts"] = counts;
  j["stopped_by"] = m.stopped_by;
  j["profile"] = s.controller.design == "implicit"
                     ? std::string(ToString(s.solver.profile))
                     : std::string("none");
  j["seed"] = s.seed;
  j["jacobian"] = std::string(ToString(s.controller.jacobian));
  j["solver_library"] = r.solver_library;
  j["herdbench_commit"] = HERDBENCH_GIT_COMMIT;
  return j.dump(2) + "\n";
}

void WriteRunOutputs(const std::string& directory, const Scenario& s,
                     const ExperimentResult& r) {
  WriteFileAtomically(directory + "/trajectory.csv", FormatTrajectoryCsv(r.trajectory));
  WriteFileAtomically(directory + "/summary.json", FormatSummaryJson(s, r));
}

std::string FormatOneLineSummary(const Scenario& s, const ExperimentResult& r) {
  const RunMetrics& m = r.metrics;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %s/%s %s final_error_max=%.4g m k_mean=%.3g "
                "eta_mean=%.3g tau_mean=%.3g us failures=%d",
                s.name.c_str(), s.controller.design.c_str(),
                s.controller.design == "explicit" ? r.integrator.c_str()
                                                  : r.solver_name.c_str(),
                m.success ? "success" : "FAILED", m.final_error_max, m.k_mean,
                m.eta_mean, m.tau_mean_s * 1e6, m.failures);
  return line;
}

}  // namespace herdbench
