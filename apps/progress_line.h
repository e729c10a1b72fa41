#pragma once

// The stamp that starts every progress line of the long commands (`run`,
// `montecarlo`, `testset`): where the work is, how long it has taken and how
// long it should still take.

#include <string>

namespace herdbench::cli {

/// "45s", "5m10s", "2h05m" (whole seconds, rounded); "--" when `seconds` is
/// negative or not finite.
std::string FormatDuration(double seconds);

/// "[  12/420    34s, ETA 5m10s]": item `done` of `total` (total <= 0: the
/// count alone), the elapsed wall time and the expected remaining time
/// elapsed x (1 - f) / f for `fraction_done` f of the work done, in (0, 1]:
/// by count when the items cost alike, by expected cost when the command
/// knows the costs. "ETA --" while f is 0 or less than a second has passed
/// (nothing to extrapolate from yet).
std::string ProgressStamp(int done, int total, double elapsed_s,
                          double fraction_done);

}  // namespace herdbench::cli
