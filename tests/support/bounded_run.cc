#include "tests/support/bounded_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace herdbench::testing {
namespace {

long ResidentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return 0;
}

BoundedResult Watch(pid_t pid, int output_fd, double seconds, long max_rss_mb) {
  BoundedResult r;
  const auto start = std::chrono::steady_clock::now();
  if (output_fd >= 0) ::fcntl(output_fd, F_SETFL, O_NONBLOCK);
  for (;;) {
    if (output_fd >= 0) {
      char buffer[4096];
      ssize_t got;
      while ((got = ::read(output_fd, buffer, sizeof buffer)) > 0) r.output.append(buffer, got);
    }
    int status = 0;
    struct rusage usage {};
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) {
      r.peak_rss_kb = usage.ru_maxrss;
      r.finished = WIFEXITED(status) && !r.timed_out && !r.too_big;
      if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
      break;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.timed_out && !r.too_big) {
      if (elapsed > seconds) {
        r.timed_out = true;
        ::kill(pid, SIGKILL);
      } else if (ResidentKb(pid) > max_rss_mb * 1024) {
        r.too_big = true;
        ::kill(pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (output_fd >= 0) {
    char buffer[4096];
    ssize_t got;
    ::fcntl(output_fd, F_SETFL, 0);
    while ((got = ::read(output_fd, buffer, sizeof buffer)) > 0) r.output.append(buffer, got);
    ::close(output_fd);
  }
  return r;
}

}  // namespace

BoundedResult RunBounded(const std::function<int()>& work, double seconds, long max_rss_mb) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 111;
    try {
      code = work();
    } catch (...) {
      code = 112;
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  return Watch(pid, -1, seconds, max_rss_mb);
}

BoundedResult RunCommandBounded(const std::string& program, const std::vector<std::string>& args,
                                double seconds, long max_rss_mb,
                                const std::vector<std::string>& env, const std::string& cwd) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  return Watch(pid, fds[0], seconds, max_rss_mb);
}

}  // namespace herdbench::testing
