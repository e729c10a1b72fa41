// Reader of Google Benchmark 1.7.1 JSON results (see the header).
//
// Two departures of 1.7.1 from plain JSON are handled before and during
// parsing:
//  - non-finite doubles come out as bare NaN / Infinity / -Infinity: a pass
//    over the text (outside strings) rewrites each to `null` and records, per
//    null token in order, which value it stood for; a SAX builder turns those
//    nulls back into the doubles;
//  - JSON leaves repeated keys undefined and 1.7.1 writes one when a user
//    counter is named like a fixed field: the builder keeps every occurrence
//    so that any repeated key is refused by name.
#include "bench/results/benchmark_results.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "sim/text_safety.h"

namespace herdbench::results {

ResultsError::ResultsError(std::string file, std::string field,
                           std::string message)
    : std::runtime_error(file + ": " +
                         (field.empty() ? "" : "field '" + field + "': ") +
                         message),
      file_(std::move(file)),
      field_(std::move(field)) {}

namespace {

using Json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Marks the second and later occurrences of a key in one object:
// "<key>\x01#<occurrence>". Google Benchmark never writes control characters
// in keys.
constexpr char kDuplicateMark[] = "\x01#";

// Google Benchmark files nest 3 levels deep; anything deeper than this is
// refused while parsing (deeper documents would also be printed and freed
// recursively).
constexpr std::size_t kMaxDepth = 64;

// ---- Non-finite tokens ------------------------------------------------------

/// What one `null` token of the rewritten text stood for.
enum class NullKind { kNull, kNaN, kPositiveInfinity, kNegativeInfinity };

struct RewrittenText {
  std::string text;
  /// One per null token of `text`, in order of appearance.
  std::vector<NullKind> nulls;
  /// (offset in `text` just after a replacement, original offset minus
  /// rewritten offset from there on), in increasing order.
  std::vector<std::pair<std::size_t, long>> shifts;
};

bool HasAt(const std::string& s, std::size_t i, const char* token) {
  return s.compare(i, std::strlen(token), token) == 0;
}

/// Rewrites NaN, -NaN, Infinity and -Infinity outside strings to null.
RewrittenText RewriteNonFinite(const std::string& in) {
  RewrittenText out;
  out.text.reserve(in.size() + 16);
  long shift = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < in.size();) {
    const char c = in[i];
    if (in_string) {
      out.text += c;
      if (c == '\\' && i + 1 < in.size()) {
        out.text += in[i + 1];
        i += 2;
        continue;
      }
      if (c == '"') in_string = false;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out.text += c;
      ++i;
      continue;
    }
    struct Token {
      const char* text;
      NullKind kind;
    };
    static constexpr Token kTokens[] = {
        {"-Infinity", NullKind::kNegativeInfinity},
        {"Infinity", NullKind::kPositiveInfinity},
        {"-NaN", NullKind::kNaN},
        {"NaN", NullKind::kNaN},
    };
    bool replaced = false;
    for (const Token& token : kTokens) {
      if (!HasAt(in, i, token.text)) continue;
      const std::size_t length = std::strlen(token.text);
      out.text += "null";
      out.nulls.push_back(token.kind);
      shift += static_cast<long>(length) - 4;
      out.shifts.emplace_back(out.text.size(), shift);
      i += length;
      replaced = true;
      break;
    }
    if (replaced) continue;
    if (HasAt(in, i, "null")) {
      out.text += "null";
      out.nulls.push_back(NullKind::kNull);
      i += 4;
      continue;
    }
    out.text += c;
    ++i;
  }
  return out;
}

/// Maps an offset of the rewritten text back to the original text.
std::size_t OriginalOffset(const RewrittenText& r, std::size_t offset) {
  long shift = 0;
  for (const auto& [end, s] : r.shifts) {
    if (end > offset) break;
    shift = s;
  }
  return static_cast<std::size_t>(static_cast<long>(offset) + shift);
}

/// "line L, column C" (both from 1) of a byte offset.
std::string LineAndColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// ---- DOM builder ------------------------------------------------------------

/// Builds a Json document from SAX events, turning the recorded null tokens
/// back into NaN / +-Infinity and keeping duplicate keys (see kDuplicateMark).
class DomBuilder : public nlohmann::json_sax<Json> {
 public:
  explicit DomBuilder(const std::vector<NullKind>& nulls) : nulls_(nulls) {}

