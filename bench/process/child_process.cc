#include "bench/process/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace herdbench::process {
namespace {

namespace fs = std::filesystem;

// Owns posix_spawn_file_actions_t.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

std::vector<char*> CStrings(const std::vector<std::string>& items) {
  std::vector<char*> out;
  out.reserve(items.size() + 1);
  for (const std::string& s : items) {
    out.push_back(const_cast<char*>(s.c_str()));
  }
  out.push_back(nullptr);
  return out;
}

}  // namespace

int RunChild(const ChildSpec& spec) {
  if (spec.argv.empty()) throw ChildError("no program to run");
  const std::string& program = spec.argv.front();
  FileActions actions;
  // Output files are opened before the chdir, so relative paths are ours.
  const int flags = O_WRONLY | O_CREAT | O_TRUNC;
  if (!spec.stdout_path.empty() &&
      posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO,
                                       spec.stdout_path.c_str(), flags,
                                       0644) != 0) {
    throw ChildError(program + ": cannot redirect stdout");
  }
  if (!spec.stderr_path.empty() &&
      posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO,
                                       spec.stderr_path.c_str(), flags,
                                       0644) != 0) {
    throw ChildError(program + ": cannot redirect stderr");
  }
  if (!spec.working_directory.empty() &&
      posix_spawn_file_actions_addchdir_np(
          actions.get(), spec.working_directory.c_str()) != 0) {
    throw ChildError(program + ": cannot set the working directory");
  }
  std::vector<char*> argv = CStrings(spec.argv);
  std::vector<char*> envp;
  if (spec.environment) envp = CStrings(*spec.environment);
  char* const* env = spec.environment ? envp.data() : environ;
  pid_t pid = 0;
  const bool search = program.find('/') == std::string::npos;
  const int rc = search ? posix_spawnp(&pid, program.c_str(), actions.get(),
                                       nullptr, argv.data(), env)
                        : posix_spawn(&pid, program.c_str(), actions.get(),
                                      nullptr, argv.data(), env);
  if (rc != 0) {
    throw ChildError(program + ": cannot start: " + std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw ChildError(program +
                       ": waiting for it failed: " + std::strerror(errno));
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 128;
}

std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(begin, end - begin);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    begin = end + 1;
  }
  return "";
}

std::string CurrentExecutableDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) {
    throw ChildError("cannot locate the running executable (/proc/self/exe): " +
                     ec.message());
  }
  return exe.parent_path().string();
}

}  // namespace herdbench::process
