#include "bench/results/google_benchmark_json.h"

#include <cstring>
#include <deque>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

#include "bench/results/benchmark_results.h"
#include <herdbench/sim/text/json_input.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::results {
namespace {

using Json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Non-finite tokens ------------------------------------------------------

/// What one `null` token of the rewritten text stood for.
enum class NullKind { kNull, kNaN, kPositiveInfinity, kNegativeInfinity };

bool HasAt(const std::string& s, std::size_t i, const char* token) {
  return s.compare(i, std::strlen(token), token) == 0;
}

/// The text as the JSON parser reads it: NaN, -NaN, Infinity and -Infinity
/// outside strings become null, produced one character at a time (no copy
/// of the text). Records, per null token in order, what it stood for (the
/// builder takes them in turn) and where the rewritten offsets shift.
class Rewriter {
 public:
  explicit Rewriter(const std::string& in) : in_(in) { Produce(); }

  bool done() const { return done_; }
  char current() const { return current_; }
  void Advance() { Produce(); }

  /// What the next null token the builder sees stood for.
  NullKind TakeNull() {
    if (nulls_.empty()) return NullKind::kNull;
    const NullKind kind = nulls_.front();
    nulls_.pop_front();
    return kind;
  }

  /// Maps an offset of the rewritten text back to the original text.
  std::size_t OriginalOffset(std::size_t offset) const {
    long shift = 0;
    for (const auto& [end, s] : shifts_) {
      if (end > offset) break;
      shift = s;
    }
    return static_cast<std::size_t>(static_cast<long>(offset) + shift);
  }

 private:
  void Emit(char c) {
    current_ = c;
    ++produced_;
  }

  void Produce() {
    if (replacement_left_ > 0) {
      Emit(kNull[4 - replacement_left_]);
      --replacement_left_;
      return;
    }
    if (pos_ >= in_.size()) {
      done_ = true;
      return;
    }
    const char c = in_[pos_];
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
      } else if (c == '\\') {
        escaped_ = true;
      } else if (c == '"') {
        in_string_ = false;
      }
      ++pos_;
      Emit(c);
      return;
    }
    if (c == '"') in_string_ = true;
    struct Token {
      const char* text;
      NullKind kind;
    };
    static constexpr Token kTokens[] = {
        {"-Infinity", NullKind::kNegativeInfinity},
        {"Infinity", NullKind::kPositiveInfinity},
        {"-NaN", NullKind::kNaN},
        {"NaN", NullKind::kNaN},
        {"null", NullKind::kNull},
    };
    for (const Token& token : kTokens) {
      if (!HasAt(in_, pos_, token.text)) continue;
      const std::size_t length = std::strlen(token.text);
      nulls_.push_back(token.kind);
      if (length != 4) {
        shift_ += static_cast<long>(length) - 4;
        // The replacement ends 4 characters after its first one.
        shifts_.emplace_back(produced_ + 4, shift_);
      }
      pos_ += length;
      Emit(kNull[0]);
      replacement_left_ = 3;
      return;
    }
    ++pos_;
    Emit(c);
  }

  static constexpr char kNull[] = "null";
  const std::string& in_;
  std::size_t pos_ = 0;       // next character of in_ to read
  std::size_t produced_ = 0;  // characters of the rewritten text so far
  char current_ = 0;
  bool done_ = false, in_string_ = false, escaped_ = false;
  int replacement_left_ = 0;  // characters of "null" still to produce
  long shift_ = 0;
  std::deque<NullKind> nulls_;
  /// (offset in the rewritten text just after a replacement, original
  /// offset minus rewritten offset from there on), in increasing order.
  std::vector<std::pair<std::size_t, long>> shifts_;
};

/// An input iterator over a Rewriter, for nlohmann::json::sax_parse. A
/// default-constructed one is the end.
class RewrittenIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  RewrittenIterator() = default;
  explicit RewrittenIterator(Rewriter* r) : r_(r) {}
  char operator*() const { return r_->current(); }
  RewrittenIterator& operator++() {
    r_->Advance();
    return *this;
  }
  bool operator==(const RewrittenIterator& o) const {
    return at_end() == o.at_end();
  }
  bool operator!=(const RewrittenIterator& o) const { return !(*this == o); }

 private:
  bool at_end() const { return r_ == nullptr || r_->done(); }
  Rewriter* r_ = nullptr;
};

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
/// Each finished element of the top-level "benchmarks" array goes to the
/// sink (when there is one) and is left as null in the document, so that
/// the document never holds more than one entry.
class DomBuilder : public nlohmann::json_sax<Json> {
 public:
  DomBuilder(Rewriter& rewriter, const EntrySink& sink)
      : rewriter_(rewriter), sink_(sink) {}

  Json& root() { return root_; }
  std::size_t error_position() const { return error_position_; }
  const std::string& error_message() const { return error_message_; }

  bool null() override {
    switch (rewriter_.TakeNull()) {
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
    Close();
    return true;
  }
  bool start_array(std::size_t) override {
    if (stack_.size() >= kMaxDepth) return TooDeep();
    const bool entries = stack_.size() == 1 && key_ == "benchmarks";
    stack_.push_back(Put(Json::array()));
    if (entries) entries_ = stack_.back();
    return true;
  }
  bool end_array() override {
    Close();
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

  // Closes the innermost container; a finished entry goes to the sink.
  void Close() {
    Json* closed = stack_.back();
    stack_.pop_back();
    if (sink_ && !stack_.empty() && stack_.back() == entries_) {
      Json entry = std::move(*closed);
      *closed = nullptr;
      sink_(std::move(entry), entries_->size() - 1);
    }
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
      if (sink_ && &top == entries_ && !value.is_structured()) {
        // A scalar entry is finished at once (and refused by the reader).
        top.push_back(nullptr);
        sink_(std::move(value), top.size() - 1);
        return &top.back();
      }
      top.push_back(std::move(value));
      return &top.back();
    }
    Json& slot = top[key_];
    slot = std::move(value);
    return &slot;
  }

  Rewriter& rewriter_;
  const EntrySink& sink_;
  Json* entries_ = nullptr;  // the top-level "benchmarks" array
  Json root_;
  std::vector<Json*> stack_;
  std::string key_;
  std::size_t error_position_ = 0;
  std::string error_message_;
  bool too_deep_ = false;
};

}  // namespace

Json ParseGoogleBenchmarkJson(const std::string& text,
                              const std::string& source,
                              const EntrySink& sink) {
  try {
    CheckJsonText(text, source, kMaxDepth);
  } catch (const JsonInputError& e) {
    throw ResultsError(source, "",
                       e.problem() +
                           "; expected a Google Benchmark JSON "
                           "results file");
  }
  Rewriter rewriter(text);
  DomBuilder builder(rewriter, sink);
  const bool parsed = Json::sax_parse(RewrittenIterator(&rewriter),
                                      RewrittenIterator(), &builder);
  if (builder.too_deep()) {
    throw ResultsError(
        source, "",
        "nested deeper than " + std::to_string(kMaxDepth) +
            " levels; expected a Google Benchmark JSON results file");
  }
  if (!parsed) {
    const std::size_t at = rewriter.OriginalOffset(builder.error_position());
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
