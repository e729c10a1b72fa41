#pragma once

// The Monte Carlo success rate against the perturbation radius: the
// montecarlo/.../perturb:<r> rows and, at the family's own radius, the rows
// of the same methods (the explicit design's euler, implicit warm-start).

#include <string>
#include <vector>

#include "bench/report/report_data.h"

namespace herdbench::report {

struct SweepPoint {
  std::string scenario;  ///< file stem, e.g. table1-inverse
  std::string method;    ///< "euler (explicit)" or "<solver>"
  double radius = 0.0;   ///< m
  double runs = 0, successes = 0;
  double rate = 0, ci_low = 0, ci_high = 1;
  double stayed_rate = 0;  ///< NaN for a file without it
};

/// Points in order: scenario, method (as the suite registered them),
/// radius ascending. Empty when the file has no .../perturb:<r> row.
std::vector<SweepPoint> MonteCarloSweep(const ResultsIndex& index);

/// "scenario,method,radius,runs,successes,rate,ci_low,ci_high,stayed_rate".
std::string FormatMonteCarloSweepCsv(const std::vector<SweepPoint>& points);

/// The section's table (and figure link when figures are drawn); "" when
/// there are no points.
std::string MonteCarloSweepTable(const ResultsIndex& index,
                                 const std::string& figures_dir);

}  // namespace herdbench::report
