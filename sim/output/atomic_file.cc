#include <herdbench/sim/output/atomic_file.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/output/output_folder.h>
#include <herdbench/sim/output/stale_temporaries.h>

namespace herdbench {
namespace fs = std::filesystem;

namespace {

std::string TempName(const fs::path& path) {
  return StagingPathBeside(path).string();
}

}  // namespace

void PrepareOutputDirectory(const std::string& directory) {
  // Symbolic links are followed; a link to a missing folder creates it.
  const fs::path resolved = ResolveOutputFolder(directory);
  std::error_code ec;
  fs::create_directories(resolved, ec);
  if (ec) {
    throw OutputError("output folder '" + directory +
                      "': cannot create it: " + ec.message());
  }
  if (!fs::is_directory(resolved, ec)) {
    throw OutputError("output folder '" + directory + "': not a directory");
  }
  RemoveDeadTemporaries(resolved.string(), {".probe.tmp."});
  const std::string probe = TempName(resolved / "probe");
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) {
    throw OutputError("output folder '" + directory +
                      "': not writable: " + std::strerror(errno));
  }
  std::fclose(f);
  std::remove(probe.c_str());
}

void CheckOutputFile(const std::string& path) {
  const fs::path file(path);
  const fs::path folder =
      file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw OutputError("cannot write '" + path + "': folder '" +
                      folder.string() + "' does not exist");
  }
  if (fs::is_directory(file, ec)) {
    throw OutputError("cannot write '" + path + "': it is a folder");
  }
  const std::string probe = TempName(file);
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) {
    throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  }
  std::fclose(f);
  std::remove(probe.c_str());
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  const fs::path file(path);
  RemoveDeadTemporaries(
      file.parent_path().empty() ? "." : file.parent_path().string(),
      {"." + file.filename().string() + ".tmp."});
  StagedEntry staged(StagingPathBeside(file), file);
  if (!WriteSynced(staged.path().string(), contents)) {
    const std::string reason = std::strerror(errno);
    throw OutputError("cannot write '" + path + "': " + reason);
  }
  std::error_code ec;
  if (!staged.Publish(ec)) {
    throw OutputError("cannot write '" + path + "': " + ec.message());
  }
}

}  // namespace herdbench