  Json& root() { return root_; }
  std::size_t error_position() const { return error_position_; }
  const std::string& error_message() const { return error_message_; }

  bool null() override {
    const NullKind kind =
        next_null_ < nulls_.size() ? nulls_[next_null_] : NullKind::kNull;
    ++next_null_;
    switch (kind) {
      case NullKind::kNaN:
        Put(Json(kNaN));
        break;
      case NullKind::kPositiveInfinity:
        Put(Json(kInf));
        break;
      case NullKind::kNegativeInfinity:
        Put(Json(-kInf));
        break;
      case NullKind::kNull:
        Put(Json(nullptr));
        break;
    }
    return true;
  }
  bool boolean(bool value) override {
    Put(Json(value));
    return true;
  }
  bool number_integer(number_integer_t value) override {
    Put(Json(value));
    return true;
  }
  bool number_unsigned(number_unsigned_t value) override {
    Put(Json(value));
    return true;
  }
  bool number_float(number_float_t value, const string_t&) override {
    Put(Json(value));
    return true;
  }
  bool string(string_t& value) override {
    Put(Json(value));
    return true;
  }
  bool binary(binary_t&) override { return false; }  // not produced by JSON
  bool start_object(std::size_t) override {
    if (stack_.size() >= kMaxDepth) return TooDeep();
    stack_.push_back(Put(Json::object()));
    return true;
  }
  bool key(string_t& name) override {
    const Json& object = *stack_.back();
    key_ = name;
    for (int occurrence = 2; object.contains(key_); ++occurrence) {
      key_ = name + kDuplicateMark + std::to_string(occurrence);
    }
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    if (stack_.size() >= kMaxDepth) return TooDeep();
    stack_.push_back(Put(Json::array()));
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    error_position_ = position;
    // Drop the library's "[json.exception...] parse error at line L, column
    // C: " prefix: its position refers to the rewritten text.
    std::string message = e.what();
    const auto column = message.find("column ");
    const auto colon =
        message.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) message = message.substr(colon + 2);
    error_message_ = Excerpt(message, 200);
    return false;
  }
  bool too_deep() const { return too_deep_; }

 private:
  bool TooDeep() {
    too_deep_ = true;
    return false;
  }

  // Stores a value in the open container (or as the root) and returns it.
  // Pointers to open containers stay valid: a container only receives
  // values while it is the innermost open one.
  Json* Put(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(value));
      return &top.back();
    }
    Json& slot = top[key_];
    slot = std::move(value);
    return &slot;
  }

  const std::vector<NullKind>& nulls_;
  std::size_t next_null_ = 0;
  Json root_;
  std::vector<Json*> stack_;
  std::string key_;
  std::size_t error_position_ = 0;
  std::string error_message_;
  bool too_deep_ = false;
};

// ---- Typed field access -----------------------------------------------------

/// Short description of a value for messages: "a string (\"abc\")".
std::string Describe(const Json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::string("a number (") +
           (std::isnan(d) ? "NaN"
            : d > 0       ? "Infinity"
                          : "-Infinity") +
           ")";
  }
  std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 40) text = Excerpt(text, 40);
  const std::string type = v.type_name();
  const bool vowel = type == "object" || type == "array";
  return std::string(vowel ? "an " : "a ") + type + " (" + text + ")";
}

/// Context values as text: strings as they are, non-finite numbers by
/// their token, everything else as compact JSON.
std::string ContextText(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity";
  }
  return v.dump();
}

class EntryReader {
 public:
  EntryReader(const Json& entry, std::string path, const std::string& source)
      : entry_(entry), path_(std::move(path)), source_(source) {}

  const Json* Find(const char* key) const {
    const auto it = entry_.find(key);
    return it == entry_.end() ? nullptr : &*it;
  }
  [[noreturn]] void Fail(const std::string& key,
                         const std::string& message) const {
    throw ResultsError(source_, path_ + "." + key, message);
  }

