#pragma once

// What `herdbench list` shows, for programs as well as people: the scenario
// files of a folder and the whole listing as one JSON document (the
// `herdbench list --json` contract, docs/contracts.md), shared by the
// command line and the Python module.

#include <string>
#include <vector>

namespace herdbench::listing {

/// One scenario file of the scenarios directory.
struct ScenarioEntry {
  std::string name;         ///< relative path without .yaml
  std::string description;  ///< its description, or why it is invalid
  bool valid = true;
};

/// Every .yaml file under `dir` (recursively), sorted by name, each read:
/// a file that cannot be read or is invalid is an entry with valid = false
/// and the reader's message, never an exception.
std::vector<ScenarioEntry> FindScenarios(const std::string& dir);

/// The listing as one JSON object, indented: version, scenarios of
/// ScenariosDirectory(), backends (capabilities, library, options),
/// integrators, Jacobian methods and the metric schema. Invalid UTF-8 in a
/// scenario's description is replaced.
std::string ListingJson();

}  // namespace herdbench::listing
