#include <cmath>

#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

int Scenario::steps() const {
  if (!(T > 0.0) || !std::isfinite(duration)) return 0;
  return static_cast<int>(std::lround(duration / T));
}

}  // namespace herdbench
