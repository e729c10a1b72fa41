#pragma once

#include <vector>

#include <Eigen/Core>

namespace herdbench {

/// Assigns evaders to targets at minimum total squared distance (the
/// Hungarian method, dlib's max_cost_assignment). evaders: stacked 2m
/// positions; targets: stacked 2k positions, k >= m (extra targets stay
/// unused). Returns a[j] = index of evader j's target, a permutation
/// (injective). Ties break deterministically (dlib's order).
///
/// Throws std::invalid_argument for odd sizes, k < m or non-finite input, and
/// std::runtime_error("... built without dlib (HERDBENCH_WITH_DLIB=OFF)")
/// when dlib is not built in.
std::vector<int> AssignTargets(
    const Eigen::Ref<const Eigen::VectorXd>& evaders,
    const Eigen::Ref<const Eigen::VectorXd>& targets);

/// True when AssignTargets works in this build.
bool TargetAssignmentAvailable();

}  // namespace herdbench
