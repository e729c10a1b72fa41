// The installed conformance cases run on the consumer's own backend.
#include <string>
#include <vector>

#include "damped_newton.h"
#include <herdbench/tests/solvers/conformance/conformance.h>

namespace {
// Before the tests are listed (GoogleTest reads the names in main).
const bool kRegistered = (consumer::RegisterDampedNewton(), true);
}  // namespace

HERDBENCH_INSTANTIATE_CONFORMANCE(Consumer,
                                  std::vector<std::string>{"consumer-newton"});
