#pragma once

// How well an implicit controller's roots can be followed: per sample the
// root jump (how far the returned root is from the herders), whether the
// command saturated, and whether the root jumped to another branch; per run
// their summary (summary.json's root_jump_p95_m, saturated_share,
// branch_switches; docs/contracts.md).
//
// The implicit command is v_k = (u_root,k - u_k) / T before saturation
// (control/implicit_controller.h), so u_root,k = u_k + T v_k: the tracker
// needs only the commands the simulator sees.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace herdbench {

/// A root more than this many v_max T (one sample's reach) from the
/// previous sample's root counts as a branch switch.
inline constexpr double kBranchSwitchReach = 10.0;

/// One implicit sample.
struct RootTrackingSample {
  /// max over herders i of ||u_root,i - u_k,i|| (m).
  double root_jump_m = 0;
  /// Some herder's command exceeded v_max (it was saturated).
  bool saturated = false;
  /// max over herders of ||u_root,k,i - u_root,k-1,i|| > kBranchSwitchReach
  /// v_max T (never at the first sample).
  bool branch_switch = false;
};

/// Turns each implicit sample's (u_k, v_k) into a RootTrackingSample.
class RootTracker {
 public:
  /// T > 0 and v_max > 0 (the saturation of the herders' speed).
  RootTracker(double sample_time, double v_max);
  RootTrackingSample Observe(const Eigen::VectorXd& u,
                             const Eigen::VectorXd& command);

 private:
  double sample_time_, v_max_;
  Eigen::VectorXd root_, previous_root_;
  bool has_previous_ = false;
};

/// A run's tracking metrics, in bounded memory whatever the number of
/// samples: the 95th percentile of the root jump is read from a
/// logarithmic histogram with bins 0.1 % wide (1 nm to 10 km; below in the
/// first bin, above in the last), so it is exact to 0.1 %.
class RootTrackingSummary {
 public:
  RootTrackingSummary();
  void Add(const RootTrackingSample& sample);
  int samples() const { return samples_; }
  /// The smallest bin edge below which at least 95 % of the root jumps lie
  /// (nearest rank); nullopt without samples. Non-finite jumps count as
  /// the largest.
  std::optional<double> root_jump_p95_m() const;
  /// Saturated samples / samples; nullopt without samples.
  std::optional<double> saturated_share() const;
  int branch_switches() const { return branch_switches_; }

 private:
  std::vector<std::uint32_t> bins_;
  int samples_ = 0, saturated_ = 0, branch_switches_ = 0;
};

}  // namespace herdbench
