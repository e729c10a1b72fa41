#include "bench/history/site_folder.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include <herdbench/sim/output/output_error.h>
#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/output/stale_temporaries.h>

namespace herdbench::history {
namespace {

namespace fs = std::filesystem;

std::string Pid() {
  return std::to_string(static_cast<long>(::getpid()));
}

/// `.<name>.old.<pid>` beside `target`: where an old site waits to be
/// removed.
fs::path AsidePath(const fs::path& target) {
  return target.parent_path() /
         ("." + target.filename().string() + ".old." + Pid());
}

[[noreturn]] void Fail(const fs::path& target, const std::string& what,
                       int error) {
  throw OutputError(target.string() + ": cannot " + what + " (" +
                    std::strerror(error) + ")");
}

int Exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
#else
  errno = ENOSYS;
  return -1;
#endif
}

}  // namespace

fs::path CheckSiteFolder(const std::string& out) {
  if (out.empty()) {
    throw OutputError("--out: expected a folder path, got an empty value");
  }
  std::error_code ec;
  fs::path target = fs::absolute(fs::path(out), ec).lexically_normal();
  if (ec) throw OutputError(out + ": not a usable path (" + ec.message() + ")");
  while (target.filename().empty() && target.has_relative_path()) {
    target = target.parent_path();
  }
  if (!target.has_relative_path()) {
    throw OutputError(out + ": expected a folder for the site, not the root");
  }
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return target;
  if (!fs::is_directory(st)) {
    throw OutputError(
        out +
        ": exists and is not a folder (a file, or a link, which is not "
        "followed); expected a new folder, "
        "an empty one or an earlier history site");
  }
  const bool empty = fs::is_empty(target, ec);
  if (!empty && !fs::exists(target / kSiteMarker, ec)) {
    throw OutputError(
        out + ": a folder that holds other files (no " +
        std::string(kSiteMarker) +
        "); expected a new folder, an empty one or an earlier history site, "
        "which is replaced as a whole");
  }
  return target;
}

fs::path MakeStagingFolder(const fs::path& target) {
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) {
    throw OutputError(target.parent_path().string() +
                      ": cannot create the folder (" + ec.message() + ")");
  }
  const std::string name = target.filename().string();
  RemoveDeadTemporaries(target.parent_path().string(),
                        {"." + name + ".tmp.", "." + name + ".old."});
  const fs::path staged = StagingPathBeside(target);
  fs::remove_all(staged, ec);
  if (!fs::create_directory(staged, ec) || ec) {
    Fail(target, "create the staging folder " + staged.filename().string(),
         ec ? ec.value() : EEXIST);
  }
  return staged;
}

void PublishSiteFolder(const fs::path& staged, const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(staged.c_str(), target.c_str()) != 0) {
      Fail(target, "rename the staging folder to it", errno);
    }
    return;
  }
  if (Exchange(staged, target) == 0) {
    fs::remove_all(staged, ec);  // the old site, now under the staging name
    return;
  }
  const int exchange_error = errno;
  if (exchange_error != ENOSYS && exchange_error != EINVAL) {
    Fail(target, "exchange it with the staging folder", exchange_error);
  }
  const fs::path aside = AsidePath(target);
  fs::remove_all(aside, ec);
  if (::rename(target.c_str(), aside.c_str()) != 0) {
    Fail(target, "move the earlier site aside", errno);
  }
  if (::rename(staged.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::rename(aside.c_str(), target.c_str());
    Fail(target, "rename the staging folder to it", error);
  }
  fs::remove_all(aside, ec);
}

}  // namespace herdbench::history
