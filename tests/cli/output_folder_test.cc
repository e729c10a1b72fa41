// The output folder of `herdbench simulate` and `herdbench montecarlo`
// (issue "Hardening, second round"): a mount point, a read-only mount, a
// symbolic link, an empty or impossible path, a killed run and two runs
// committing into one folder. Mounts are made in a private mount namespace
// of a child (`unshare -m`); the race is made deterministic with the
// commit hooks HERDBENCH_TEST_COMMIT_READY / HERDBENCH_TEST_COMMIT_PAUSE.
// Every command runs under a generous hang and memory guard.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using testing::BoundedResult;

/// The command under test: the built one, or HERDBENCH_OUTPUT_TEST_CLI
/// (to run these tests against another build, e.g. an older one).
std::string Cli() {
  const char* other = std::getenv("HERDBENCH_OUTPUT_TEST_CLI");
  return other != nullptr && *other != '\0' ? other : testing::CliPath();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

BoundedResult Herdbench(const std::vector<std::string>& args,
                        const std::vector<std::string>& env = {},
                        const std::string& cwd = "", double seconds = 180) {
  return testing::RunCommandBounded(Cli(), args, seconds, 2048, env, cwd);
}

/// `herdbench ARGS` with `host` bind-mounted on `mount` (optionally
/// read-only) in a private mount namespace: the mount is gone afterwards,
/// what was written through it stays in `host`.
BoundedResult HerdbenchOnMount(const std::string& host,
                               const std::string& mount, bool read_only,
                               const std::vector<std::string>& args) {
  std::vector<std::string> all = {
      "-m",
      "sh",
      "-c",
      std::string("mount --bind \"$1\" \"$2\" || exit 99; ") +
          (read_only ? "mount -o remount,bind,ro \"$2\" || exit 99; " : "") +
          "shift 2; exec \"$@\"",
      "sh",
      host,
      mount,
      Cli()};
  all.insert(all.end(), args.begin(), args.end());
  return testing::RunCommandBounded("/usr/bin/unshare", all, 180, 2048);
}

/// Why mounting in a private namespace is impossible here, or "".
std::string MountUnavailable(const std::string& scratch) {
  fs::create_directories(scratch + "/probe-host");
  fs::create_directories(scratch + "/probe-mount");
  const BoundedResult r = testing::RunCommandBounded(
      "/usr/bin/unshare",
      {"-m", "sh", "-c", "mount --bind \"$1\" \"$2\"", "sh",
       scratch + "/probe-host", scratch + "/probe-mount"},
      60, 512);
  fs::remove_all(scratch + "/probe-host");
  fs::remove_all(scratch + "/probe-mount");
  return r.exit_code == 0 ? "" : "cannot bind-mount here: " + r.output;
}

/// Steps in summary.json and the sample rows of trajectory.csv agree:
/// the two files are one run's pair. Returns the steps.
int PairSteps(const std::string& dir) {
  const auto summary = nlohmann::json::parse(ReadFile(dir + "/summary.json"));
  std::ifstream csv(dir + "/trajectory.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  const int steps = summary["steps"].get<int>();
  EXPECT_EQ(rows, steps + 2) << "a mixed pair in " << dir;
  return steps;
}

std::vector<std::string> Temporaries(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos ||
        name.find(".old.") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

std::vector<std::string> Simulate(const std::string& duration,
                                  const std::string& out) {
  return {"simulate", "paper/table1-inverse",
          "--set",    "duration=" + duration,
          "--out",    out};
}

/// Starts the command in the background with extra environment entries.
pid_t Start(const std::vector<std::string>& args,
            const std::vector<std::string>& env = {}) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    const std::string cli = Cli();
    std::vector<char*> argv = {const_cast<char*>(cli.c_str())};
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// The wait status of `pid`; kills it after `seconds`.
int Finish(pid_t pid, double seconds = 180) {
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start >
        std::chrono::duration<double>(seconds)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

/// Waits (at most a generous minute) until `path` exists.
bool AppearsWithin(const std::string& path, int seconds = 60) {
  for (int i = 0; i < seconds * 50 && !fs::exists(path); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return fs::exists(path);
}

class OutputFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("outdir-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  void ExpectExit2(const BoundedResult& r,
                   const std::vector<std::string>& needles) {
    EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out;
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : needles) {
      EXPECT_NE(r.output.find(needle), std::string::npos)
          << needle << " in: " << r.output;
    }
  }
  void SkipWithoutMounts() {
    const std::string why = MountUnavailable(dir_);
    if (!why.empty()) GTEST_SKIP() << why;
  }
  std::string dir_;
};

// ---- Mount points (item 2) -------------------------------------------------

TEST_F(OutputFolder, SimulateIntoAnEmptyMountPoint) {
  SkipWithoutMounts();
  const std::string host = dir_ + "/host", mount = dir_ + "/v";
  fs::create_directories(host);
  fs::create_directories(mount);
  const BoundedResult r =
      HerdbenchOnMount(host, mount, false, Simulate("0.2", mount));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(PairSteps(host), 20);
  EXPECT_TRUE(Temporaries(host).empty());
  EXPECT_TRUE(Temporaries(dir_).empty());
  EXPECT_TRUE(fs::is_empty(mount));  // nothing went under the mount
}

TEST_F(OutputFolder, SimulateReplacesAnEarlierRunOnAMountPoint) {
  SkipWithoutMounts();
  const std::string host = dir_ + "/host", mount = dir_ + "/v";
  fs::create_directories(mount);
  ASSERT_EQ(Herdbench(Simulate("0.1", host)).exit_code, 0);
  const BoundedResult again =
      HerdbenchOnMount(host, mount, false, Simulate("0.2", mount));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(PairSteps(host), 20);
  // With other files there too (it used to fail across devices).
  std::ofstream(host + "/notes.txt") << "mine";
  const BoundedResult third =
      HerdbenchOnMount(host, mount, false, Simulate("0.3", mount));
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_EQ(PairSteps(host), 30);
  EXPECT_EQ(ReadFile(host + "/notes.txt"), "mine");
  EXPECT_TRUE(Temporaries(host).empty());
  EXPECT_TRUE(Temporaries(dir_).empty());
}

TEST_F(OutputFolder, ReadOnlyMountIsRefusedBeforeTheRun) {
  SkipWithoutMounts();
  const std::string host = dir_ + "/host", mount = dir_ + "/v";
  fs::create_directories(host);
  fs::create_directories(mount);
  const BoundedResult r =
      HerdbenchOnMount(host, mount, true, Simulate("0.2", mount));
  ExpectExit2(r, {"output folder", "Read-only file system"});
  EXPECT_TRUE(fs::is_empty(host));
  EXPECT_TRUE(Temporaries(dir_).empty());
  const BoundedResult mc = HerdbenchOnMount(
      host, mount, true,
      {"montecarlo", "paper/table1-inverse", "--runs", "1", "--seed", "1",
       "--jobs", "1", "--set", "duration=0.1", "--out", mount});
  ExpectExit2(mc, {"Read-only file system"});
  EXPECT_TRUE(fs::is_empty(host));
}

TEST_F(OutputFolder, MonteCarloIntoAMountPoint) {
  SkipWithoutMounts();
  const std::string host = dir_ + "/host", mount = dir_ + "/v";
  fs::create_directories(host);
  fs::create_directories(mount);
  std::ofstream(host + "/notes.txt") << "mine";
  const BoundedResult r = HerdbenchOnMount(
      host, mount, false,
      {"montecarlo", "paper/table1-inverse", "--runs", "2", "--seed", "1",
       "--jobs", "1", "--set", "duration=0.1", "--out", mount});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(host + "/montecarlo.json"))["runs"],
            2);
  EXPECT_EQ(ReadFile(host + "/notes.txt"), "mine");
  EXPECT_TRUE(Temporaries(host).empty());
}

// ---- Symbolic links (item 3) ---------------------------------------------

TEST_F(OutputFolder, SymlinkToAnEmptyFolderIsFollowed) {
  fs::create_directories(dir_ + "/target");
  fs::create_directory_symlink("target", dir_ + "/link");
  const BoundedResult r = Herdbench(Simulate("0.2", dir_ + "/link"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/link"));
  EXPECT_EQ(PairSteps(dir_ + "/target"), 20);
  EXPECT_TRUE(Temporaries(dir_).empty());
}

TEST_F(OutputFolder, SymlinkToAnEarlierRunGetsTheNewRun) {
  ASSERT_EQ(Herdbench(Simulate("0.1", dir_ + "/runs/a")).exit_code, 0);
  fs::create_directory_symlink("runs/a", dir_ + "/latest");
  const BoundedResult r = Herdbench(Simulate("0.3", dir_ + "/latest"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/latest"));
  EXPECT_EQ(fs::read_symlink(dir_ + "/latest"), fs::path("runs/a"));
  EXPECT_EQ(PairSteps(dir_ + "/runs/a"), 30);
  EXPECT_TRUE(Temporaries(dir_).empty());
  EXPECT_TRUE(Temporaries(dir_ + "/runs").empty());
}

TEST_F(OutputFolder, SymlinkToAMissingFolderCreatesTheTarget) {
  fs::create_directory_symlink("made/here", dir_ + "/link");
  const BoundedResult r = Herdbench(Simulate("0.1", dir_ + "/link"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/link"));
  EXPECT_EQ(PairSteps(dir_ + "/made/here"), 10);
}

TEST_F(OutputFolder, MonteCarloFollowsASymlink) {
  fs::create_directories(dir_ + "/target");
  fs::create_directory_symlink("target", dir_ + "/link");
  const BoundedResult r = Herdbench(
      {"montecarlo", "paper/table1-inverse", "--runs", "1", "--seed", "1",
       "--jobs", "1", "--set", "duration=0.1", "--out", dir_ + "/link"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/link"));
  EXPECT_TRUE(fs::exists(dir_ + "/target/montecarlo.json"));
}

// ---- Two runs and signals during the commit (item 5) ----------------------

TEST_F(OutputFolder, SecondRunCommitsAfterThePausedFirstWithoutMixing) {
  const std::string out = dir_ + "/out";
  ASSERT_EQ(Herdbench(Simulate("0.1", out)).exit_code, 0);
  std::ofstream(out + "/notes.txt") << "mine";
  const std::string pause = dir_ + "/pause-a", ready = dir_ + "/ready-b";
  const pid_t a =
      Start(Simulate("0.2", out), {"HERDBENCH_TEST_COMMIT_PAUSE=" + pause});
  ASSERT_TRUE(AppearsWithin(pause)) << "run A never reached its commit";
  EXPECT_EQ(PairSteps(out), 10);  // A holds the commit, nothing published
  const pid_t b =
      Start(Simulate("0.3", out), {"HERDBENCH_TEST_COMMIT_READY=" + ready});
  ASSERT_TRUE(AppearsWithin(ready)) << "run B never reached its commit";
  EXPECT_EQ(PairSteps(out), 10);
  fs::remove(pause);  // A goes on: it publishes, then B does
  const int status_a = Finish(a), status_b = Finish(b);
  EXPECT_TRUE(WIFEXITED(status_a) && WEXITSTATUS(status_a) == 0) << status_a;
  EXPECT_TRUE(WIFEXITED(status_b) && WEXITSTATUS(status_b) == 0) << status_b;
  EXPECT_EQ(PairSteps(out), 30);
  EXPECT_EQ(ReadFile(out + "/notes.txt"), "mine");
  EXPECT_TRUE(Temporaries(out).empty());
  EXPECT_TRUE(Temporaries(dir_).empty());
}

TEST_F(OutputFolder, TwoRunsIntoAFreshFolderBothSucceed) {
  const std::string out = dir_ + "/fresh";
  const std::string pause = dir_ + "/pause-a", ready = dir_ + "/ready-b";
  const pid_t a =
      Start(Simulate("0.2", out), {"HERDBENCH_TEST_COMMIT_PAUSE=" + pause});
  ASSERT_TRUE(AppearsWithin(pause));
  const pid_t b =
      Start(Simulate("0.3", out), {"HERDBENCH_TEST_COMMIT_READY=" + ready});
  ASSERT_TRUE(AppearsWithin(ready));
  EXPECT_FALSE(fs::exists(out));
  fs::remove(pause);
  const int status_a = Finish(a), status_b = Finish(b);
  EXPECT_TRUE(WIFEXITED(status_a) && WEXITSTATUS(status_a) == 0) << status_a;
  EXPECT_TRUE(WIFEXITED(status_b) && WEXITSTATUS(status_b) == 0) << status_b;
  EXPECT_EQ(PairSteps(out), 30);
  EXPECT_TRUE(Temporaries(dir_).empty());
}

TEST_F(OutputFolder, InterruptDuringTheCommitKeepsTheOlderPair) {
  for (const bool other_files : {false, true}) {
    SCOPED_TRACE(other_files ? "with other files" : "only the pair");
    const std::string out = dir_ + (other_files ? "/other" : "/pair");
    ASSERT_EQ(Herdbench(Simulate("0.1", out)).exit_code, 0);
    if (other_files) std::ofstream(out + "/notes.txt") << "mine";
    const std::string summary = ReadFile(out + "/summary.json");
    const std::string pause = dir_ + "/pause";
    const pid_t a =
        Start(Simulate("0.2", out), {"HERDBENCH_TEST_COMMIT_PAUSE=" + pause});
    ASSERT_TRUE(AppearsWithin(pause));
    ::kill(a, SIGINT);
    const int status = Finish(a);
    EXPECT_TRUE(WIFSIGNALED(status)) << status;
    fs::remove(pause);
    EXPECT_EQ(ReadFile(out + "/summary.json"), summary);
    EXPECT_EQ(PairSteps(out), 10);
    EXPECT_TRUE(Temporaries(out).empty());
    EXPECT_TRUE(Temporaries(dir_).empty());
    // The lock died with the process: the next run commits.
    ASSERT_EQ(Herdbench(Simulate("0.3", out)).exit_code, 0);
    EXPECT_EQ(PairSteps(out), 30);
  }
}

// ---- Empty and impossible paths, killed runs (item 11) --------------------

TEST_F(OutputFolder, EmptyOutIsRefused) {
  ExpectExit2(Herdbench(Simulate("0.1", ""), {}, dir_), {"--out"});
  ExpectExit2(
      Herdbench({"montecarlo", "paper/table1-inverse", "--runs", "1", "--seed",
                 "1", "--jobs", "1", "--set", "duration=0.1", "--out", ""},
                {}, dir_),
      {"--out"});
  if (testing::SuiteBuiltIn()) {
    ExpectExit2(Herdbench({"run", "--quick", "--no-report", "--filter", "none",
                           "--out", ""},
                          {}, dir_),
                {"--out"});
    ExpectExit2(Herdbench({"baseline", "--out", ""}, {}, dir_),
                {"--out", "empty"});
  }
  // Refused before any input is read or any measuring starts.
  ExpectExit2(Herdbench({"compare", "a.json", "b.json", "--out", ""}, {}, dir_),
              {"--out", "empty"});
  for (const char* flag : {"--out", "--figures-dir", "--trajectories"}) {
    ExpectExit2(Herdbench({"report", "r.json", flag, ""}, {}, dir_),
                {flag, "empty"});
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(OutputFolder, ProcPathSaysWhatIsWrong) {
  const BoundedResult r = Herdbench(Simulate("0.1", "/proc/self/x"));
  ExpectExit2(r, {"output folder '/proc/self/x'", "cannot create"});
  EXPECT_EQ(r.output.find("MB are free"), std::string::npos) << r.output;
  const BoundedResult mc = Herdbench(
      {"montecarlo", "paper/table1-inverse", "--runs", "1", "--seed", "1",
       "--jobs", "1", "--set", "duration=0.1", "--out", "/proc/self/x"});
  ExpectExit2(mc, {"/proc/self/x", "cannot create"});
}

TEST_F(OutputFolder, KilledRunIntoANewFolderIsCleanedByTheNext) {
  const std::string out = dir_ + "/new";
  const pid_t a = Start({"simulate", "paper/table1-inverse", "--set",
                         "duration=100000", "--set", "T=0.1", "--out", out});
  const std::string temp = dir_ + "/.new.tmp." + std::to_string(a);
  ASSERT_TRUE(AppearsWithin(temp + "/trajectory.csv")) << "never started";
  ::kill(a, SIGKILL);
  Finish(a);
  ASSERT_TRUE(fs::exists(temp));
  ASSERT_FALSE(fs::exists(out));
  const BoundedResult r = Herdbench(Simulate("0.1", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(PairSteps(out), 10);
}

TEST_F(OutputFolder, KilledCommitIntoAFolderWithOtherFilesIsCleaned) {
  const std::string out = dir_ + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/notes.txt") << "mine";
  const std::string pause = dir_ + "/pause";
  const pid_t a =
      Start(Simulate("0.2", out), {"HERDBENCH_TEST_COMMIT_PAUSE=" + pause});
  ASSERT_TRUE(AppearsWithin(pause));
  ::kill(a, SIGKILL);
  Finish(a);
  fs::remove(pause);
  ASSERT_EQ(Herdbench(Simulate("0.1", out)).exit_code, 0);
  EXPECT_EQ(PairSteps(out), 10);
  // Only the notes, the pair and the one run the pair stands for are left.
  int hidden = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    hidden += e.path().filename().string()[0] == '.' ? 1 : 0;
  }
  EXPECT_LE(hidden, 2);
  EXPECT_TRUE(Temporaries(out).empty());
}

TEST_F(OutputFolder, MonteCarloFileThatIsAFolderIsRefusedBeforeTheRuns) {
  fs::create_directories(dir_ + "/mc/montecarlo.json");
  ExpectExit2(Herdbench({"montecarlo", "paper/table1-inverse", "--runs", "1",
                         "--seed", "1", "--jobs", "1", "--out", dir_ + "/mc"}),
              {"montecarlo.json", "folder"});
}

TEST_F(OutputFolder, MonteCarloRemovesStaleTemporariesOfDeadProcesses) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  fs::create_directories(dir_ + "/mc");
  const std::string stale =
      dir_ + "/mc/.montecarlo.json.tmp." + std::to_string(dead);
  std::ofstream(stale) << "{";
  ASSERT_EQ(Herdbench({"montecarlo", "paper/table1-inverse", "--runs", "1",
                       "--seed", "1", "--jobs", "1", "--set", "duration=0.1",
                       "--out", dir_ + "/mc"})
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(dir_ + "/mc/montecarlo.json"));
}

}  // namespace
}  // namespace herdbench
