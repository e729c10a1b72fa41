#pragma once

// The label of a replay/<scenario>/<backend>/<profile>/<level> benchmark:
// the library version and the returned ||h||_2 of every sample the backend
// did not converge on (||h|| above the level's tolerance, or not
// measurable), so the report can find, per sample, the best residual any
// entry reached (a converged sample only needs to be known as converged).
// Format:
//
//   <library version> | unconverged <sample>:<h> <sample>:<h> ...
//
// sample = the index of the solve within one pass, h with 3 significant
// digits ("nan" when not measurable). Every call of the benchmark writes
// the same label (the residuals are those of its first pass, which every
// pass repeats).

#include <string>
#include <utility>
#include <vector>

namespace herdbench::results {

/// `residuals[i]`: sample i's returned ||h||_2; those not <= `tolerance`
/// are listed.
std::string FormatReplayLabel(const std::string& library_version,
                              const std::vector<double>& residuals,
                              double tolerance);

/// The (sample, ||h||) pairs of a label written by FormatReplayLabel, in
/// the label's order; false (and none) when the label carries no such list
/// (a file written before it was recorded) or the list is malformed.
bool ParseReplayUnconverged(const std::string& label,
                            std::vector<std::pair<int, double>>* unconverged);

}  // namespace herdbench::results
