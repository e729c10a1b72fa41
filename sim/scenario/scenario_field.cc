// The scenario cursor (sim/scenario/scenario_field.h): typed getters whose
// every failure is a ScenarioError naming the file and the dotted field.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <numeric>
#include <sstream>
#include <system_error>
#include <utility>

#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::scenario_reading {
namespace {

// Quoted input is cut to this many bytes in messages.
constexpr std::size_t kQuoteBytes = 60;

// Case-insensitive edit distance, for "did you mean" hints.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] =
          std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

enum class NumberParse { kOk, kNotANumber, kNonFinite, kOutOfRange };

// Locale-independent; accepts YAML's .inf/.nan spellings (reported as
// non-finite) and a leading '+'.
NumberParse ParseDouble(std::string text, double* value) {
  std::string lower = text;
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" ||
      lower == ".nan") {
    return NumberParse::kNonFinite;
  }
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.erase(0, 1);
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end)
    return NumberParse::kOutOfRange;
  if (ec != std::errc() || ptr != end || text.empty())
    return NumberParse::kNotANumber;
  return std::isfinite(*value) ? NumberParse::kOk : NumberParse::kNonFinite;
}

// A plain scalar has the non-specific tag "?"; "!!int" and "!!float" say
// the same as no tag for a number.
bool IsUntagged(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "?" || tag.empty() || tag == "tag:yaml.org,2002:int" ||
         tag == "tag:yaml.org,2002:float";
}

/// A number-like scalar: not quoted and not tagged as something else
/// (`!!str 0.01` is text).
bool IsPlainScalar(const YAML::Node& node) {
  return node.IsDefined() && node.IsScalar() && IsUntagged(node);
}

// "got ..." part of a wrong-type message.
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!")
        return "the quoted text \"" + Quote(node.Scalar()) + "\"";
      if (!IsUntagged(node))
        return "'" + Quote(node.Scalar()) + "' tagged " + Quote(node.Tag());
      return "'" + Quote(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string Expected(Bound bound) {
  switch (bound) {
    case Bound::kFinite:
      return "a finite number";
    case Bound::kPositive:
      return "a finite number > 0";
    case Bound::kNonNegative:
      return "a finite number >= 0";
    case Bound::kOpenUnit:
      return "a number with 0 < value < 1";
  }
  return "a number";
}

bool InBounds(double value, Bound bound) {
  switch (bound) {
    case Bound::kFinite:
      return true;
    case Bound::kPositive:
      return value > 0.0;
    case Bound::kNonNegative:
      return value >= 0.0;
    case Bound::kOpenUnit:
      return value > 0.0 && value < 1.0;
  }
  return false;
}

}  // namespace

std::string Quote(const std::string& text) {
  return Excerpt(text, kQuoteBytes);
}

