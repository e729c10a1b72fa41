#pragma once

#include <string>
#include <vector>

#include <herdbench/solvers/backend_descriptor.h>

namespace herdbench {

/// The backends' table of docs/solvers.md, in Markdown, from their
/// descriptors: name, library, the capabilities, the options (a test keeps
/// the docs' copy current).
std::string MarkdownBackendTable(
    const std::vector<const BackendDescriptor*>& backends);

}  // namespace herdbench
