#pragma once

#include <string_view>

namespace herdbench {

/// The desired evader positions x*(t) (kDim*m) with their first and second
/// time derivatives. The desired closed loop is f*(x, t) = dx*/dt - K_f (x - x*).
class Reference {
 public:
  virtual ~Reference() = default;
  virtual int num_evaders() const = 0;
  /// "static", "sinusoid", "waypoints".
  virtual std::string_view type() const = 0;
  /// Writes x*(t), dx*/dt, d^2x*/dt^2 (kDim*m each); null outputs are skipped.
  virtual void Evaluate(double t, double* position, double* velocity,
                        double* acceleration) const = 0;
};

}  // namespace herdbench
