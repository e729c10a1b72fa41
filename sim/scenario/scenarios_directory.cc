#include <cstdlib>

#include <herdbench/sim/scenario/scenarios_directory.h>

#ifndef HERDBENCH_SCENARIOS_DIR
#define HERDBENCH_SCENARIOS_DIR "scenarios"
#endif

namespace herdbench {

std::string ScenariosDirectory() {
  const char* env = std::getenv("HERDBENCH_SCENARIOS");
  if (env && *env) return env;
  return HERDBENCH_SCENARIOS_DIR;
}

}  // namespace herdbench
