#include "bench/results/replay_label.h"

#include <cstdio>
#include <cstdlib>

namespace herdbench::results {
namespace {
constexpr char kMark[] = " | residuals";
}  // namespace

std::string FormatReplayLabel(const std::string& library_version,
                              const std::vector<double>& residuals) {
  std::string out = library_version + kMark;
  char token[32];
  for (const double h : residuals) {
    std::snprintf(token, sizeof token, " %.3g", h);
    out += token;
  }
  return out;
}

bool ParseReplayResiduals(const std::string& label,
                          std::vector<double>* residuals) {
  residuals->clear();
  const auto mark = label.rfind(kMark);
  if (mark == std::string::npos) return false;
  const char* p = label.c_str() + mark + sizeof(kMark) - 1;
  while (*p == ' ') {
    char* end = nullptr;
    const double h = std::strtod(p + 1, &end);
    if (end == p + 1 || (*end != ' ' && *end != '\0')) {
      residuals->clear();
      return false;
    }
    residuals->push_back(h);
    p = end;
  }
  if (*p != '\0') {
    residuals->clear();
    return false;
  }
  return true;
}

}  // namespace herdbench::results
