#pragma once

// The site's data file: the machines' histories as one JavaScript
// statement, `window.HERDBENCH_HISTORY = {...};`, which index.html loads
// with a <script> element (a page opened from file:// may not fetch a JSON
// file; a script it may load).
//
// Layout (every list "per run" has one element per run of the machine):
//   {"format": "herdbench-history", "version": 1,
//    "machines": [{
//      "machine": "<folder>",
//      "runs": [{"file", "commit", "date", "kind", "setup", "benchmarks"}],
//      "pairs": [{"comparable", "reasons": [..], "notes": [..],
//                 "regressions", "improvements", "warnings", "unchanged",
//                 "matched", "added", "removed"}],   // runs[i] -> runs[i+1]
//      "counters": [{"name", "unit", "gate"}],       // real_time first, then
//                                                    // gated, then by name
//      "benchmarks": [{"name",
//                      "status": [per run: "ok" | "errored: .." | ""],
//                      "steps": "<one step code per run>",
//                      "notes": {run: note},
//                      "series": [{"c": counter index, "v": [per run value
//                                  or null], "s": "<one code per run>",
//                                  "n": {run: note}}]}]}]}
// Step codes: StepCode (pair_verdicts.h), '-' for kNone; "notes" and "n"
// are left out when empty. Values keep 10 significant digits.
// The text depends only on the histories (no date of generation), so the
// same results give the same site.

#include <string>
#include <vector>

#include "bench/history/machine_history.h"

namespace herdbench::history {

std::string HistoryDataScript(const std::vector<MachineHistory>& machines);

/// The unit of a counter from the metric schema ("s" for the wall time,
/// "" when the schema does not know it).
std::string CounterUnit(const std::string& counter);

/// How the gate treats a counter: the schema's gate rule
/// (metrics::ToString(GateRule)), "reported" for the wall time.
std::string CounterGate(const std::string& counter);

}  // namespace herdbench::history
