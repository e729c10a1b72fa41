#pragma once

// `herdbench history RESULTS_DIR --out DIR`: the results history of every
// machine folder of RESULTS_DIR as a static site in DIR (docs/history.md).
//
// DIR holds index.html (the page), history.js and history.css (its script
// and style, site_assets.h), history-data.js (the data, history_data.h),
// chart.min.js (Chart.js, copied from Debian's libjs-chart.js) and the
// marker site_folder.h names. Nothing is loaded from the network: the
// folder can be opened from disk or served as it is.

#include <stdexcept>
#include <string>

namespace herdbench::history {

/// A file the site needs from the system is missing (Chart.js).
class SiteToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The Chart.js file to copy: $HERDBENCH_CHARTJS when set, else Debian's
/// /usr/share/javascript/chart.js/chart.min.js. Throws SiteToolError
/// naming the paths tried when it is not a readable file.
std::string FindChartJs();

struct SiteOptions {
  std::string results_dir;
  std::string out_dir;
  std::string chartjs;  ///< "" = FindChartJs()
};

struct SiteSummary {
  int machines = 0;
  int files = 0;
  std::string index;  ///< DIR/index.html, absolute
};

/// Builds the site (site_folder.h: staged beside DIR, swapped in at the
/// end). Throws SiteToolError (Chart.js missing, checked first),
/// OutputError (DIR unusable, a write failed) and results::ResultsError (no
/// results folder or files, a file unreadable or not a results file; the
/// message names it); DIR is then unchanged.
SiteSummary WriteHistorySite(const SiteOptions& options);

}  // namespace herdbench::history
