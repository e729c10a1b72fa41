#include <herdbench/sim/output/staged_write.h>

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <utility>

#include <herdbench/sim/output/output_error.h>

namespace herdbench {
namespace fs = std::filesystem;

fs::path StagingPathBeside(const fs::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp." +
                                 std::to_string(static_cast<long>(::getpid())));
}

bool WriteSynced(const std::string& path, const std::string& contents) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool written =
      std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  return written && flushed && closed;
}

StagedEntry::StagedEntry(fs::path staged, fs::path target)
    : staged_(std::move(staged)), target_(std::move(target)) {}

StagedEntry StagedEntry::NewFolder(const fs::path& parent,
                                   const std::string& prefix,
                                   const std::string& error, fs::path target) {
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw OutputError(error);
  return StagedEntry(pattern, std::move(target));
}

StagedEntry::StagedEntry(StagedEntry&& other) noexcept
    : staged_(std::move(other.staged_)),
      target_(std::move(other.target_)),
      done_(other.done_),
      keep_(other.keep_) {
  other.done_ = true;
}

StagedEntry::~StagedEntry() {
  if (!keep_) Discard();
}

std::string StagedEntry::File(const std::string& name) const {
  return (staged_ / name).string();
}

bool StagedEntry::Publish(std::error_code& ec) {
  fs::rename(staged_, target_, ec);
  if (ec) return false;
  done_ = true;
  return true;
}

void StagedEntry::Discard() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(staged_, ec);
  done_ = true;
}

}  // namespace herdbench