std::string JoinNames(const Names& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string JoinPath(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string Suggestion(const std::string& given, const Names& allowed) {
  if (given.size() > 64) return "";
  std::string best;
  std::size_t best_distance = 3;  // suggest only close matches (<= 2 edits)
  for (const auto& name : allowed) {
    const std::size_t d = EditDistance(given, name);
    if (d < best_distance && d < given.size()) {
      best = name;
      best_distance = d;
    }
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string PointSyntax() {
  return kDim == 2 ? "[x, y]" : "[x, y, z]";
}

// ---- The cursor ----------------------------------------------------------

Field Field::At(const std::string& key) const {
  return Field(node_[key], JoinPath(path_, key), *file_);
}

Field Field::Element(std::size_t index) const {
  return Field(node_[index], JoinPath(path_, std::to_string(index)), *file_);
}

void Field::Fail(const std::string& message) const {
  throw ScenarioError(*file_, path_, message);
}

void Field::ExpectMap(const std::string& what) const {
  if (!present() || !node_.IsMap())
    Fail("expected " + what + ", got " + Describe(node_));
}

std::size_t Field::ExpectList(const std::string& what) const {
  if (!present() || !node_.IsSequence())
    Fail("expected " + what + ", got " + Describe(node_));
  return node_.size();
}

void Field::FailKey(const YAML::Node& key) const {
  Fail("expected field names, got " + Describe(key) + " as a key");
}

void Field::AllowOnly(const Names& allowed, const std::string& where) const {
  const std::string place = !where.empty()  ? where
                            : path_.empty() ? "at the top level"
                                            : "in '" + path_ + "'";
  ForEachEntry([&](const std::string& key, const Field& child) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return;
    child.Fail("unknown field '" + Quote(key) + "' " + place +
               "; allowed: " + JoinNames(allowed) + Suggestion(key, allowed));
  });
}

double Field::ParsedNumber(const std::string& expected) const {
  if (!IsPlainScalar(node_)) Fail(expected + Describe(node_));
  const std::string& text = node_.Scalar();
  double value = 0.0;
  switch (ParseDouble(text, &value)) {
    case NumberParse::kOk:
      break;
    case NumberParse::kNotANumber:
      Fail(expected + Describe(node_));
    case NumberParse::kNonFinite:
      Fail(expected + "'" + Quote(text) + "', which is not a finite number");
    case NumberParse::kOutOfRange:
      Fail(expected + "'" + Quote(text) +
           "', which is outside the range of a double");
  }
  return value;
}

double Field::Number(Bound bound) const {
  const std::string expected = "expected " + Expected(bound) + ", got ";
  const double value = ParsedNumber(expected);
  if (!InBounds(value, bound)) Fail(expected + Quote(node_.Scalar()));
  return value;
}

double Field::Number(double lower, bool strict, double upper) const {
  const std::string expected =
      "expected a finite number " + std::string(strict ? "> " : ">= ") +
      FormatNumber(lower) +
      (upper < HUGE_VAL ? " and <= " + FormatNumber(upper) : "") + ", got ";
  const double value = ParsedNumber(expected);
  const bool above = strict ? value > lower : value >= lower;
  if (!above || value > upper) Fail(expected + Describe(node_));
  return value;
}

bool Field::Flag() const {
  bool value = false;
  if (!present() || !node_.IsScalar() || node_.Tag() == "!" ||
      !YAML::convert<bool>::decode(node_, value)) {
    Fail("expected true or false, got " + Describe(node_));
  }
  return value;
}

std::uint64_t Field::WholeNumber(std::uint64_t min, std::uint64_t max) const {
  const std::string expected =
      "expected a whole number >= " + std::to_string(min) +
      (max == UINT64_MAX ? "" : " and <= " + std::to_string(max)) + ", got ";
  if (!IsPlainScalar(node_)) Fail(expected + Describe(node_));
  std::string text = node_.Scalar();
  if (text.size() > 1 && text[0] == '+') text.erase(0, 1);
  std::uint64_t value = 0;
  const auto [ptr, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    double real = 0.0;
    constexpr double kExactLimit = 9007199254740992.0;  // 2^53
    if (ParseDouble(node_.Scalar(), &real) != NumberParse::kOk ||
        real != std::floor(real) || real < 0.0 || real > kExactLimit) {
      Fail(expected + Describe(node_));
    }
    value = static_cast<std::uint64_t>(real);
  }
  if (value < min || value > max) Fail(expected + Quote(node_.Scalar()));
  return value;
}

std::string Field::Text(const std::string& what) const {
  if (!present() || !node_.IsScalar())
    Fail("expected " + what + ", got " + Describe(node_));
  // Text is taken as written: a tag such as !!binary would ask for a
  // decoding the reader does not do, so only the tags that mean "text"
  // pass (none, the quoted '!', !!str).
  const std::string& tag = node_.Tag();
  if (tag != "?" && tag != "!" && !tag.empty() &&
      tag != "tag:yaml.org,2002:str") {
    Fail("expected " + what + " without a tag, got " + Describe(node_) +
         "; text fields are read as written, so tags such as !!binary are "
         "not decoded");
  }
  const std::string& text = node_.Scalar();
  if (!IsValidUtf8(text)) {
    Fail("expected " + what + " in valid UTF-8, got '" + Quote(text) +
         "', which is not valid UTF-8");
  }
  if (HasUnsafeCharacters(text)) {
    Fail("expected " + what +
         " without control characters (line breaks, tabs, escapes), got '" +
         Quote(text) + "'");
  }
  return text;
}

std::string Field::Choice(const Names& choices) const {
  const std::string value = Text("one of: " + JoinNames(choices));
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    Fail("expected one of: " + JoinNames(choices) + "; got '" + Quote(value) +
         "'" + Suggestion(value, choices));
  }
  return value;
}

std::array<double, kDim> Field::Point() const {
  const std::size_t size = ExpectList(PointSyntax() + ", a list of " +
                                      std::to_string(kDim) + " numbers");
  if (size != static_cast<std::size_t>(kDim)) {
    Fail("expected " + PointSyntax() + " (" + std::to_string(kDim) +
         " numbers), got a list of " + std::to_string(size));
  }
  std::array<double, kDim> point{};
  for (int d = 0; d < kDim; ++d) point[d] = Element(d).Number(Bound::kFinite);
  return point;
}

Field Required(const Field& map, const std::string& key,
               const std::string& expected) {
  Field field = map.At(key);
  if (!field.present())
    field.Fail("missing required field; expected " + expected);
  return field;
}

double OptionalNumber(const Field& map, const std::string& key, Bound bound,
                      double fallback) {
  const Field field = map.At(key);
  return field.present() ? field.Number(bound) : fallback;
}

/// Opens an optional map section; false when it is absent or empty.
bool OpenSection(const Field& section, const Names& allowed,
                 const std::string& what) {
  if (section.empty_section()) return false;
  section.ExpectMap(what);
  section.AllowOnly(allowed);
  return true;
}

}  // namespace herdbench::scenario_reading
