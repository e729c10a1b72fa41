#pragma once

// Temporaries that herdbench names after the pid of the process writing
// them ("<prefix><pid>"), and their removal once that process is gone.

#include <string>
#include <vector>

namespace herdbench {

/// True when no process has this pid (kill(pid, 0) fails with ESRCH).
bool ProcessIsGone(long pid);

/// The pid in "<prefix><digits>" (or "<prefix><digits><sep>..." when `sep`
/// is not 0), or -1 when `name` has another form.
long PidAfter(const std::string& name, const std::string& prefix, char sep = 0);

/// Removes the entries of `folder` named "<prefix><pid>" for one of
/// `prefixes` whose process is gone; files and folders alike, except the
/// entry named `keep`. Returns how many were removed; errors are ignored.
int RemoveDeadTemporaries(const std::string& folder,
                          const std::vector<std::string>& prefixes,
                          char sep = 0, const std::string& keep = "");

}  // namespace herdbench
