// RunOutputWriter (sim/output/run_outputs.h): streams a run's trajectory.csv into
// a staging folder, then publishes it with summary.json as one pair.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include <herdbench/models/dimension.h>
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/output/output_folder.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/output/run_publish.h>

namespace herdbench {
namespace {

namespace fs = std::filesystem;

std::string Errno() {
  return std::strerror(errno);
}

// ---- Signal cleanup -----------------------------------------------------

// The staging folder of the run in progress, for the signal handler: it
// removes the folder's files and the folder (async-signal-safe calls only),
// then lets the signal take its default action.
constexpr std::size_t kPathBytes = 4096;
char g_temp_dir[kPathBytes];
char g_temp_files[2][kPathBytes];
std::atomic<bool> g_temp_armed{false};
struct sigaction g_previous[3];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void RemoveTempOnSignal(int signal) {
  if (g_temp_armed.load()) {
    ::unlink(g_temp_files[0]);
    ::unlink(g_temp_files[1]);
    ::rmdir(g_temp_dir);
  }
  for (int k = 0; k < 3; ++k) {
    if (kSignals[k] == signal) ::sigaction(signal, &g_previous[k], nullptr);
  }
  ::raise(signal);
}

bool CopyPath(char* to, const std::string& from) {
  if (from.size() + 1 > kPathBytes) return false;
  std::memcpy(to, from.c_str(), from.size() + 1);
  return true;
}

void ArmSignalCleanup(const std::string& dir) {
  if (!CopyPath(g_temp_dir, dir) ||
      !CopyPath(g_temp_files[0], dir + "/" + kTrajectoryFile) ||
      !CopyPath(g_temp_files[1], dir + "/" + kSummaryFile)) {
    return;  // the stale-temporary sweep of the next run cleans up instead
  }
  struct sigaction action {};
  action.sa_handler = RemoveTempOnSignal;
  sigemptyset(&action.sa_mask);
  for (int k = 0; k < 3; ++k) ::sigaction(kSignals[k], &action, &g_previous[k]);
  g_temp_armed.store(true);
}

void DisarmSignalCleanup() {
  if (!g_temp_armed.exchange(false)) return;
  for (int k = 0; k < 3; ++k) ::sigaction(kSignals[k], &g_previous[k], nullptr);
}

/// Holds SIGINT, SIGTERM and SIGHUP back while it lives: they are delivered
/// when it ends, so a publishing step is never cut in half.
class HeldSignals {
 public:
  HeldSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    ::sigprocmask(SIG_BLOCK, &set, &previous_);
  }
  ~HeldSignals() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t previous_;
};

void SyncPath(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

double RunOutputWriter::EstimatedCsvBytes(int m, int n, int steps) {
  // At most 24 characters and a comma per number (17 significant digits).
  const double columns = 1.0 + kDim * (2.0 * m + n) + 5.0 + 3.0 * (m + n);
  return (steps + 2.0) * columns * 25.0;
}

RunOutputWriter::RunOutputWriter(const std::string& directory, int m, int n,
                                 bool unicycle)
    : directory_(directory) {
  const fs::path dir = ResolveRunOutputFolder(directory);
  dir_ = dir.string();
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !fs::is_directory(dir, ec)) {
    throw OutputError("output folder '" + directory +
                      "': exists and is not a folder");
  }
  const fs::path parent = dir.parent_path();
  fs::create_directories(parent, ec);
  if (ec) {
    throw OutputError("output folder '" + directory + "': cannot create '" +
                      parent.string() + "': " + ec.message());
  }
  RemoveStaleTemporaries(dir_);
  // Stage beside DIR (on its file system, as DIR is no mount point), or
  // inside a mount point or a folder whose parent takes no new entries. A
  // folder that another run may swap away is never staged in.
  bool inside = exists && IsMountPoint(dir);
  std::string reason;
  if (!inside) {
    temp_ = StagingPathBeside(dir).string();
    fs::remove_all(temp_, ec);
    if (::mkdir(temp_.c_str(), 0777) != 0) {
      reason = "cannot write in '" + parent.string() + "': " + Errno();
      inside = exists;
    }
  }
  if (inside) {
    temp_ = (dir / NewRunFolderName()).string();
    if (::mkdir(temp_.c_str(), 0777) != 0)
      reason = "cannot create files in it: " + Errno();
    else
      reason.clear();
  }
  if (!reason.empty()) {
    temp_.clear();
    throw OutputError("output folder '" + directory + "': " + reason);
  }
  ArmSignalCleanup(temp_);
  const std::string csv_path = temp_ + "/" + kTrajectoryFile;
  csv_ = std::fopen(csv_path.c_str(), "wb");
  if (csv_ == nullptr) {
    const std::string why = Errno();
    DisarmSignalCleanup();
    fs::remove_all(temp_, ec);
    temp_.clear();
    throw OutputError("cannot write '" + directory + "/" + kTrajectoryFile +
                      "': " + why);
  }
  row_ = TrajectoryCsvHeader(m, n, unicycle);
  Flush();
}

RunOutputWriter::~RunOutputWriter() {
  if (csv_ != nullptr) std::fclose(csv_);
  if (!temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
  DisarmSignalCleanup();
}

void RunOutputWriter::Flush() {
  if (std::fwrite(row_.data(), 1, row_.size(), csv_) != row_.size()) {
    throw OutputError("cannot write '" + directory_ + "/" + kTrajectoryFile +
                      "': " + Errno());
  }
  row_.clear();
}

void RunOutputWriter::OnSample(const ClosedLoopSample& sample) {
  AppendTrajectoryCsvRow(row_, sample);
  if (row_.size() >= (64u << 10) || sample.report == nullptr) Flush();
}

void RunOutputWriter::Commit(const std::string& summary_json) {
  const std::string where = "cannot write '" + directory_ + "/";
  const bool csv_ok = std::fflush(csv_) == 0 && ::fsync(::fileno(csv_)) == 0;
  const std::string csv_error = Errno();
  const bool csv_closed = std::fclose(csv_) == 0;
  csv_ = nullptr;
  if (!csv_ok || !csv_closed)
    throw OutputError(where + kTrajectoryFile + "': " + csv_error);
  const std::string summary_path = temp_ + "/" + kSummaryFile;
  std::FILE* f = std::fopen(summary_path.c_str(), "wb");
  if (f == nullptr) throw OutputError(where + kSummaryFile + "': " + Errno());
  const bool written = std::fwrite(summary_json.data(), 1, summary_json.size(),
                                   f) == summary_json.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const std::string summary_error = Errno();
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    throw OutputError(where + kSummaryFile + "': " + summary_error);
  }
  SyncPath(temp_);

  const fs::path dir(dir_);
  CommitTestHook("HERDBENCH_TEST_COMMIT_READY", false);
  const CommitLock lock(dir.parent_path(), directory_);
  CommitTestHook("HERDBENCH_TEST_COMMIT_PAUSE", true);
  {
    const HeldSignals held;
    PublishRun(temp_, dir,
               directory_);  // throws with the earlier pair in place
    DisarmSignalCleanup();
  }
  SyncPath(dir.parent_path());
  SyncPath(dir);
}

}  // namespace herdbench