  std::string String(const char* key, const std::string& fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (!v->is_string()) Fail(key, "expected a string, got " + Describe(*v));
    return v->get<std::string>();
  }
  /// A name: printed to the terminal and into Markdown tables, so control
  /// characters and invalid UTF-8 are refused.
  std::string Name(const char* key, const std::string& fallback) const {
    std::string text = String(key, fallback);
    if (HasUnsafeCharacters(text)) {
      Fail(key, "expected a name without control characters, in valid UTF-8, got \"" +
                    Excerpt(text) + "\"");
    }
    return text;
  }
  /// Free text (a message): control characters and invalid UTF-8 escaped.
  std::string Message(const char* key) const {
    const std::string text = String(key, "");
    return HasUnsafeCharacters(text) ? Excerpt(text, 4096) : text;
  }
  bool Bool(const char* key, bool fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (!v->is_boolean())
      Fail(key, "expected true or false, got " + Describe(*v));
    return v->get<bool>();
  }
  long Integer(const char* key, long fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (v->is_number_integer()) return v->get<long>();
    if (v->is_number_float()) {
      const double d = v->get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 1e15) {
        return static_cast<long>(d);
      }
    }
    Fail(key, "expected an integer, got " + Describe(*v));
  }
  double Number(const std::string& key, double fallback) const {
    const auto it = entry_.find(key);
    if (it == entry_.end()) return fallback;
    return NumberValue(*it, key);
  }
  double NumberValue(const Json& v, const std::string& key) const {
    if (v.is_null()) return kNaN;
    if (v.is_number()) return v.get<double>();
    Fail(key,
         "expected a number (NaN, Infinity, -Infinity or null allowed), "
         "got " +
             Describe(v));
  }

 private:
  const Json& entry_;
  std::string path_;
  const std::string& source_;
};

// The fixed fields Google Benchmark 1.7.1 writes in a benchmark entry
// (json_reporter.cc); every other key is a user counter.
const std::set<std::string>& KnownFields() {
  static const std::set<std::string> fields = {"name",
                                               "family_index",
                                               "per_family_instance_index",
                                               "run_name",
                                               "run_type",
                                               "repetitions",
                                               "repetition_index",
                                               "threads",
                                               "aggregate_name",
                                               "aggregate_unit",
                                               "error_occurred",
                                               "error_message",
                                               "iterations",
                                               "real_time",
                                               "cpu_time",
                                               "time_unit",
                                               "label",
                                               "big_o",
                                               "cpu_coefficient",
                                               "real_coefficient",
                                               "rms",
                                               "allocs_per_iter",
                                               "max_bytes_used"};
  return fields;
}

double SecondsPerUnit(const std::string& unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  return 0;
}

BenchmarkEntry ReadEntry(const Json& j, const std::string& path,
                         const std::string& source) {
  if (!j.is_object()) {
    throw ResultsError(
        source, path,
        "expected a benchmark entry (an object), got " + Describe(j));
  }
  const EntryReader r(j, path, source);
  BenchmarkEntry e;
  const Json* name = r.Find("name");
  if (name == nullptr) r.Fail("name", "missing; every entry needs a name");
  e.name = r.Name("name", "");
  e.run_type = r.Name("run_type", "iteration");
  if (e.run_type != "iteration" && e.run_type != "aggregate") {
    r.Fail("run_type", "expected \"iteration\" or \"aggregate\", got \"" +
                           Excerpt(e.run_type) + "\"");
  }
  e.aggregate_name = r.Name("aggregate_name", "");
  r.String("aggregate_unit", "");
  r.String("big_o", "");
  std::string default_run_name = e.name;
  const std::string suffix = "_" + e.aggregate_name;
  if (e.is_aggregate() && !e.aggregate_name.empty() &&
      e.name.size() > suffix.size() &&
      e.name.compare(e.name.size() - suffix.size(), suffix.size(), suffix) ==
          0) {
    default_run_name = e.name.substr(0, e.name.size() - suffix.size());
  }
  e.run_name = r.Name("run_name", default_run_name);
  e.base_name = StripBenchmarkSuffixes(e.run_name);
  r.Integer("family_index", 0);
  r.Integer("per_family_instance_index", 0);
  r.Integer("threads", 1);
  e.repetitions = static_cast<int>(r.Integer("repetitions", 1));
  e.repetition_index = static_cast<int>(r.Integer("repetition_index", -1));
  e.error_occurred = r.Bool("error_occurred", false);
  e.error_message = r.Message("error_message");
  e.label = r.Message("label");
  e.iterations = r.Number("iterations", 0);
  e.real_time = r.Number("real_time", kNaN);
  e.cpu_time = r.Number("cpu_time", kNaN);
  for (const char* key : {"cpu_coefficient", "real_coefficient", "rms",
                          "allocs_per_iter", "max_bytes_used"}) {
    r.Number(key, 0);
  }
  e.time_unit = r.String("time_unit", "ns");
  const double scale = SecondsPerUnit(e.time_unit);
  if (scale == 0) {
    r.Fail("time_unit", "expected \"ns\", \"us\", \"ms\" or \"s\", got \"" +
                            Excerpt(e.time_unit) + "\"");
  }
  e.real_time_s = e.real_time * scale;
  e.cpu_time_s = e.cpu_time * scale;

  for (const auto& [key, value] : j.items()) {
    const auto mark = key.find(kDuplicateMark);
    if (mark == std::string::npos) {
      if (KnownFields().count(key) == 0) {
        if (HasUnsafeCharacters(key)) {
          r.Fail(Excerpt(key), "expected counter names without control characters");
        }
        e.counters[key] = r.NumberValue(value, key);
      }
      continue;
    }
    r.Fail(Excerpt(key.substr(0, mark)),
           "appears more than once (expected every key once; a counter must "
           "not be named like a Google Benchmark field)");
  }
  return e;
}

}  // namespace

