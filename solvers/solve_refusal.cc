#include <herdbench/solvers/solve_refusal.h>

#include <herdbench/solvers/solver_registry.h>

namespace herdbench {

std::string SolveRefusal::Message() const {
  const std::string who = "solver '" + solver + "'";
  const std::string sizes = std::to_string(size.num_equations) +
                            " equations in " +
                            std::to_string(size.num_unknowns) + " unknowns";
  switch (cause) {
    case Cause::kNotBuiltIn:
      return who + " is not built into this binary; " + how_to_enable;
    case Cause::kNonPositiveSize:
      return who + ": problem sizes must be positive";
    case Cause::kMissingCapability:
      break;
  }
  if (missing == Capability::kTallSystems) {
    std::string tall;
    for (const BackendDescriptor* d : RegisteredBackends()) {
      if (!d->capabilities.Has(Capability::kTallSystems)) continue;
      tall += (tall.empty() ? "" : ", ") + std::string(d->name);
    }
    return who + ": " + sizes +
           " is overdetermined; it needs m <= n (least-squares backends "
           "take m > n: " +
           tall + ")";
  }
  if (missing == Capability::kWideSystems) {
    return who + " " + std::string(RefusalReason(missing)) +
           ", but the problem has " + sizes +
           " (more herders than evaders); choose a solver that accepts wide "
           "systems";
  }
  return who + " " + std::string(RefusalReason(missing));
}

}  // namespace herdbench
