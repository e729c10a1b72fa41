#include <herdbench/sim/output/stale_temporaries.h>

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

namespace herdbench {

namespace fs = std::filesystem;

bool ProcessIsGone(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

long PidAfter(const std::string& name, const std::string& prefix, char sep) {
  if (name.size() <= prefix.size() ||
      name.compare(0, prefix.size(), prefix) != 0)
    return -1;
  long pid = 0;
  std::size_t i = prefix.size();
  for (; i < name.size() && name[i] != sep; ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  if (i == prefix.size()) return -1;
  if (sep != 0 && (i == name.size() || i + 1 == name.size())) return -1;
  return pid;
}

int RemoveDeadTemporaries(const std::string& folder,
                          const std::vector<std::string>& prefixes, char sep,
                          const std::string& keep) {
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (entry == keep) continue;
    for (const std::string& prefix : prefixes) {
      if (ProcessIsGone(PidAfter(entry, prefix, sep))) {
        stale.push_back(it->path());
        break;
      }
    }
  }
  int removed = 0;
  for (const fs::path& p : stale) {
    std::error_code remove_ec;
    if (fs::remove_all(p, remove_ec) > 0) ++removed;
  }
  return removed;
}

}  // namespace herdbench
