// End-to-end tests of `herdbench plot` and `herdbench animate` (the real
// command, docs/plotting.md): a fresh paper run and a fresh Robotarium run
// drawn in every format, each file checked by its first bytes; bad input
// (an unknown extension, a missing run folder or file, --fps out of range,
// a malformed summary) exits 2 naming the flag or file and leaves no file;
// a missing ffmpeg is a clear error.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/process/child_process.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using ::herdbench::testing::CommandResult;

CommandResult RunCli(const std::vector<std::string>& args) {
  return testing::RunCommand(testing::CliPath(), args);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

/// Names in `dir`, hidden ones included, sorted.
std::vector<std::string> Listing(const std::string& dir) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The first bytes each format starts with.
bool HasMagic(const std::string& path, const std::string& format) {
  const std::string head = ReadFile(path).substr(0, 64);
  if (format == "png") return head.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
  if (format == "pdf") return head.rfind("%PDF-", 0) == 0;
  if (format == "svg") {
    return head.rfind("<?xml", 0) == 0 && Contains(ReadFile(path), "<svg");
  }
  if (format == "gif") return head.rfind("GIF89a", 0) == 0;
  if (format == "mp4") return head.size() >= 8 && head.substr(4, 4) == "ftyp";
  return false;
}

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("plot-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Simulates `scenario` for `seconds` into dir_/run; returns the folder.
  std::string Simulate(const std::string& scenario, double seconds) {
    const std::string run = dir_ + "/run";
    const CommandResult r =
        RunCli({"simulate", scenario, "--set",
                "duration=" + std::to_string(seconds), "--out", run});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return run;
  }
  /// Runs the command, expects exit 2, every needle in stderr, and no file
  /// at all in dir_/out.
  void ExpectBadInput(const std::vector<std::string>& args,
                      const std::vector<std::string>& needles) {
    const CommandResult r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    for (const std::string& needle : needles) {
      EXPECT_TRUE(Contains(r.err, needle)) << needle << " not in: " << r.err;
    }
    EXPECT_TRUE(Listing(dir_ + "/out").empty());
  }
  std::string dir_;
};

TEST_F(PlotCli, PaperRunInEveryFormat) {
  const std::string run = Simulate("paper/fig4-time-varying", 3);
  for (const std::string format : {"png", "pdf", "svg"}) {
    const std::string out = dir_ + "/out/run." + format;
    const CommandResult r = RunCli({"plot", run, "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "plot: " + out)) << r.out;
    EXPECT_TRUE(HasMagic(out, format)) << out;
  }
  // Nothing but the three figures: no staged file is left behind.
  EXPECT_EQ(Listing(dir_ + "/out"),
            (std::vector<std::string>{"run.pdf", "run.png", "run.svg"}));
}

TEST_F(PlotCli, RobotariumRunInEveryFormat) {
  const std::string run = Simulate("robotarium/fig5c", 4);
  // The summary tells the plot the arena and the robots.
  const auto scene =
      nlohmann::json::parse(ReadFile(run + "/summary.json"))["scene"];
  EXPECT_EQ(scene["arena"]["x_m"], nlohmann::json::array({-1.6, 1.6}));
  EXPECT_DOUBLE_EQ(scene["robot_radius_m"].get<double>(), 0.055);
  EXPECT_EQ(scene["evader_models"],
            nlohmann::json::array({"inverse", "inverse", "exponential"}));
  for (const std::string format : {"png", "pdf", "svg"}) {
    const std::string out = dir_ + "/out/robots." + format;
    const CommandResult r = RunCli({"plot", run, "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(HasMagic(out, format)) << out;
  }
  // The vector files hold the metre axes.
  EXPECT_TRUE(Contains(ReadFile(dir_ + "/out/robots.svg"), "x (m)"));
}

TEST_F(PlotCli, PaperAndRobotariumGifs) {
  for (const auto& [scenario, seconds] :
       std::vector<std::pair<std::string, double>>{{"paper/table1-inverse", 2},
                                                   {"robotarium/fig5a", 2}}) {
    const std::string run = Simulate(scenario, seconds);
    const std::string out = dir_ + "/out/film.gif";
    // 5 frames per second of 2 simulated seconds: frames at 0, 0.2, ..., 2 s.
    const CommandResult r =
        RunCli({"animate", run, "--out", out, "--fps", "5"});
    ASSERT_EQ(r.exit_code, 0) << scenario << ": " << r.err;
    EXPECT_TRUE(HasMagic(out, "gif")) << scenario;
    EXPECT_TRUE(Contains(ReadFile(out), "NETSCAPE2.0"));  // it loops
    // stderr is not a terminal: a few plain progress lines, the last 100 %.
    // The paper run ends at 2 s; the Robotarium's 61 samples of 0.033 s end
    // after 2 s, and a last frame shows that final state.
    const std::string frames = scenario == "paper/table1-inverse" ? "11" : "12";
    EXPECT_TRUE(Contains(r.err, "animate: frame 1/" + frames)) << r.err;
    EXPECT_TRUE(
        Contains(r.err, "animate: frame " + frames + "/" + frames + " (100 %)"))
        << r.err;
    EXPECT_FALSE(Contains(r.err, "\r"));
    EXPECT_EQ(Listing(dir_ + "/out"), std::vector<std::string>{"film.gif"});
  }
}

TEST_F(PlotCli, SpeedTakesFramesByTime) {
  const std::string run = Simulate("paper/table1-inverse", 4);
  // 4 simulated seconds at 2 per second and 5 frames per second: one frame
  // every 0.4 s, 11 in all, whatever the sample time.
  const CommandResult r = RunCli(
      {"animate", run, "--out", dir_ + "/f.gif", "--fps", "5", "--speed", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "frame 11/11 (100 %)")) << r.err;
}

TEST_F(PlotCli, Mp4WhenFfmpegIsInstalled) {
  if (process::FindOnPath("ffmpeg").empty()) {
    GTEST_SKIP() << "ffmpeg is not installed (Debian: apt-get install ffmpeg)";
  }
  const std::string run = Simulate("robotarium/fig5b", 2);
  const std::string out = dir_ + "/out/film.mp4";
  const CommandResult r = RunCli({"animate", run, "--out", out, "--fps", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(HasMagic(out, "mp4"));
  EXPECT_EQ(Listing(dir_ + "/out"), std::vector<std::string>{"film.mp4"});
}

TEST_F(PlotCli, MissingFfmpegSaysToInstallIt) {
  const std::string run = Simulate("paper/table1-inverse", 1);
  ::setenv("HERDBENCH_FFMPEG", (dir_ + "/no-ffmpeg").c_str(), 1);
  const CommandResult r =
      RunCli({"animate", run, "--out", dir_ + "/out/film.mp4"});
  ::unsetenv("HERDBENCH_FFMPEG");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(Contains(r.err, "ffmpeg")) << r.err;
  EXPECT_TRUE(Contains(r.err, "install")) << r.err;
  EXPECT_TRUE(Listing(dir_ + "/out").empty());
}

TEST_F(PlotCli, UnknownExtensionNamesTheFlagAndTheFormats) {
  const std::string run = Simulate("paper/table1-inverse", 1);
  ExpectBadInput({"plot", run, "--out", dir_ + "/out/run.jpg"},
                 {"--out", "run.jpg", ".png, .pdf or .svg"});
  ExpectBadInput({"plot", run, "--out", dir_ + "/out/run"},
                 {"--out", ".png, .pdf or .svg"});
  ExpectBadInput({"animate", run, "--out", dir_ + "/out/film.avi"},
                 {"--out", "film.avi", ".gif or .mp4"});
}

TEST_F(PlotCli, MissingRunFolderOrFileIsNamed) {
  ExpectBadInput({"plot", dir_ + "/nowhere", "--out", dir_ + "/out/a.png"},
                 {"nowhere", "expected a run folder"});
  const std::string run = Simulate("paper/table1-inverse", 1);
  fs::remove(run + "/trajectory.csv");
  ExpectBadInput({"plot", run, "--out", dir_ + "/out/a.png"},
                 {"trajectory.csv"});
  ExpectBadInput({"animate", run, "--out", dir_ + "/out/a.gif"},
                 {"trajectory.csv"});
}

TEST_F(PlotCli, FpsAndSpeedOutOfRangeAreRefused) {
  const std::string run = Simulate("paper/table1-inverse", 1);
  ExpectBadInput({"animate", run, "--out", dir_ + "/out/a.gif", "--fps", "0"},
                 {"--fps", "got 0"});
  ExpectBadInput({"animate", run, "--out", dir_ + "/out/a.gif", "--fps", "60"},
                 {"--fps", "[1, 50]"});
  ExpectBadInput({"animate", run, "--out", dir_ + "/out/a.gif", "--speed", "0"},
                 {"--speed"});
  ExpectBadInput(
      {"animate", run, "--out", dir_ + "/out/a.gif", "--fps", "many"},
      {"--fps"});
}

TEST_F(PlotCli, MalformedSummaryKeepsThePreviousFigure) {
  const std::string run = Simulate("paper/table1-inverse", 1);
  fs::create_directories(dir_ + "/figs");
  const std::string out = dir_ + "/figs/run.png";
  std::ofstream(out) << "previous";
  std::ofstream(run + "/summary.json") << "{\"m\": 5";
  const CommandResult r = RunCli({"plot", run, "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "summary.json")) << r.err;
  EXPECT_EQ(ReadFile(out), "previous");
  EXPECT_EQ(Listing(dir_ + "/figs"), std::vector<std::string>{"run.png"});
}

}  // namespace
}  // namespace herdbench
