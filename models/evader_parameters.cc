#include <herdbench/models/evader_parameters.h>

namespace herdbench {

std::string_view ToString(EvaderModelKind kind) {
  switch (kind) {
    case EvaderModelKind::kInverse:
      return "inverse";
    case EvaderModelKind::kExponential:
      return "exponential";
  }
  return "unknown";
}

std::optional<EvaderModelKind> ParseEvaderModelKind(std::string_view name) {
  if (name == "inverse") return EvaderModelKind::kInverse;
  if (name == "exponential") return EvaderModelKind::kExponential;
  return std::nullopt;
}

}  // namespace herdbench
