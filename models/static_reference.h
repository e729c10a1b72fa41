#pragma once

#include <vector>

#include <herdbench/models/reference.h>

namespace herdbench {

/// x*(t) = targets for all t (paper Table I).
class StaticReference final : public Reference {
 public:
  /// targets: kDim*m stacked positions.
  explicit StaticReference(std::vector<double> targets);
  int num_evaders() const override;
  std::string_view type() const override { return "static"; }
  void Evaluate(double t, double* position, double* velocity,
                double* acceleration) const override;

 private:
  std::vector<double> targets_;
};

}  // namespace herdbench
