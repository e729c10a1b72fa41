// `herdbench-workload BACKEND`: runs the regression gate's instruction
// workload (bench/gate/instruction_workload.h) once and prints its summary
// as one line of JSON on stdout. Meant to run as
//   valgrind --tool=callgrind --collect-atstart=no --instr-atstart=no
//            herdbench-workload BACKEND   (one command line)
// so that callgrind counts the solve calls only: instrumentation starts at
// the first counted solve and event collection is toggled on and off around
// each of them. Natively the toggles are no-ops.
// Exit codes: 0 done, 2 bad arguments (unknown or not built-in backend, a
// scenario or option error), 3 anything unexpected.
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

#include "bench/gate/instruction_workload.h"
#include <herdbench/sim/build_info.h>
#include <herdbench/sim/scenario/scenario_file.h>

#if HERDBENCH_HAVE_CALLGRIND
#include <valgrind/callgrind.h>
#endif

#ifndef HERDBENCH_COMPILER
#define HERDBENCH_COMPILER "unknown"
#endif
#ifndef HERDBENCH_BUILD_TYPE
#define HERDBENCH_BUILD_TYPE "unknown"
#endif

namespace {

class CallgrindWindow final : public herdbench::gate::MeasurementWindow {
 public:
  void Open() override {
#if HERDBENCH_HAVE_CALLGRIND
    if (!instrumenting_) {
      CALLGRIND_START_INSTRUMENTATION;
      instrumenting_ = true;
    }
    CALLGRIND_TOGGLE_COLLECT;
#endif
  }
  void Close() override {
#if HERDBENCH_HAVE_CALLGRIND
    CALLGRIND_TOGGLE_COLLECT;
#endif
  }
  void Finish() {
#if HERDBENCH_HAVE_CALLGRIND
    if (instrumenting_) CALLGRIND_STOP_INSTRUMENTATION;
#endif
    instrumenting_ = false;
  }

 private:
  bool instrumenting_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::strncmp(argv[1], "-", 1) == 0) {
    std::fprintf(stderr,
                 "usage: herdbench-workload BACKEND\n"
                 "Runs the regression gate's instruction workload:\n  %s\n",
                 herdbench::gate::InstructionWorkloadDescription().c_str());
    return 2;
  }
  CallgrindWindow window;
  try {
    herdbench::gate::WorkloadSummary summary =
        herdbench::gate::RunInstructionWorkload(argv[1], window);
    window.Finish();
    summary.herdbench_commit = herdbench::BuildCommit();
    summary.compiler = HERDBENCH_COMPILER;
    summary.build_type = HERDBENCH_BUILD_TYPE;
    std::printf("%s\n", herdbench::gate::WorkloadSummaryJson(summary).c_str());
    return std::fflush(stdout) == 0 ? 0 : 3;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "herdbench-workload: error: %s\n", e.what());
    return 2;
  } catch (const herdbench::ScenarioError& e) {
    std::fprintf(stderr, "herdbench-workload: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "herdbench-workload: internal error: %s\n", e.what());
    return 3;
  }
}
