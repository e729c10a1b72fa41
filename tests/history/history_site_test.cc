// Writing the site: every file the page loads is there, an earlier site is
// replaced as a whole, and bad input or a folder of other files leaves the
// output folder as it was. Then `herdbench history` itself: exit codes and
// messages.
#include "bench/history/history_site.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/history/site_folder.h"
#include "bench/results/benchmark_results.h"
#include "tests/support/test_paths.h"
#include <herdbench/sim/output/output_error.h>

namespace herdbench::history {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string Fixture(const std::string& name) {
  return testing::SourcePath("tests/history/data/" + name);
}

/// The entries of `dir` (names), sorted.
std::vector<std::string> List(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class HistorySite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("history-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    chartjs_ = (fs::path(dir_) / "chart-stand-in.js").string();
    WriteFile(chartjs_, "window.Chart = function () {};\n");
    fs::create_directories(fs::path(dir_) / "out");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  SiteOptions Options(const std::string& results, const std::string& site) {
    SiteOptions o;
    o.results_dir = results;
    o.out_dir = (fs::path(dir_) / "out" / site).string();
    o.chartjs = chartjs_;
    return o;
  }
  fs::path Out(const std::string& site) const {
    return fs::path(dir_) / "out" / site;
  }

  std::string dir_, chartjs_;
};

TEST_F(HistorySite, EveryFileThePageLoads) {
  const SiteSummary summary =
      WriteHistorySite(Options(Fixture("results"), "site"));
  EXPECT_EQ(summary.machines, 2);
  EXPECT_EQ(summary.files, 5);
  EXPECT_EQ(fs::path(summary.index), Out("site") / "index.html");
  const std::string index = ReadFile(Out("site") / "index.html");
  int references = 0;
  for (const std::string attribute : {"src=\"", "href=\""}) {
    for (std::size_t at = index.find(attribute); at != std::string::npos;
         at = index.find(attribute, at + 1)) {
      const std::size_t start = at + attribute.size();
      const std::string file =
          index.substr(start, index.find('"', start) - start);
      EXPECT_EQ(file.find(':'), std::string::npos)
          << "not a local file: " << file;
      EXPECT_TRUE(fs::is_regular_file(Out("site") / file)) << file;
      ++references;
    }
  }
  EXPECT_EQ(references, 5);  // the style sheet and four scripts
  EXPECT_EQ(ReadFile(Out("site") / "chart.min.js"), ReadFile(chartjs_));
  EXPECT_TRUE(fs::exists(Out("site") / kSiteMarker));
  const std::string data = ReadFile(Out("site") / "history-data.js");
  EXPECT_NE(data.find("\"machine\":\"m1\""), std::string::npos);
  EXPECT_NE(data.find("\"commit\":\"c4\""), std::string::npos);
  // Only the site in the output's parent: no staging folder left.
  EXPECT_EQ(List(Out("")), (std::vector<std::string>{"site"}));
}

TEST_F(HistorySite, AnEarlierSiteIsReplacedAsAWhole) {
  WriteHistorySite(Options(Fixture("results"), "site"));
  WriteFile(Out("site") / "left-over.txt", "from before");
  WriteHistorySite(Options(Fixture("results"), "site/"));
  EXPECT_FALSE(fs::exists(Out("site") / "left-over.txt"));
  EXPECT_TRUE(fs::exists(Out("site") / "index.html"));
  EXPECT_EQ(List(Out("")), (std::vector<std::string>{"site"}));
}

TEST_F(HistorySite, AnEmptyFolderIsUsed) {
  fs::create_directories(Out("empty"));
  WriteHistorySite(Options(Fixture("results"), "empty"));
  EXPECT_TRUE(fs::exists(Out("empty") / "index.html"));
}

TEST_F(HistorySite, AFolderOfOtherFilesIsRefusedAndKept) {
  fs::create_directories(Out("mine"));
  WriteFile(Out("mine") / "keep.txt", "mine");
  EXPECT_THROW(WriteHistorySite(Options(Fixture("results"), "mine")),
               OutputError);
  EXPECT_EQ(List(Out("mine")), (std::vector<std::string>{"keep.txt"}));
  WriteFile(Out("a-file"), "x");
  EXPECT_THROW(WriteHistorySite(Options(Fixture("results"), "a-file")),
               OutputError);
  EXPECT_THROW(WriteHistorySite(Options(Fixture("results"), "")), OutputError);
}

TEST_F(HistorySite, BadInputLeavesTheEarlierSiteAsItWas) {
  WriteHistorySite(Options(Fixture("results"), "site"));
  const std::string before = ReadFile(Out("site") / "history-data.js");
  for (const char* input : {"bad", "nodate", "empty", "no-such-folder"}) {
    EXPECT_THROW(WriteHistorySite(Options(Fixture(input), "site")),
                 results::ResultsError)
        << input;
  }
  EXPECT_EQ(ReadFile(Out("site") / "history-data.js"), before);
  EXPECT_EQ(List(Out("")), (std::vector<std::string>{"site"}));
}

TEST_F(HistorySite, ChartJsMissing) {
  SiteOptions o = Options(Fixture("results"), "site");
  o.chartjs = (fs::path(dir_) / "no-chart.js").string();
  EXPECT_THROW(WriteHistorySite(o), SiteToolError);
  EXPECT_FALSE(fs::exists(Out("site")));
  ::setenv("HERDBENCH_CHARTJS", o.chartjs.c_str(), 1);
  try {
    FindChartJs();
    ADD_FAILURE() << "no error";
  } catch (const SiteToolError& e) {
    EXPECT_NE(std::string(e.what()).find("libjs-chart.js"), std::string::npos);
  }
  ::setenv("HERDBENCH_CHARTJS", chartjs_.c_str(), 1);
  EXPECT_EQ(FindChartJs(), chartjs_);
  ::unsetenv("HERDBENCH_CHARTJS");
}

// ---- The command ------------------------------------------------------------

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CliRun Herdbench(const std::string& env, const std::string& args) {
  const std::string command =
      env + " " + testing::CliPath() + " history " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    r.output.append(buffer, got);
  }
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST_F(HistorySite, CommandExitCodes) {
  const std::string env = "HERDBENCH_CHARTJS='" + chartjs_ + "'";
  const std::string site = "'" + Out("site").string() + "'";
  CliRun r = Herdbench(env, "'" + Fixture("results") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("5 results files of 2 machines"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(Out("site") / "index.html"));

  r = Herdbench(env, "'" + Fixture("bad") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
  r = Herdbench(env, "'" + Fixture("nodate") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("x.json: field 'context.date'"), std::string::npos)
      << r.output;
  r = Herdbench(env, "'" + Fixture("no-such-folder") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no-such-folder: not found"), std::string::npos)
      << r.output;
  r = Herdbench(env, "'" + Fixture("empty") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no results files"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(Out("site") / "index.html"));  // still the first site

  r = Herdbench(env, "'" + Fixture("results") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
  r = Herdbench(env, "'" + Fixture("results") + "' --out ''");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = Herdbench("HERDBENCH_CHARTJS=/nonexistent/chart.min.js",
                "'" + Fixture("results") + "' --out " + site);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("libjs-chart.js"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace herdbench::history
