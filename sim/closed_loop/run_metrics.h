#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/closed_loop/root_tracking.h>
#include <herdbench/sim/closed_loop/trajectory.h>

namespace herdbench {

/// The share of a run's duration at its end for which a settled-and-stayed
/// run must have every evader within the success radius.
inline constexpr double kStayedFraction = 0.25;

/// The per-run metrics of docs/contracts.md (Metrics; summary.json).
struct RunMetrics {
  int steps = 0;                  ///< samples run
  std::vector<double> final_p;    ///< evader positions at the end
  std::vector<double> final_h;    ///< herder positions at the end
  double final_error_norm = 0.0;  ///< ||x - x*||_2 at the end
  double final_error_max = 0.0;   ///< largest single evader distance at the end
  /// Whole seconds (multiples of 5 s within the run, as strings "5", "10",
  /// ...) -> ||x - x*||_2 at the nearest sample; when several multiples
  /// round to one sample (T > 5 s) only the first is listed.
  std::map<int, double> error_at;
  /// First time after which ||x - x*||_2 stays below settle_threshold; empty
  /// when it never settles.
  std::optional<double> settling_time_s;
  /// Every evader within success_radius at the end, and the run completed.
  bool success = false;
  /// The time of the first sample from which every evader stayed within
  /// success_radius of its reference up to and including the final column;
  /// empty when the final column is outside (or the run did not complete).
  std::optional<double> in_radius_since_s;
  /// Settled and stayed: a success whose evaders stayed within
  /// success_radius for at least the last kStayedFraction of the run's
  /// duration (in_radius_since_s <= (1 - kStayedFraction) * duration). A
  /// run that only passes through the targets at the final time is a
  /// success but not settled_and_stayed.
  bool settled_and_stayed = false;
  /// The authors' stopping rule: the time of the first sample k >= 1 at
  /// which every evader is within success_radius (StopsAtSuccess). With
  /// stop_at_success the run ended there; without it the run went on, and
  /// this is where the rule would have stopped it. Empty when never.
  std::optional<double> stopped_at_success_s;
  /// The state stopped being finite (the run ended early, a failure).
  bool non_finite_state = false;
  double k_mean = 0, k_std = 0;
  int k_max_seen = 0;
  double eta_mean = 0, eta_std = 0;
  double tau_mean_s = 0, tau_std_s = 0;
  int failures = 0;         ///< samples whose status is not converged
  int deadline_misses = 0;  ///< samples with tau > T
  std::map<std::string, int> status_counts;  ///< per SolveStatus name
  /// Which stopping test ended each solve: StopLabel -> samples (implicit
  /// design; the explicit design has no stopping test and leaves it empty).
  std::map<std::string, int> stopped_by;
  /// Root tracking of the implicit design (sim/closed_loop/root_tracking.h); empty for
  /// the explicit design: the 95th percentile over samples of the root jump
  /// max_i ||u_root,i - u_k,i|| (m), the share of samples with a saturated
  /// herder command, and the samples whose root is more than
  /// kBranchSwitchReach v_max T from the previous sample's.
  std::optional<double> root_jump_p95_m;
  std::optional<double> saturated_share;
  std::optional<int> branch_switches;
};

/// Computes RunMetrics column by column as a run goes (it keeps no
/// trajectory): means and population standard deviations over the
/// controller samples (Welford), the rest from the columns as they pass.
class RunMetricsAccumulator : public ClosedLoopObserver {
 public:
  RunMetricsAccumulator(double sample_time, double success_radius,
                        double settle_threshold = 0.05,
                        int error_at_every_s = 5);
  void OnSample(const ClosedLoopSample& sample) override;
  /// The metrics once the final column was seen.
  RunMetrics Finish(const ClosedLoopOutcome& outcome) const;

 private:
  struct Moments {
    int count = 0;
    double sum = 0, mean = 0, m2 = 0;
    void Add(double value);
    void Get(double* mean_out, double* std_out) const;
  };
  void Add(int k, double t, double error_norm, double error_max,
           const SolveReport* report);
  void ScheduleErrorAt(int after_k);

  double sample_time_, success_radius_, settle_threshold_;
  int every_s_;
  RunMetrics out_;
  Moments k_, eta_, tau_;
  RootTrackingSummary tracking_;
  double next_error_at_s_ = 0;  // next multiple of every_s_ to record
  long long next_error_at_k_ = 0;
  double settle_candidate_t_ = 0;  // t of the column after the last miss
  bool last_missed_ = true;        // the previous column missed the threshold
  double in_radius_candidate_t_ = 0;  // as settle_candidate_t_, for the radius
  bool last_outside_ = true;  // the previous column had an evader outside
  bool ended_ = false;
};

/// The metrics of a recorded trajectory (same rules as the accumulator).
RunMetrics ComputeRunMetrics(const Trajectory& trajectory,
                             double success_radius,
                             double settle_threshold = 0.05,
                             int error_at_every_s = 5);

}  // namespace herdbench