double BenchmarkEntry::Counter(const std::string& key, double fallback) const {
  const auto it = counters.find(key);
  return it == counters.end() ? fallback : it->second;
}

std::string BenchmarkResults::Context(const std::string& key,
                                      const std::string& fallback) const {
  const auto it = context.find(key);
  return it == context.end() ? fallback : it->second;
}

std::vector<std::string> BenchmarkResults::BaseNames() const {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const BenchmarkEntry& e : entries) {
    if (seen.insert(e.base_name).second) names.push_back(e.base_name);
  }
  return names;
}

std::vector<const BenchmarkEntry*> BenchmarkResults::Repetitions(
    const std::string& base_name) const {
  std::vector<const BenchmarkEntry*> out;
  for (const BenchmarkEntry& e : entries) {
    if (!e.is_aggregate() && e.base_name == base_name) out.push_back(&e);
  }
  return out;
}

const BenchmarkEntry* BenchmarkResults::Aggregate(
    const std::string& base_name, const std::string& aggregate_name) const {
  for (const BenchmarkEntry& e : entries) {
    if (e.is_aggregate() && e.base_name == base_name &&
        e.aggregate_name == aggregate_name) {
      return &e;
    }
  }
  return nullptr;
}

BenchmarkResults ParseBenchmarkResults(const std::string& text,
                                       const std::string& source) {
  const RewrittenText rewritten = RewriteNonFinite(text);
  DomBuilder builder(rewritten.nulls);
  const bool parsed = Json::sax_parse(rewritten.text, &builder);
  if (builder.too_deep()) {
    throw ResultsError(source, "",
                       "nested deeper than " + std::to_string(kMaxDepth) +
                           " levels; expected a Google Benchmark JSON results file");
  }
  if (!parsed) {
    const std::size_t at = OriginalOffset(rewritten, builder.error_position());
    // The library reports the byte after the offending one (1-based).
    throw ResultsError(
        source, "",
        "not JSON (" + builder.error_message() + ") at " +
            LineAndColumn(text, at > 0 ? at - 1 : 0) +
            "; expected a Google Benchmark JSON results file (bare NaN, "
            "Infinity and -Infinity are accepted)");
  }
  const Json& root = builder.root();
  if (!root.is_object()) {
    throw ResultsError(source, "",
                       "expected a JSON object with \"context\" and "
                       "\"benchmarks\" (Google Benchmark JSON output), got " +
                           Describe(root));
  }
  BenchmarkResults results;
  results.source = source;
  const auto context = root.find("context");
  if (context != root.end()) {
    if (!context->is_object()) {
      throw ResultsError(source, "context",
                         "expected an object, got " + Describe(*context));
    }
    for (const auto& [key, value] : context->items()) {
      const auto mark = key.find(kDuplicateMark);
      if (mark != std::string::npos) {
        throw ResultsError(source, "context." + Excerpt(key.substr(0, mark)),
                           "appears more than once (expected every key once)");
      }
      const std::string text = ContextText(value);
      results.context[Excerpt(key, 200)] =
          HasUnsafeCharacters(text) ? Excerpt(text, 4096) : text;
    }
  }
  const auto benchmarks = root.find("benchmarks");
  if (benchmarks == root.end()) {
    throw ResultsError(source, "benchmarks",
                       "missing; expected an array of benchmark entries "
                       "(Google Benchmark JSON output)");
  }
  if (!benchmarks->is_array()) {
    throw ResultsError(
        source, "benchmarks",
        "expected an array of benchmark entries, got " + Describe(*benchmarks));
  }
  if (benchmarks->empty()) {
    throw ResultsError(source, "benchmarks",
                       "empty; expected the benchmark entries of a Google Benchmark run");
  }
  // A repeated entry (same name, type and repetition) would be gated only
  // once, so a regressed copy could pass: refuse it.
  std::map<std::tuple<std::string, std::string, std::string, int>, std::size_t> first_seen;
  for (std::size_t i = 0; i < benchmarks->size(); ++i) {
    const std::string path = "benchmarks[" + std::to_string(i) + "]";
    BenchmarkEntry entry = ReadEntry((*benchmarks)[i], path, source);
    const auto key = std::make_tuple(entry.name, entry.run_type, entry.aggregate_name,
                                     entry.repetition_index);
    // Without a repetition_index (hand-made files) entries of one name are
    // that benchmark's repetitions, in order.
    const auto [it, inserted] = entry.repetition_index >= 0
                                    ? first_seen.emplace(key, i)
                                    : std::make_pair(first_seen.end(), true);
    if (!inserted) {
      throw ResultsError(source, path + ".name",
                         "\"" + Excerpt(entry.name) + "\" (repetition " +
                             std::to_string(entry.repetition_index) +
                             ") appears again; it is already benchmarks[" +
                             std::to_string(it->second) +
                             "] (expected each benchmark repetition once)");
    }
    results.entries.push_back(std::move(entry));
  }
  return results;
}

