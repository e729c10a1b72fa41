#include <herdbench/solvers/capability.h>

namespace herdbench {

std::string_view ToString(Capability capability) {
  switch (capability) {
    case Capability::kWideSystems:
      return "wide_systems";
    case Capability::kNeedsJacobian:
      return "needs_jacobian";
    case Capability::kThreadSafe:
      return "thread_safe";
    case Capability::kAllocationFree:
      return "allocation_free";
    case Capability::kBounds:
      return "bounds";
    case Capability::kTallSystems:
      return "tall_systems";
  }
  return "unknown";
}

std::string_view RefusalReason(Capability capability) {
  switch (capability) {
    case Capability::kWideSystems:
      return "solves square systems only";
    case Capability::kNeedsJacobian:
      return "does not use the Jacobian";
    case Capability::kThreadSafe:
      return "runs one solve at a time in a process";
    case Capability::kAllocationFree:
      return "allocates during a solve";
    case Capability::kBounds:
      return "does not take bounds";
    case Capability::kTallSystems:
      return "is not a least-squares method";
  }
  return "lacks a capability";
}

}  // namespace herdbench
