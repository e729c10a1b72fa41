#include <herdbench/sim/montecarlo/worker_processes.h>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace herdbench {
namespace {

// Protocol, one line per message. Parent -> worker: "<task>\n". Worker ->
// parent: "R <task> <text>\n" (a result) or "E <task> <message>\n" (the
// task threw; the worker then exits).

std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

/// Writes all of `text`; false when the other end is gone.
bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// Reads what is there into `buffer`; 0 at end of file, < 0 on error.
ssize_t ReadSome(int fd, std::string& buffer) {
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n > 0) buffer.append(chunk, static_cast<std::size_t>(n));
    return n;
  }
}

/// How a worker ends when its task reached the CPU limit (its SIGXCPU
/// handler's exit status; no core file, unlike the signal's default).
constexpr int kCpuLimitExitStatus = 124;

extern "C" void ExitOnCpuLimit(int) {
  ::_exit(kCpuLimitExitStatus);
}

/// Whole CPU seconds (user + system) this process has used, rounded up.
rlim_t CpuSecondsUsed() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  const long long micro =
      (static_cast<long long>(usage.ru_utime.tv_sec) + usage.ru_stime.tv_sec) *
          1000000LL +
      usage.ru_utime.tv_usec + usage.ru_stime.tv_usec;
  return static_cast<rlim_t>((micro + 999999) / 1000000);
}

/// Soft RLIMIT_CPU = used + seconds (the hard limit as it is).
void LimitNextTask(int seconds) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_CPU, &limit) != 0) ::_exit(1);
  limit.rlim_cur = CpuSecondsUsed() + static_cast<rlim_t>(seconds);
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_cur > limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
  }
  if (::setrlimit(RLIMIT_CPU, &limit) != 0) ::_exit(1);
}

[[noreturn]] void WorkerLoop(int in_fd, int out_fd,
                             const std::function<std::string(int)>& task,
                             int cpu_seconds) {
  if (cpu_seconds > 0) {
    struct sigaction on_limit {};
    on_limit.sa_handler = ExitOnCpuLimit;
    sigemptyset(&on_limit.sa_mask);
    ::sigaction(SIGXCPU, &on_limit, nullptr);
  }
  std::string buffer;
  for (;;) {
    std::size_t eol;
    while ((eol = buffer.find('\n')) == std::string::npos) {
      if (ReadSome(in_fd, buffer) <= 0) ::_exit(0);  // no more tasks
    }
    const int i = std::atoi(buffer.substr(0, eol).c_str());
    buffer.erase(0, eol + 1);
    if (cpu_seconds > 0) LimitNextTask(cpu_seconds);
    std::string message;
    bool ok = false;
    try {
      message = "R " + std::to_string(i) + " " + OneLine(task(i)) + "\n";
      ok = true;
    } catch (const std::exception& e) {
      message = "E " + std::to_string(i) + " " + OneLine(e.what()) + "\n";
    } catch (...) {
      message = "E " + std::to_string(i) + " unknown exception\n";
    }
    if (!WriteAll(out_fd, message) || !ok) ::_exit(1);
  }
}

std::string DescribeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::strsignal(sig);
    return "ended by signal " + std::to_string(sig) + " (" +
           (name != nullptr ? name : "unknown") + ")";
  }
  if (WIFEXITED(status)) {
    return "exited with status " + std::to_string(WEXITSTATUS(status));
  }
  return "ended with wait status " + std::to_string(status);
}

struct Worker {
  pid_t pid = -1;
  int to_fd = -1;    // tasks to the worker
  int from_fd = -1;  // results from the worker
  std::string buffer;
  int task = -1;  // the task it is working on, -1 when idle
};

