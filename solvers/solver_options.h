#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace herdbench {

/// Which settings a backend uses for everything the common options do not
/// fix (docs/solvers.md lists each backend's settings per profile):
///  - kLibraryDefaults: the library's documented defaults; only the
///    convergence test (residual_tolerance) and the iteration budget
///    (max_iterations) are mapped onto it.
///  - kWarmStart: the settings a knowledgeable user of that library picks
///    for a small, warm-started root-finding problem, identical for every
///    problem, with the library's other stopping tests set so that they do
///    not fire before the residual test.
/// Backend options given explicitly always override the profile.
enum class SettingsProfile { kLibraryDefaults, kWarmStart };

/// "library-defaults" / "warm-start".
const char* ToString(SettingsProfile profile);
/// Inverse of ToString; false for an unknown name.
bool ParseSettingsProfile(const std::string& name, SettingsProfile* profile);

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
  /// Settings of everything else.
  SettingsProfile profile = SettingsProfile::kWarmStart;
};

/// Throws OptionError (solvers/solver_errors.h) naming the offending field
/// when a common option is out of range.
void ValidateCommonOptions(const CommonOptions& options);

/// Backend-specific options as text (from a scenario file or the command
/// line), parsed and range-checked by the backend at setup.
///
/// Usage inside a backend's setup: read every option it knows with the typed
/// getters (each returns the default when absent and throws
/// OptionError naming the option when the text does not parse or is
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

  /// Throws OptionError for the first option not read by a getter.
  void RejectUnknown(const std::string& backend_name) const;

  /// Every option a getter read, with the value it returned as text (the
  /// given value, or the default the backend passed: what the backend runs
  /// with). Doubles as the shortest text that reads back to the same value.
  const std::map<std::string, std::string>& effective() const {
    return effective_;
  }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> known_;
  std::map<std::string, std::string> effective_;

  double ReadDouble(const std::string& name, double default_value,
                    double min_value, double max_value);
  int ReadInt(const std::string& name, int default_value, int min_value,
              int max_value);
  bool ReadBool(const std::string& name, bool default_value);
  std::string ReadChoice(const std::string& name,
                         const std::string& default_value,
                         const std::vector<std::string>& choices);
};

}  // namespace herdbench
