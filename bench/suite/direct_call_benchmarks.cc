// direct/<backend>/<scenario> and wrapped/<backend>/<scenario>: placeholder
// until the direct-call family lands (registers nothing).
#include "bench/suite/benchmark_suite.h"

namespace herdbench::bench {

int RegisterDirectCallBenchmarks(const SuiteConfig&) { return 0; }

}  // namespace herdbench::bench
