#pragma once

#include <vector>

#include <herdbench/models/reference.h>

namespace herdbench {

/// Piecewise-constant targets: x*(t) = targets of the last waypoint whose
/// time is <= t (the first waypoint's before it); derivatives are zero
/// (the jumps are steps the controller absorbs through K_f).
class WaypointReference final : public Reference {
 public:
  struct Waypoint {
    double time = 0.0;             ///< seconds, strictly increasing
    std::vector<double> targets;   ///< kDim*m
  };
  /// Throws std::invalid_argument when empty, not increasing or of mixed sizes.
  explicit WaypointReference(std::vector<Waypoint> waypoints);
  int num_evaders() const override;
  std::string_view type() const override { return "waypoints"; }
  void Evaluate(double t, double* position, double* velocity,
                double* acceleration) const override;

 private:
  std::vector<Waypoint> waypoints_;
};

}  // namespace herdbench
