#pragma once

// The self-describing JSON form of a test set (`herdbench testset export`),
// for evaluating h and J_u in other tools. Layout and equations are in
// docs/testset.md; the model equations in docs/mathematics.md §2-3.

#include <string>

#include "bench/testset/test_set.h"

namespace herdbench::testset {

/// The JSON text of `set` (every double with round-trip precision).
std::string TestSetToJson(const TestSet& set);

/// Writes TestSetToJson(set) to `path` atomically (a temporary file, then
/// a rename). Throws OutputError naming the path when it cannot be written.
void ExportTestSet(const TestSet& set, const std::string& path);

}  // namespace herdbench::testset
