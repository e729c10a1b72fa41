#include <herdbench/solvers/solver_options.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <herdbench/solvers/solver_errors.h>

namespace herdbench {
namespace {

std::string Quote(const std::string& s) {
  return "'" + s + "'";
}

[[noreturn]] void Fail(const std::string& name, const std::string& value,
                       const std::string& expected) {
  throw OptionError(name, "option " + Quote(name) + ": expected " + expected +
                              ", got " + Quote(value));
}

std::string Range(double lo, double hi) {
  std::ostringstream s;
  s.precision(17);
  s << "in [" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace

const char* ToString(SettingsProfile profile) {
  return profile == SettingsProfile::kLibraryDefaults ? "library-defaults"
                                                      : "warm-start";
}

bool ParseSettingsProfile(const std::string& name, SettingsProfile* profile) {
  if (name == "library-defaults") {
    *profile = SettingsProfile::kLibraryDefaults;
  } else if (name == "warm-start") {
    *profile = SettingsProfile::kWarmStart;
  } else {
    return false;
  }
  return true;
}

void ValidateCommonOptions(const CommonOptions& o) {
  auto check = [](bool ok, const char* field, const char* expected) {
    if (!ok) {
      throw OptionError(
          field, std::string("option '") + field + "': expected " + expected);
    }
  };
  check(std::isfinite(o.residual_tolerance) && o.residual_tolerance > 0,
        "residual_tolerance", "a finite number > 0");
  check(std::isfinite(o.step_tolerance) && o.step_tolerance >= 0,
        "step_tolerance", "a finite number >= 0");
  check(o.max_iterations >= 1, "max_iterations", "an integer >= 1");
  check(std::isfinite(o.time_limit_s) && o.time_limit_s >= 0, "time_limit_s",
        "a finite number of seconds >= 0 (0 = no limit)");
}

BackendOptions::BackendOptions(std::map<std::string, std::string> values)
    : values_(std::move(values)) {}

void BackendOptions::Set(const std::string& name, const std::string& value) {
  values_[name] = value;
}

bool BackendOptions::Has(const std::string& name) const {
  return values_.count(name) != 0;
}

namespace {

std::string ShortestText(double v) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

}  // namespace

double BackendOptions::GetDouble(const std::string& name, double default_value,
                                 double min_value, double max_value) {
  const double v = ReadDouble(name, default_value, min_value, max_value);
  effective_[name] = ShortestText(v);
  return v;
}

int BackendOptions::GetInt(const std::string& name, int default_value,
                           int min_value, int max_value) {
  const int v = ReadInt(name, default_value, min_value, max_value);
  effective_[name] = std::to_string(v);
  return v;
}

bool BackendOptions::GetBool(const std::string& name, bool default_value) {
  const bool v = ReadBool(name, default_value);
  effective_[name] = v ? "true" : "false";
  return v;
}

std::string BackendOptions::GetChoice(const std::string& name,
                                      const std::string& default_value,
                                      const std::vector<std::string>& choices) {
  std::string v = ReadChoice(name, default_value, choices);
  effective_[name] = v;
  return v;
}

double BackendOptions::ReadDouble(const std::string& name, double default_value,
                                  double min_value, double max_value) {
  known_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return default_value;
  const std::string& text = it->second;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      !std::isfinite(v)) {
    Fail(name, text, "a finite number " + Range(min_value, max_value));
  }
  if (v < min_value || v > max_value) {
    Fail(name, text, "a number " + Range(min_value, max_value));
  }
  return v;
}

int BackendOptions::ReadInt(const std::string& name, int default_value,
                            int min_value, int max_value) {
  known_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return default_value;
  const std::string& text = it->second;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      v < min_value || v > max_value) {
    Fail(name, text,
         "an integer in [" + std::to_string(min_value) + ", " +
             std::to_string(max_value) + "]");
  }
  return static_cast<int>(v);
}

bool BackendOptions::ReadBool(const std::string& name, bool default_value) {
  known_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return default_value;
  const std::string& t = it->second;
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  Fail(name, t, "true or false");
}

std::string BackendOptions::ReadChoice(
    const std::string& name, const std::string& default_value,
    const std::vector<std::string>& choices) {
  known_.insert(name);
  auto it = values_.find(name);
  if (it == values_.end()) return default_value;
  for (const auto& c : choices) {
    if (c == it->second) return c;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(name, it->second, "one of " + list);
}

void BackendOptions::RejectUnknown(const std::string& backend_name) const {
  for (const auto& [name, value] : values_) {
    if (known_.count(name) != 0) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw OptionError(
        name, "option '" + name + "': unknown option for solver '" +
                  backend_name + "' (known: " + (list.empty() ? "none" : list) +
                  ")");
  }
}

}  // namespace herdbench
