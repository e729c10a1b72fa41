#include "sim/run_outputs.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "models/dimension.h"
#include "models/jacobian_method.h"
#include "sim/atomic_file.h"
#include "sim/build_info.h"
#include "sim/robot_summary.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

constexpr char kTrajectoryFile[] = "trajectory.csv";
constexpr char kSummaryFile[] = "summary.json";

void AppendNumber(std::string& out, double v, int digits = 17) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  out += buffer;
}

const char* kAxes[] = {"x", "y", "z"};

void AppendAgentHeaders(std::string& out, char prefix, int count) {
  for (int a = 1; a <= count; ++a) {
    for (int c = 0; c < kDim; ++c) {
      out += ',';
      out += prefix;
      out += std::to_string(a) + "_" + kAxes[c];
    }
  }
}

std::string Errno() { return std::strerror(errno); }

// ---- Signal cleanup -----------------------------------------------------

// The temporary folder of the run in progress, for the signal handler: it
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
  if (!CopyPath(g_temp_dir, dir) || !CopyPath(g_temp_files[0], dir + "/" + kTrajectoryFile) ||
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

// ---- Folders ------------------------------------------------------------

/// `directory` as an absolute, normal path without a trailing slash.
fs::path NormalDirectory(const std::string& directory) {
  fs::path p = fs::absolute(fs::path(directory)).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

bool ProcessIsGone(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

/// The pid of "<prefix><digits>", or -1.
long PidAfter(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  long pid = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

void SyncPath(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

/// True when `dir` holds nothing but a run's two files.
bool HoldsOnlyRunFiles(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != kTrajectoryFile && name != kSummaryFile) return false;
  }
  return !ec;
}

int ExchangePaths(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
#else
  errno = ENOSYS;
  return -1;
#endif
}

}  // namespace

// ---- trajectory.csv -------------------------------------------------------

std::string TrajectoryCsvHeader(int num_evaders, int num_herders, bool unicycle) {
  std::string out = "t";
  AppendAgentHeaders(out, 'p', num_evaders);
  AppendAgentHeaders(out, 'h', num_herders);
  AppendAgentHeaders(out, 'r', num_evaders);
  out += ",iterations,residual,solve_time_s,status";
  if (unicycle) {
    const auto robot = [&](int r) {
      return r < num_evaders ? "p" + std::to_string(r + 1) : "h" + std::to_string(r - num_evaders + 1);
    };
    const int robots = num_evaders + num_herders;
    for (int r = 0; r < robots; ++r) out += "," + robot(r) + "_th";
    for (int r = 0; r < robots; ++r) out += "," + robot(r) + "_v," + robot(r) + "_omega";
  }
  out += "\n";
  return out;
}

void AppendTrajectoryCsvRow(std::string& out, const ClosedLoopSample& s, int digits) {
  AppendNumber(out, s.t, digits);
  for (const Eigen::VectorXd* block : {s.x, s.u, s.reference}) {
    for (Eigen::Index r = 0; r < block->size(); ++r) {
      out += ',';
      AppendNumber(out, (*block)[r], digits);
    }
  }
  if (s.report != nullptr) {
    const SolveReport& rep = *s.report;
    out += ',' + std::to_string(rep.iterations) + ',';
    AppendNumber(out, rep.residual_norm, digits);
    out += ',';
    AppendNumber(out, rep.solve_time_s, digits);
    out += ',';
    out += ToString(rep.status);
  } else {
    out += s.non_finite_end ? ",0,nan,0,non_finite" : ",0,nan,0,end";
  }
  if (s.headings != nullptr) {
    for (Eigen::Index r = 0; r < s.headings->size(); ++r) {
      out += ',';
      AppendNumber(out, (*s.headings)[r], digits);
    }
    for (Eigen::Index r = 0; r < 2 * s.headings->size(); ++r) {
      out += s.unicycle_command != nullptr ? "," : ",nan";
      if (s.unicycle_command != nullptr) AppendNumber(out, (*s.unicycle_command)[r], digits);
    }
  }
  out += '\n';
}

std::string FormatTrajectoryCsv(const Trajectory& tr) {
  return FormatTrajectoryCsv(tr, CsvFormat{});
}

std::string FormatTrajectoryCsv(const Trajectory& tr, const CsvFormat& format) {
  const int every = format.every < 1 ? 1 : format.every;
  std::string out = TrajectoryCsvHeader(tr.num_evaders, tr.num_herders);
  out.reserve(out.size() * 4 * (tr.steps / every + 2));
  ForEachRecordedSample(tr, every, [&](const ClosedLoopSample& sample) {
    AppendTrajectoryCsvRow(out, sample, format.significant_digits);
  });
  return out;
}

// ---- summary.json -------------------------------------------------------

std::string FormatSummaryJson(const Scenario& s, const RunMetrics& m, const RunIdentity& id,
                              const RobotRunReport* robot) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["controller"] = std::string(ToString(s.controller.design));
  j["solver"] = id.solver_name;
  j["integrator"] = id.integrator;
  j["T"] = s.T;
  j["steps"] = m.steps;
  j["m"] = static_cast<int>(m.final_p.size()) / kDim;
  j["n"] = static_cast<int>(m.final_h.size()) / kDim;
  j["final_p"] = m.final_p;
  j["final_h"] = m.final_h;
  j["final_error_norm"] = m.final_error_norm;
  j["final_error_max"] = m.final_error_max;
  nlohmann::ordered_json error_at = nlohmann::ordered_json::object();
  for (const auto& [second, value] : m.error_at) {
    error_at[std::to_string(second)] = value;
  }
  j["error_at"] = error_at;
  j["settling_time_s"] = m.settling_time_s ? nlohmann::ordered_json(*m.settling_time_s)
                                           : nlohmann::ordered_json(nullptr);
  j["success"] = m.success;
  j["k_mean"] = m.k_mean;
  j["k_std"] = m.k_std;
  j["k_max_seen"] = m.k_max_seen;
  j["eta_mean"] = m.eta_mean;
  j["eta_std"] = m.eta_std;
  j["tau_mean_s"] = m.tau_mean_s;
  j["tau_std_s"] = m.tau_std_s;
  j["failures"] = m.failures;
  j["deadline_misses"] = m.deadline_misses;
  j["status_counts"] = m.status_counts;
  j["run_status"] = m.non_finite_state ? "non_finite_state" : "completed";
  j["stopped_by"] = m.stopped_by;
  j["profile"] = s.controller.design == ControllerDesign::kImplicit
                     ? std::string(ToString(s.solver.profile))
                     : std::string("none");
  j["seed"] = s.seed;
  j["jacobian"] = std::string(ToString(s.controller.jacobian));
  j["solver_library"] = id.solver_library;
  j["herdbench_commit"] = BuildCommit();
  if (robot != nullptr && robot->used) AddRobotSummary(s, *robot, j);
  // Text fields are validated as UTF-8 when read; replace rather than throw
  // should anything else slip through.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string FormatSummaryJson(const Scenario& s, const ExperimentResult& r) {
  return FormatSummaryJson(s, r.metrics, {r.solver_name, r.solver_library, r.integrator},
                           &r.robot);
}

// ---- Writing ------------------------------------------------------------

int RemoveStaleTemporaries(const std::string& directory) {
  const fs::path dir = NormalDirectory(directory);
  const std::string name = dir.filename().string();
  int removed = 0;
  std::error_code ec;
  const auto sweep = [&](const fs::path& folder, const std::vector<std::string>& prefixes) {
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      for (const std::string& prefix : prefixes) {
        if (ProcessIsGone(PidAfter(entry, prefix))) stale.push_back(it->path());
      }
    }
    for (const fs::path& p : stale) {
      std::error_code remove_ec;
      if (fs::remove_all(p, remove_ec) > 0) ++removed;
    }
  };
  if (!name.empty() && dir.has_parent_path()) {
    sweep(dir.parent_path(), {"." + name + ".tmp.", "." + name + ".old."});
  }
  ec.clear();
  sweep(dir, {".trajectory.csv.tmp.", ".summary.json.tmp.", ".probe.tmp."});
  return removed;
}

