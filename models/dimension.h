#pragma once

namespace herdbench {

/// Spatial dimension of every agent position. The paper works in the plane
/// and notes the method generalises unchanged to 3-D; every stacking of
/// positions in herdbench uses this constant.
inline constexpr int kDim = 2;

}  // namespace herdbench
