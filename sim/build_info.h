#pragma once

// Facts about the build (`herdbench --version` prints them), written at every build into one generated source
// (sim/build_info.cc.in, cmake/write_build_info.cmake), which is rewritten
// and recompiled only when they change.

namespace herdbench {

/// The git commit the build was made from (12 hex digits, "-dirty" when
/// tracked files differed from it at build time), or "unknown" outside a
/// checkout.
const char* BuildCommit();

/// herdbench's version, the CMake project version ("0.1.0").
const char* BuildVersion();

/// The compiler and build type the libraries were built with, e.g.
/// "GNU 12.2.0, Release".
const char* BuildCompiler();

}  // namespace herdbench
