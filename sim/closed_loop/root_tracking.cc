#include <herdbench/sim/closed_loop/root_tracking.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <herdbench/models/agent_distance.h>
#include <herdbench/models/dimension.h>

namespace herdbench {
namespace {

constexpr double kSmallest = 1e-9;  // m: the first bin's upper edge
constexpr double kLargest = 1e4;    // m: above goes to the last bin
constexpr double kBinRatio = 1.001;

int BinCount() {
  return static_cast<int>(
             std::ceil(std::log(kLargest / kSmallest) / std::log(kBinRatio))) +
         2;
}

/// Bin 0: <= kSmallest; bin b: (kSmallest r^(b-1), kSmallest r^b]; the last
/// bin: beyond kLargest or not finite.
int BinOf(double v, int bins) {
  if (!(v > kSmallest)) return std::isnan(v) ? bins - 1 : 0;
  if (!(v <= kLargest)) return bins - 1;
  const int b =
      static_cast<int>(std::ceil(std::log(v / kSmallest) / std::log(kBinRatio)));
  return std::clamp(b, 1, bins - 2);
}

double UpperEdge(int b, int bins) {
  if (b >= bins - 1) return std::numeric_limits<double>::infinity();
  return kSmallest * std::pow(kBinRatio, b);
}

}  // namespace

RootTracker::RootTracker(double sample_time, double v_max)
    : sample_time_(sample_time), v_max_(v_max) {
  if (!(sample_time > 0) || !(v_max > 0)) {
    throw std::invalid_argument("RootTracker: T and v_max must be > 0");
  }
}

RootTrackingSample RootTracker::Observe(const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& command) {
  RootTrackingSample s;
  root_ = u + sample_time_ * command;
  s.root_jump_m = LargestAgentDistance(root_, u);
  for (Eigen::Index i = 0; i + kDim <= command.size(); i += kDim) {
    s.saturated = s.saturated || command.segment<kDim>(i).norm() > v_max_;
  }
  if (has_previous_) {
    s.branch_switch = LargestAgentDistance(root_, previous_root_) >
                      kBranchSwitchReach * v_max_ * sample_time_;
  }
  previous_root_ = root_;
  has_previous_ = true;
  return s;
}

RootTrackingSummary::RootTrackingSummary() : bins_(BinCount(), 0) {}

void RootTrackingSummary::Add(const RootTrackingSample& sample) {
  ++bins_[BinOf(sample.root_jump_m, static_cast<int>(bins_.size()))];
  ++samples_;
  saturated_ += sample.saturated;
  branch_switches_ += sample.branch_switch;
}

std::optional<double> RootTrackingSummary::root_jump_p95_m() const {
  if (samples_ == 0) return std::nullopt;
  // Nearest rank: the ceil(0.95 N)-th smallest value.
  const long long rank =
      static_cast<long long>(std::ceil(0.95 * static_cast<double>(samples_)));
  long long seen = 0;
  const int bins = static_cast<int>(bins_.size());
  for (int b = 0; b < bins; ++b) {
    seen += bins_[b];
    if (seen >= rank) return UpperEdge(b, bins);
  }
  return UpperEdge(bins - 1, bins);
}

std::optional<double> RootTrackingSummary::saturated_share() const {
  if (samples_ == 0) return std::nullopt;
  return static_cast<double>(saturated_) / samples_;
}

}  // namespace herdbench
