// `herdbench --version`: the version, the commit and compiler of the build,
// and every registered backend with its library (or how to build it in).
#include <string>

#include "apps/cli_commands.h"
#include <herdbench/sim/build_info.h>
#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::cli {

std::string VersionText() {
  std::string text = std::string("herdbench ") + BuildVersion() + " (commit " +
                     BuildCommit() + ")\n" + "built with " + BuildCompiler() +
                     "\nbackends:\n";
  for (const BackendDescriptor* backend : RegisteredBackends()) {
    text += "  " + std::string(backend->name) + ": " +
            backend->LibraryVersion() + "\n";
  }
  if (!text.empty() && text.back() == '\n') text.pop_back();  // CLI11 adds it
  return text;
}

}  // namespace herdbench::cli
