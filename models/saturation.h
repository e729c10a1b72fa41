#pragma once

#include <cmath>

#include <herdbench/models/dimension.h>

namespace herdbench {

/// Scales every agent's velocity vector (kDim entries each, `agents` of them
/// stacked in v) down to norm v_max when it is larger (docs/mathematics.md
/// §7). A
/// non-finite vector is left as is, so failures stay visible.
inline void SaturateAgentVelocities(double* v, int agents, double v_max) {
  for (int a = 0; a < agents; ++a) {
    double* w = v + a * kDim;
    double n2 = 0.0;
    for (int c = 0; c < kDim; ++c) n2 += w[c] * w[c];
    if (n2 > v_max * v_max) {
      const double scale = v_max / std::sqrt(n2);
      for (int c = 0; c < kDim; ++c) w[c] *= scale;
    }
  }
}

}  // namespace herdbench
