#pragma once

// The cursor the scenario schema reads with (sim/scenario/scenario_schema.cc): a YAML
// node with its dotted path and the file it came from, whose typed getters
// throw ScenarioError naming both, with "did you mean" hints for misspelt
// names. Internal to the scenario reader; the public API is
// sim/scenario/scenario_file.h.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <herdbench/models/dimension.h>
#include <herdbench/sim/scenario/scenario_error.h>

namespace herdbench::scenario_reading {

using Names = std::vector<std::string>;

/// User text cut for a message (sim/text/text_safety.h's Excerpt, 60 bytes).
std::string Quote(const std::string& text);
/// "a, b, c".
std::string JoinNames(const Names& names);
/// "parent.child", or "child" at the top level.
std::string JoinPath(const std::string& parent, const std::string& child);
/// A number as messages print it (10 significant digits).
std::string FormatNumber(double value);
/// "; did you mean 'NAME'?" for the allowed name at most two edits (case
/// ignored) from `given`, else "".
std::string Suggestion(const std::string& given, const Names& allowed);
/// "[x, y]" (or "[x, y, z]" in 3-D).
std::string PointSyntax();

/// Which numbers a field accepts.
enum class Bound { kFinite, kPositive, kNonNegative, kOpenUnit };

/// A node of the scenario tree with its dotted path and the file it came
/// from; every getter throws ScenarioError naming both. Holds a pointer to
/// the file name, which must outlive the cursor.
class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string& file)
      : node_(std::move(node)), path_(std::move(path)), file_(&file) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  bool present() const { return node_.IsDefined(); }
  /// Absent or written with no value (`controller:`): an optional section
  /// that keeps all its defaults.
  bool empty_section() const { return !node_.IsDefined() || node_.IsNull(); }

  /// A child of a map (call ExpectMap first); may be absent.
  Field At(const std::string& key) const;
  /// An element of a list (call ExpectList first).
  Field Element(std::size_t index) const;

  [[noreturn]] void Fail(const std::string& message) const;

  void ExpectMap(const std::string& what) const;
  /// The list's size.
  std::size_t ExpectList(const std::string& what) const;

  /// Calls visit(key, child) for every entry of a map, rejecting keys that
  /// are not plain names and keys given twice.
  template <typename Visit>
  void ForEachEntry(Visit visit) const {
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) FailKey(it->first);
      const std::string key = it->first.Scalar();
      Field child(it->second, JoinPath(path_, key), *file_);
      if (!seen.insert(key).second) child.Fail("the field is given twice");
      visit(key, child);
    }
  }

  /// Rejects any key not in `allowed`, listing the allowed ones; `where`
  /// replaces "in 'PATH'" in the message when given.
  void AllowOnly(const Names& allowed, const std::string& where = "") const;

  /// A plain (unquoted, untagged) finite number within `bound`.
  double Number(Bound bound) const;
  /// A plain finite number with lower < value (lower <= value unless
  /// `strict`) and value <= upper.
  double Number(double lower, bool strict, double upper = HUGE_VAL) const;
  /// true or false (YAML's spellings of a boolean, not quoted).
  bool Flag() const;
  /// A whole number in [min, max]; integral floats such as 1e4 are accepted.
  std::uint64_t WholeNumber(std::uint64_t min, std::uint64_t max) const;
  /// Any scalar, as text: valid UTF-8 without control characters (it
  /// reaches outputs, folder names and the terminal).
  std::string Text(const std::string& what) const;
  /// One of `choices`, with a hint for a near miss.
  std::string Choice(const Names& choices) const;
  /// One of an enum's `values`, spelled as their ToString; turned into the
  /// value by `parse`, the enum's Parse (its inverse).
  template <typename Enum, std::size_t N>
  Enum Choice(const std::array<Enum, N>& values,
              std::optional<Enum> (*parse)(std::string_view)) const {
    Names names;
    for (const Enum value : values) names.emplace_back(ToString(value));
    return *parse(Choice(names));
  }
  /// A point, PointSyntax().
  std::array<double, kDim> Point() const;

 private:
  [[noreturn]] void FailKey(const YAML::Node& key) const;
  /// The node as a finite double; fails with `expected` + what it got.
  double ParsedNumber(const std::string& expected) const;

  YAML::Node node_;
  std::string path_;
  const std::string* file_;
};

/// `map`'s child `key`, which must be present.
Field Required(const Field& map, const std::string& key,
               const std::string& expected);

/// `map`'s child `key` as a number within `bound`, or `fallback` when absent.
double OptionalNumber(const Field& map, const std::string& key, Bound bound,
                      double fallback);

/// `map`'s child `key` as one of an enum's `values`, or `fallback` when absent.
template <typename Enum, std::size_t N>
Enum OptionalChoice(const Field& map, const std::string& key,
                    const std::array<Enum, N>& values,
                    std::optional<Enum> (*parse)(std::string_view),
                    Enum fallback) {
  const Field field = map.At(key);
  return field.present() ? field.Choice(values, parse) : fallback;
}

/// Opens an optional map section; false when it is absent or empty.
bool OpenSection(const Field& section, const Names& allowed,
                 const std::string& what);

}  // namespace herdbench::scenario_reading
