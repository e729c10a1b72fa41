#pragma once

// The label of a replay/<scenario>/<backend>/<profile>/<level> benchmark:
// the library version and, on the benchmark's first repetition, every
// solved sample's returned ||h||_2 in sample order, so the report can find
// the best residual any entry reached on each sample (other repetitions
// carry the version only). Format:
//
//   <library version> | residuals <h_0> <h_1> ...
//
// each with 3 significant digits ("nan" when not measurable).

#include <string>
#include <vector>

namespace herdbench::results {

std::string FormatReplayLabel(const std::string& library_version,
                              const std::vector<double>& residuals);

/// The residuals of a label written by FormatReplayLabel; false when the
/// label carries none (a later repetition, or a file written before they
/// were recorded) or is not such a label.
bool ParseReplayResiduals(const std::string& label,
                          std::vector<double>* residuals);

}  // namespace herdbench::results
