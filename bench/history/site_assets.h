#pragma once

// The history page's own files (bench/history/site/: index.html, the
// script and the style sheet), embedded in the program when it is built
// (embed_site_assets.cmake), so `herdbench history` needs nothing from the
// source tree. Chart.js is not among them: it is copied from Debian's
// libjs-chart.js (history_site.h).

#include <cstddef>

namespace herdbench::history {

struct SiteAsset {
  const char* name;  ///< file name in the site folder
  const char* text;  ///< its contents
};

/// Every embedded file, by name.
extern const SiteAsset kSiteAssets[];
extern const std::size_t kSiteAssetCount;

}  // namespace herdbench::history
