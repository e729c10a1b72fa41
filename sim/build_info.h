#pragma once

// Facts about the build, fixed when CMake configures (a generated source,
// sim/build_info.cc.in, so only that one file recompiles when they change).

namespace herdbench {

/// The git commit the build was configured from (12 hex digits, "-dirty"
/// when tracked files differed from it), or "unknown" outside a checkout.
/// Configure-time: reconfigure (tools/*.sh do) to refresh it.
const char* BuildCommit();

}  // namespace herdbench