double FreeBytesFor(const std::string& directory) {
  fs::path p = NormalDirectory(directory);
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec) && p.has_parent_path() && p != p.root_path()) {
    p = p.parent_path();
  }
  struct statvfs info {};
  if (::statvfs(p.c_str(), &info) != 0) return -1;
  return static_cast<double>(info.f_bavail) * static_cast<double>(info.f_frsize);
}

double RunOutputWriter::EstimatedCsvBytes(int m, int n, int steps) {
  // At most 24 characters and a comma per number (17 significant digits).
  const double columns = 1.0 + kDim * (2.0 * m + n) + 4.0 + 3.0 * (m + n);
  return (steps + 2.0) * columns * 25.0;
}

RunOutputWriter::RunOutputWriter(const std::string& directory, int m, int n, bool unicycle)
    : directory_(directory) {
  const fs::path dir = NormalDirectory(directory);
  if (dir.filename().empty() || !dir.has_parent_path()) {
    throw OutputError("output folder '" + directory +
                      "': cannot write a run's outputs into the root folder");
  }
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError("output folder '" + directory + "': exists and is not a folder");
  }
  const fs::path parent = dir.parent_path();
  fs::create_directories(parent, ec);
  if (ec) {
    throw OutputError("output folder '" + directory + "': cannot create '" + parent.string() +
                      "': " + ec.message());
  }
  if (fs::is_directory(dir, ec)) RemoveStaleTemporaries(directory);
  temp_ = (parent / ("." + dir.filename().string() + ".tmp." +
                     std::to_string(static_cast<long>(::getpid()))))
              .string();
  fs::remove_all(temp_, ec);
  if (::mkdir(temp_.c_str(), 0777) != 0) {
    throw OutputError("output folder '" + directory + "': cannot write in '" + parent.string() +
                      "': " + Errno());
  }
  ArmSignalCleanup(temp_);
  const std::string csv_path = temp_ + "/" + kTrajectoryFile;
  csv_ = std::fopen(csv_path.c_str(), "wb");
  if (csv_ == nullptr) {
    const std::string reason = Errno();
    DisarmSignalCleanup();
    fs::remove_all(temp_, ec);
    throw OutputError("cannot write '" + directory + "/" + kTrajectoryFile + "': " + reason);
  }
  row_ = TrajectoryCsvHeader(m, n, unicycle);
  Flush();
}

