#pragma once

// Independent tasks run in parallel in forked worker processes.
//
// Why processes and not threads: the tasks are whole closed-loop runs with
// any backend, and not every backend library may be used from two threads
// at once (Ipopt with MUMPS keeps global state; docs/contracts.md,
// `herdbench montecarlo`). A worker process shares nothing with the others,
// so every backend is safe, and a crash in a library ends that worker with
// a clear error instead of the whole program.
//
// Contract of RunTasksInWorkerProcesses(count, jobs, task, on_result):
//   - task(i) is called exactly once for every i in [0, count); its result
//     is handed to on_result(i, text) in the calling process. Results arrive
//     in completion order, not in task order: callers that need an order
//     sort by i.
//   - jobs <= 1 (or count <= 1): everything runs in the calling process, in
//     task order, and exceptions from task propagate unchanged.
//   - jobs > 1: min(jobs, count) workers are forked; each takes the next
//     unstarted task when it finishes one (dynamic balancing). task must
//     return text without '\n' (a '\n' is replaced by a space). The calling
//     process must have no other threads (fork copies only the caller).
//     An exception in a task, or a worker that dies (a signal, an exit),
//     stops every worker and throws WorkerError naming the task and the
//     reason. Workers leave by _exit, so they never flush the parent's
//     buffers or run its destructors.

#include <functional>
#include <stdexcept>
#include <string>

namespace herdbench {

/// A CPU-time budget per task, for tasks that may never return (a library
/// that loops inside one call without calling back, where no time limit of
/// its own can stop it).
///
/// Contract: with cpu_seconds > 0 every task runs in a worker process (also
/// for jobs <= 1: then one worker). Before each task the worker sets its
/// soft RLIMIT_CPU to the CPU time it has used plus cpu_seconds (whole
/// seconds, as the kernel counts them); a task that reaches the limit ends
/// its worker (SIGXCPU), on_limit(task) is called in the calling process
/// instead of on_result, and a fresh worker takes the remaining tasks. CPU
/// time, unlike wall time, hardly depends on the load of the machine, so
/// which tasks reach a limit well above their normal cost does not either.
/// cpu_seconds = 0: no limit (on_limit unused).
struct WorkerTaskLimit {
  int cpu_seconds = 0;
  std::function<void(int task)> on_limit;
};

/// A task failed in, or killed, its worker process.
class WorkerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void RunTasksInWorkerProcesses(
    int count, int jobs, const std::function<std::string(int)>& task,
    const std::function<void(int, const std::string&)>& on_result,
    const WorkerTaskLimit& limit = {});

}  // namespace herdbench
