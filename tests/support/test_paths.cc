#include "tests/support/test_paths.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#ifndef HERDBENCH_SOURCE_DIR
#error "HERDBENCH_SOURCE_DIR must be defined by the build"
#endif

namespace herdbench::testing {

std::string SourcePath(const std::string& relative) {
  return std::string(HERDBENCH_SOURCE_DIR) + "/" + relative;
}

std::string CliPath() {
#ifdef HERDBENCH_CLI_PATH
  return HERDBENCH_CLI_PATH;
#else
  return "herdbench";
#endif
}

std::string BenchBinaryPath() {
#ifdef HERDBENCH_BENCH_PATH
  return HERDBENCH_BENCH_PATH;
#else
  return "herdbench-bench";
#endif
}

bool SuiteBuiltIn() {
#ifdef HERDBENCH_BENCH_PATH
  return true;
#else
  return false;
#endif
}

std::string MakeTempDir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("herdbench-test-" + tag + "-" +
                        std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace herdbench::testing
