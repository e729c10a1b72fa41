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

/// A task failed in, or killed, its worker process.
class WorkerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void RunTasksInWorkerProcesses(
    int count, int jobs, const std::function<std::string(int)>& task,
    const std::function<void(int, const std::string&)>& on_result);

}  // namespace herdbench
