#include "apps/progress_line.h"

#include <cmath>
#include <cstdio>

namespace herdbench::cli {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const long long s = std::llround(seconds);
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%llds", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  }
  return text;
}

std::string ProgressStamp(int done, int total, double elapsed_s,
                          double fraction_done) {
  // Under a second of history extrapolates noise.
  const double remaining =
      fraction_done > 0 && fraction_done <= 1 && elapsed_s >= 1
          ? elapsed_s * (1 - fraction_done) / fraction_done
          : -1;
  char text[96];
  if (total > 0) {
    std::snprintf(text, sizeof text, "[%4d/%d %6.0fs, ETA %s]", done, total,
                  elapsed_s, FormatDuration(remaining).c_str());
  } else {
    std::snprintf(text, sizeof text, "[%4d %6.0fs]", done, elapsed_s);
  }
  return text;
}

}  // namespace herdbench::cli
