#include <herdbench/solvers/backend_table.h>

namespace herdbench {

std::string MarkdownBackendTable(
    const std::vector<const BackendDescriptor*>& backends) {
  std::string out =
      "| name | library | wide | thread safe | alloc-free solve | bounds | "
      "tall (least squares) | options |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const BackendDescriptor* d : backends) {
    const CapabilitySet c = d->capabilities;
    const auto cell = [&](Capability capability, const char* no) {
      return std::string(c.Has(capability) ? "yes" : no);
    };
    std::string options;
    for (const OptionSpec& o : d->options) {
      options += (options.empty() ? "`" : ", `") + std::string(o.name) + "`";
    }
    out += "| `" + std::string(d->name) + "` | " +
           (d->library.empty() ? std::string("built-in")
                               : std::string(d->library)) +
           " | " + cell(Capability::kWideSystems, "square") + " | " +
           cell(Capability::kThreadSafe, "no") + " | " +
           cell(Capability::kAllocationFree, "no") + " | " +
           cell(Capability::kBounds, "no") + " | " +
           cell(Capability::kTallSystems, "no") + " | " +
           (options.empty() ? "none" : options) + " |\n";
  }
  return out;
}

}  // namespace herdbench