BenchmarkResults LoadBenchmarkResults(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ResultsError(path, "",
                       "is a folder; expected a Google Benchmark JSON "
                       "results file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ResultsError(path, "",
                       std::string("cannot open: ") + std::strerror(errno) +
                           "; expected a Google Benchmark JSON results file");
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ResultsError(path, "", "cannot read the file");
  }
  return ParseBenchmarkResults(text.str(), path);
}

namespace {

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// A decimal number as Google Benchmark prints it in min_time (e.g. "0.050",
// "1e-2"), optionally with the "s"/"x" suffix of later versions.
bool IsNumberText(std::string s) {
  if (!s.empty() && (s.back() == 's' || s.back() == 'x')) s.pop_back();
  if (s.empty()) return false;
  bool digit = false;
  for (char c : s) {
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if (c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') {
      return false;
    }
  }
  return digit;
}

bool StartsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// One "/..." component that Google Benchmark appends for a run option.
bool IsOptionComponent(const std::string& c) {
  if (c == "manual_time" || c == "real_time" || c == "process_time") {
    return true;
  }
  for (const char* prefix : {"iterations:", "repeats:", "threads:"}) {
    if (StartsWith(c, prefix)) return AllDigits(c.substr(std::strlen(prefix)));
  }
  for (const char* prefix : {"min_time:", "min_warmup_time:"}) {
    if (StartsWith(c, prefix)) {
      return IsNumberText(c.substr(std::strlen(prefix)));
    }
  }
  return false;
}

}  // namespace

std::string StripBenchmarkSuffixes(const std::string& run_name) {
  std::string base = run_name;
  for (;;) {
    const auto slash = base.rfind('/');
    if (slash == std::string::npos) break;
    if (!IsOptionComponent(base.substr(slash + 1))) break;
    base.erase(slash);
  }
  return base;
}

}  // namespace herdbench::results
