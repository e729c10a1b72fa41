#include "bench/results/replay_label.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace herdbench::results {
namespace {
constexpr char kMark[] = " | unconverged";
}  // namespace

std::string FormatReplayLabel(const std::string& library_version,
                              const std::vector<double>& residuals,
                              double tolerance) {
  std::string out = library_version + kMark;
  char token[48];
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    if (residuals[i] <= tolerance) continue;  // NaN is listed
    std::snprintf(token, sizeof token, " %zu:%.3g", i, residuals[i]);
    out += token;
  }
  return out;
}

bool ParseReplayUnconverged(const std::string& label,
                            std::vector<std::pair<int, double>>* unconverged) {
  unconverged->clear();
  const auto mark = label.rfind(kMark);
  if (mark == std::string::npos) return false;
  const char* p = label.c_str() + mark + sizeof(kMark) - 1;
  while (*p == ' ') {
    char* end = nullptr;
    errno = 0;
    const long sample = std::strtol(p + 1, &end, 10);
    if (end == p + 1 || *end != ':' || errno != 0 || sample < 0 ||
        sample > 1000000000L) {
      unconverged->clear();
      return false;
    }
    const char* value = end + 1;
    const double h = std::strtod(value, &end);
    if (end == value || (*end != ' ' && *end != '\0')) {
      unconverged->clear();
      return false;
    }
    unconverged->emplace_back(static_cast<int>(sample), h);
    p = end;
  }
  if (*p != '\0') {
    unconverged->clear();
    return false;
  }
  return true;
}

}  // namespace herdbench::results
