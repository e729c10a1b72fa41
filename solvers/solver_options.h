#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace herdbench {

/// Options every backend maps onto its library (what each one means for a
/// given backend is documented in docs/solvers.md).
struct CommonOptions {
  /// A solve counts as converged when ||h(u)||_2 <= residual_tolerance.
  double residual_tolerance = 1e-8;
  /// Step-size stopping rule (the paper's epsilon, in units of u).
  double step_tolerance = 1e-10;
  /// Iteration budget (the paper's k_max).
  int max_iterations = 100;
  /// Wall-time budget per solve in seconds; 0 means none.
  double time_limit_s = 0.0;
};

/// Throws std::invalid_argument naming the offending field when a common
/// option is out of range.
void ValidateCommonOptions(const CommonOptions& options);

/// Backend-specific options as text (from a scenario file or the command
/// line), parsed and range-checked by the backend at setup.
///
/// Usage inside a backend's setup: read every option it knows with the typed
/// getters (each returns the default when absent and throws
/// std::invalid_argument naming the option when the text does not parse or is
/// out of range), then call RejectUnknown(), which throws naming the first
/// option nobody read and listing the known ones.
class BackendOptions {
 public:
  BackendOptions() = default;
  explicit BackendOptions(std::map<std::string, std::string> values);

  void Set(const std::string& name, const std::string& value);
  bool Has(const std::string& name) const;
  const std::map<std::string, std::string>& values() const { return values_; }

  double GetDouble(const std::string& name, double default_value,
                   double min_value, double max_value);
  int GetInt(const std::string& name, int default_value, int min_value,
             int max_value);
  bool GetBool(const std::string& name, bool default_value);
  /// One of `choices`; the error lists them.
  std::string GetChoice(const std::string& name,
                        const std::string& default_value,
                        const std::vector<std::string>& choices);

  /// Throws std::invalid_argument for any option not read by a getter.
  void RejectUnknown(const std::string& backend_name) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> known_;
};

}  // namespace herdbench
