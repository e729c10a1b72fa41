#pragma once

// Where each problem of herd-v1 (generator herd-v1-generator-1) sits in its
// composition, from its index alone: the generator emits the problems in a
// fixed nested order — size (HerdV1Sizes order), model (inverse,
// exponential, mixed), origin (planted, snapshot), start distance (near,
// mid, far), instance (0, 1) — so a results file that carries only problem
// indices (test_set_results.h) can be split by class without generating the
// set. tests/testset checks this against the generated set.

#include <optional>
#include <utility>

#include "bench/testset/test_problem.h"
#include "bench/testset/test_set.h"

namespace herdbench::testset {

struct ProblemClass {
  int num_evaders = 0, num_herders = 0;
  ModelClass model = ModelClass::kInverse;
  Origin origin = Origin::kPlanted;
  DistanceClass distance = DistanceClass::kNear;
  int instance = 0;
  bool wide() const { return num_herders > num_evaders; }
};

inline constexpr int kHerdV1Instances = 2;
/// Problems per size: 3 models × 2 origins × 3 distances × 2 instances.
inline constexpr int kHerdV1PerSize = 3 * 2 * 3 * kHerdV1Instances;

/// The class of herd-v1 problem `index`; empty outside [0, 324).
inline std::optional<ProblemClass> HerdV1Class(int index) {
  const auto& sizes = HerdV1Sizes();
  if (index < 0 || index >= kHerdV1PerSize * static_cast<int>(sizes.size())) {
    return std::nullopt;
  }
  ProblemClass c;
  const auto& [m, n] = sizes[static_cast<std::size_t>(index / kHerdV1PerSize)];
  c.num_evaders = m;
  c.num_herders = n;
  int rest = index % kHerdV1PerSize;
  c.model = static_cast<ModelClass>(rest / 12);
  rest %= 12;
  c.origin = static_cast<Origin>(rest / 6);
  rest %= 6;
  c.distance = static_cast<DistanceClass>(rest / kHerdV1Instances);
  c.instance = rest % kHerdV1Instances;
  return c;
}

}  // namespace herdbench::testset
