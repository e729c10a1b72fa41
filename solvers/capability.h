#pragma once

// What a backend can do, as a typed set (BackendDescriptor::capabilities,
// RootSolver::capabilities()), and the text that explains the lack of each
// capability when a problem needs it (RootSolver::CannotSolve).

#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace herdbench {

/// One thing a backend can do.
enum class Capability : std::uint8_t {
  /// Accepts m < n (more unknowns than equations).
  kWideSystems,
  /// Calls Evaluate with J requested.
  kNeedsJacobian,
  /// Distinct instances may run concurrently.
  kThreadSafe,
  /// Solve() does not touch the heap.
  kAllocationFree,
  /// Takes per-solve bounds lower <= u <= upper (RootSolver::SetBounds) and
  /// never returns a point outside them.
  kBounds,
  /// Accepts m > n (more equations than unknowns) and then minimises
  /// ||h||^2: a least-squares method, not only a root finder.
  kTallSystems,
};

/// Every capability, in the order `herdbench list` and the docs show them.
inline constexpr Capability kAllCapabilities[] = {
    Capability::kWideSystems, Capability::kNeedsJacobian,
    Capability::kThreadSafe,  Capability::kAllocationFree,
    Capability::kBounds,      Capability::kTallSystems};

/// A short stable name, e.g. "wide_systems".
std::string_view ToString(Capability capability);

/// What a problem or a caller needs that a backend without `capability`
/// does not do, e.g. "solves square systems only": the explanation of a
/// refusal (SolveRefusal::Message composes it with the sizes).
std::string_view RefusalReason(Capability capability);

/// A set of capabilities (a bit per Capability); constexpr throughout.
class CapabilitySet {
 public:
  constexpr CapabilitySet() = default;
  constexpr CapabilitySet(std::initializer_list<Capability> capabilities) {
    for (Capability c : capabilities) bits_ |= Bit(c);
  }

  constexpr bool Has(Capability capability) const {
    return (bits_ & Bit(capability)) != 0;
  }
  constexpr CapabilitySet With(Capability capability) const {
    CapabilitySet out = *this;
    out.bits_ |= Bit(capability);
    return out;
  }
  constexpr CapabilitySet Without(Capability capability) const {
    CapabilitySet out = *this;
    out.bits_ &= static_cast<std::uint8_t>(~Bit(capability));
    return out;
  }
  friend constexpr bool operator==(CapabilitySet a, CapabilitySet b) {
    return a.bits_ == b.bits_;
  }
  friend constexpr bool operator!=(CapabilitySet a, CapabilitySet b) {
    return !(a == b);
  }

 private:
  static constexpr std::uint8_t Bit(Capability c) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(c));
  }
  std::uint8_t bits_ = 0;
};

}  // namespace herdbench