/// Owns the workers: whatever happens, they are stopped and reaped, and
/// SIGPIPE is restored, when this goes out of scope.
class WorkerSet {
 public:
  WorkerSet() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, &old_sigpipe_);
  }
  ~WorkerSet() {
    for (Worker& w : workers_) {
      CloseFd(w.to_fd);
      CloseFd(w.from_fd);
      if (w.pid > 0) {
        ::kill(w.pid, SIGKILL);
        int status = 0;
        while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
        }
      }
    }
    ::sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  }
  WorkerSet(const WorkerSet&) = delete;
  WorkerSet& operator=(const WorkerSet&) = delete;

  void Start(int jobs, const std::function<std::string(int)>& task,
             int cpu_seconds) {
    workers_.reserve(static_cast<std::size_t>(jobs));
    for (int k = 0; k < jobs; ++k) {
      workers_.push_back(Worker());
      Restart(workers_.back(), task, cpu_seconds);
    }
  }

  /// Forks a new worker process into `slot`, which must hold no live one
  /// (never started, or reaped by Died, which closes its pipes).
  void Restart(Worker& slot, const std::function<std::string(int)>& task,
               int cpu_seconds) {
    std::fflush(nullptr);  // the children must not inherit unwritten output
    int to[2], from[2];
    if (::pipe(to) != 0) throw WorkerError(Reason("pipe"));
    if (::pipe(from) != 0) {
      ::close(to[0]);
      ::close(to[1]);
      throw WorkerError(Reason("pipe"));
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {to[0], to[1], from[0], from[1]}) ::close(fd);
      throw WorkerError(Reason("fork"));
    }
    if (pid == 0) {
      // A worker never outlives the process that started it (killed,
      // interrupted): the kernel ends it with SIGKILL then.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(1);
      ::close(to[1]);
      ::close(from[0]);
      // Only its own pipes: the others' ends would hide their EOFs.
      for (const Worker& w : workers_) {
        if (w.to_fd >= 0) ::close(w.to_fd);
        if (w.from_fd >= 0) ::close(w.from_fd);
      }
      WorkerLoop(to[0], from[1], task, cpu_seconds);
    }
    ::close(to[0]);
    ::close(from[1]);
    slot.pid = pid;
    slot.to_fd = to[1];
    slot.from_fd = from[0];
    slot.buffer.clear();
    slot.task = -1;
  }

  std::vector<Worker>& workers() { return workers_; }

  /// Gives `w` task `i`, or closes its task pipe (it then exits) when i < 0.
  void Assign(Worker& w, int i) {
    w.task = i;
    if (i < 0) {
      CloseFd(w.to_fd);
      return;
    }
    if (!WriteAll(w.to_fd, std::to_string(i) + "\n")) {
      throw WorkerError("worker process " + std::to_string(w.pid) +
                        " for task " + std::to_string(i) + ": " + Died(w));
    }
  }

  /// Why worker `w` is gone (reaps it; its wait status into *status).
  std::string Died(Worker& w, int* status_out = nullptr) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w.pid = -1;
    CloseFd(w.to_fd);
    CloseFd(w.from_fd);
    if (status_out != nullptr) *status_out = status;
    return DescribeStatus(status);
  }

  /// Reaps every worker (each has been told to stop); throws when one did
  /// not exit cleanly.
  void Finish() {
    for (Worker& w : workers_) {
      CloseFd(w.to_fd);
      CloseFd(w.from_fd);
      if (w.pid <= 0) continue;
      const pid_t pid = w.pid;
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      w.pid = -1;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw WorkerError("worker process " + std::to_string(pid) + " " +
                          DescribeStatus(status));
      }
    }
  }

  static void CloseFd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }

 private:
  static std::string Reason(const char* call) {
    return std::string("cannot start worker processes: ") + call + ": " +
           std::strerror(errno);
  }

  std::vector<Worker> workers_;
  struct sigaction old_sigpipe_ {};
};

/// Handles the complete lines in w.buffer: hands each result on and gives
/// the worker its next task. Throws WorkerError when the task failed.
void HandleLines(
    WorkerSet& set, Worker& w, int& next, int count,
    const std::function<void(int, const std::string&)>& on_result) {
  std::size_t eol;
  while ((eol = w.buffer.find('\n')) != std::string::npos) {
    const std::string line = w.buffer.substr(0, eol);
    w.buffer.erase(0, eol + 1);
    const std::size_t space = line.find(' ', 2);
    const std::string index_text =
        line.size() > 2
            ? line.substr(
                  2, space == std::string::npos ? std::string::npos : space - 2)
            : "";
    const std::string text =
        space == std::string::npos ? "" : line.substr(space + 1);
    const int i = std::atoi(index_text.c_str());
    if (line.rfind("E ", 0) == 0) {
      throw WorkerError("task " + index_text + " failed: " + text);
    }
    if (line.rfind("R ", 0) != 0 || i != w.task) {
      throw WorkerError("worker process " + std::to_string(w.pid) +
                        ": unexpected message '" + line.substr(0, 80) + "'");
    }
    on_result(i, text);
    set.Assign(w, next < count ? next++ : -1);
  }
}

}  // namespace

void RunTasksInWorkerProcesses(
    int count, int jobs, const std::function<std::string(int)>& task,
    const std::function<void(int, const std::string&)>& on_result,
    const WorkerTaskLimit& limit) {
  if (count <= 0) return;
  jobs = std::max(1, std::min(jobs, count));
  const int cpu_seconds = std::max(0, limit.cpu_seconds);
  if (jobs <= 1 && cpu_seconds == 0) {
    for (int i = 0; i < count; ++i) on_result(i, task(i));
    return;
  }
  WorkerSet set;
  set.Start(jobs, task, cpu_seconds);
  int next = 0;
  for (Worker& w : set.workers()) set.Assign(w, next++);
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Worker*> busy;
    for (Worker& w : set.workers()) {
      if (w.task < 0) continue;
      fds.push_back({w.from_fd, POLLIN, 0});
      busy.push_back(&w);
    }
    if (busy.empty()) break;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw WorkerError(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t k = 0; k < busy.size(); ++k) {
      if (fds[k].revents == 0) continue;
      Worker& w = *busy[k];
      const ssize_t n = ReadSome(w.from_fd, w.buffer);
      if (n <= 0) {
        const int task_index = w.task;
        const pid_t pid = w.pid;
        int status = 0;
        const std::string why = set.Died(w, &status);
        const bool hit_limit =
            cpu_seconds > 0 &&
            ((WIFEXITED(status) &&
              WEXITSTATUS(status) == kCpuLimitExitStatus) ||
             (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU));
        if (!hit_limit) {
          throw WorkerError("worker process " + std::to_string(pid) +
                            " running task " + std::to_string(task_index) +
                            " " + why);
        }
        if (limit.on_limit) limit.on_limit(task_index);
        w.task = -1;
        if (next < count) {
          set.Restart(w, task, cpu_seconds);
          set.Assign(w, next++);
        }
        continue;
      }
      HandleLines(set, w, next, count, on_result);
    }
  }
  set.Finish();
}

}  // namespace herdbench
