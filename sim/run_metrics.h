#pragma once

#include <map>
#include <optional>
#include <string>

#include "sim/trajectory.h"

namespace herdbench {

/// The per-run metrics of DESIGN §5 (summary.json).
struct RunMetrics {
  double final_error_norm = 0.0;  ///< ||x - x*||_2 at the end
  double final_error_max = 0.0;   ///< largest single evader distance at the end
  /// Whole seconds (multiples of 5 s within the run, as strings "5", "10",
  /// ...) -> ||x - x*||_2 at that time.
  std::map<int, double> error_at;
  /// First time after which ||x - x*||_2 stays below settle_threshold; empty
  /// when it never settles.
  std::optional<double> settling_time_s;
  bool success = false;  ///< every evader within success_radius at the end
  double k_mean = 0, k_std = 0;
  int k_max_seen = 0;
  double eta_mean = 0, eta_std = 0;
  double tau_mean_s = 0, tau_std_s = 0;
  int failures = 0;         ///< samples whose status is not converged
  int deadline_misses = 0;  ///< samples with tau > T
  /// Which stopping test ended each solve: StopLabel -> samples (implicit
  /// design; the explicit design has no stopping test and leaves it empty).
  std::map<std::string, int> stopped_by;
};

/// Means and population standard deviations over the controller samples.
RunMetrics ComputeRunMetrics(const Trajectory& trajectory,
                             double success_radius,
                             double settle_threshold = 0.05,
                             int error_at_every_s = 5);

}  // namespace herdbench
