#include "bench/results/google_benchmark_json.h"

#include <limits>
#include <utility>
#include <vector>

#include "bench/results/benchmark_results.h"
#include "sim/text_safety.h"

namespace herdbench::results {
namespace {

using Json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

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

}  // namespace

Json ParseGoogleBenchmarkJson(const std::string& text,
                              const std::string& source) {
  const RewrittenText rewritten = RewriteNonFinite(text);
  DomBuilder builder(rewritten.nulls);
  const bool parsed = Json::sax_parse(rewritten.text, &builder);
  if (builder.too_deep()) {
    throw ResultsError(
        source, "",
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
  return std::move(builder.root());
}

}  // namespace herdbench::results
