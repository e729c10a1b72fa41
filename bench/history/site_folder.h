#pragma once

// The site's output folder DIR, replaced as a whole: the site is built in
// a staging folder beside DIR (`.<name>.tmp.<pid>`, sim/output/staged_write.h)
// and swapped in at the end, so DIR shows the earlier site or the new one,
// never a mix, and an error before the swap leaves DIR as it was.
//
// DIR must be absent, an empty folder, or a folder this command wrote (it
// holds kSiteMarker): any other folder is refused, so a mistyped --out
// cannot replace unrelated files.

#include <filesystem>
#include <string>

namespace herdbench::history {

/// The file that marks a folder as a history site.
inline constexpr char kSiteMarker[] = ".herdbench-history";

/// `out` as an absolute path without a trailing separator. Throws
/// OutputError (sim/output/output_error.h) for an empty path, a path that
/// is a file or a symbolic link (not followed), or a folder that is neither
/// empty nor a history site.
std::filesystem::path CheckSiteFolder(const std::string& out);

/// A new, empty staging folder beside `target` (its parent is created if
/// needed; staging folders of dead processes are removed first). Throws
/// OutputError.
std::filesystem::path MakeStagingFolder(const std::filesystem::path& target);

/// Puts the complete `staged` folder in place of `target` (absent or a
/// folder CheckSiteFolder accepted): in one exchange of the two names
/// (renameat2 RENAME_EXCHANGE), or where the file system lacks it by
/// moving the old folder aside first (restored if the second rename
/// fails); the old site is then removed. Throws OutputError; `target` is
/// then unchanged.
void PublishSiteFolder(const std::filesystem::path& staged,
                       const std::filesystem::path& target);

}  // namespace herdbench::history