RunOutputWriter::~RunOutputWriter() {
  if (csv_ != nullptr) std::fclose(csv_);
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
  DisarmSignalCleanup();
}

void RunOutputWriter::Flush() {
  if (std::fwrite(row_.data(), 1, row_.size(), csv_) != row_.size()) {
    throw OutputError("cannot write '" + directory_ + "/" + kTrajectoryFile + "': " + Errno());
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
  if (!csv_ok || !csv_closed) throw OutputError(where + kTrajectoryFile + "': " + csv_error);
  const std::string summary_path = temp_ + "/" + kSummaryFile;
  std::FILE* f = std::fopen(summary_path.c_str(), "wb");
  if (f == nullptr) throw OutputError(where + kSummaryFile + "': " + Errno());
  const bool written = std::fwrite(summary_json.data(), 1, summary_json.size(), f) ==
                       summary_json.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const std::string summary_error = Errno();
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    throw OutputError(where + kSummaryFile + "': " + summary_error);
  }
  SyncPath(temp_, true);

  const fs::path dir = NormalDirectory(directory_);
  const fs::path temp(temp_);
  std::error_code ec;
  const auto fail = [&](const std::string& what) {
    throw OutputError("cannot replace the outputs in '" + directory_ + "': " + what + ": " +
                      Errno());
  };
  if (!fs::exists(dir, ec)) {
    if (::rename(temp.c_str(), dir.c_str()) != 0) fail("rename");
  } else if (HoldsOnlyRunFiles(dir)) {
    // The old pair and the new pair trade places in one step.
    if (ExchangePaths(temp, dir) == 0) {
      fs::remove_all(temp, ec);  // now the previous run's folder
    } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
      const fs::path old = dir.parent_path() / ("." + dir.filename().string() + ".old." +
                                                std::to_string(static_cast<long>(::getpid())));
      fs::remove_all(old, ec);
      if (::rename(dir.c_str(), old.c_str()) != 0) fail("rename");
      if (::rename(temp.c_str(), dir.c_str()) != 0) {
        const int saved = errno;
        ::rename(old.c_str(), dir.c_str());
        errno = saved;
        fail("rename");
      }
      fs::remove_all(old, ec);
    } else {
      fail("exchange");
    }
  } else {
    // Other files live there: move the two in, both complete already.
    for (const char* file : {kTrajectoryFile, kSummaryFile}) {
      if (::rename((temp / file).c_str(), (dir / file).c_str()) != 0) fail(file);
    }
    fs::remove_all(temp, ec);
  }
  committed_ = true;
  DisarmSignalCleanup();
  SyncPath(dir.parent_path(), true);
  SyncPath(dir, true);
}

void WriteRunOutputs(const std::string& directory, const Scenario& s, const ExperimentResult& r) {
  const Trajectory& tr = r.trajectory;
  RunOutputWriter writer(directory, tr.num_evaders, tr.num_herders);
  ForEachRecordedSample(tr, 1, [&](const ClosedLoopSample& sample) {
    writer.OnSample(sample);
  });
  writer.Commit(FormatSummaryJson(s, r));
}

// ---- One line -------------------------------------------------------------

std::string FormatOneLineSummary(const Scenario& s, const RunMetrics& m, const RunIdentity& id) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %s/%s %s final_error_max=%.4g m k_mean=%.3g "
                "eta_mean=%.3g tau_mean=%.3g us failures=%d",
                s.name.c_str(),
                std::string(ToString(s.controller.design)).c_str(),
                s.controller.design == ControllerDesign::kExplicit
                    ? id.integrator.c_str()
                    : id.solver_name.c_str(),
                m.success ? "success" : "FAILED", m.final_error_max, m.k_mean,
                m.eta_mean, m.tau_mean_s * 1e6, m.failures);
  std::string out = line;
  if (m.non_finite_state) {
    char tail[128];
    std::snprintf(tail, sizeof tail, " (the state became non-finite after %d samples, t=%.6g s)",
                  m.steps, m.steps * s.T);
    out += tail;
  }
  return out;
}

std::string FormatOneLineSummary(const Scenario& s, const ExperimentResult& r) {
  return FormatOneLineSummary(s, r.metrics, {r.solver_name, r.solver_library, r.integrator});
}

}  // namespace herdbench
