#pragma once

// Where the values of a Google Benchmark JSON text begin and end, found
// without parsing them.
//
// Google Benchmark writes non-finite doubles as bare NaN / Infinity tokens
// and may repeat a key, which a JSON library would refuse or collapse. Code
// that must keep a results file as written (the shard merge copies entries,
// the gate inserts its instruction entries) finds the spans of the values it
// needs with this scanner and copies or edits the text around them. Strings
// are skipped with their escapes; containers are matched bracket by
// bracket; any other value (number, true/false/null, a bare token) runs up
// to the next delimiter. Nothing is validated beyond that: check a file with
// the results reader first when it must be well formed.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace herdbench::results {

/// The text is not shaped as expected; what() is the bare problem (for
/// example "unbalanced brackets"), for the caller to prefix with its source.
class RawJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value's characters: [begin, end).
struct JsonSpan {
  std::size_t begin = 0, end = 0;
};

/// A member of an object: its raw key (as written between the quotes, escapes
/// kept) and its value.
struct JsonMember {
  std::string key;
  JsonSpan value;
};

/// An object as scanned: its members in the order written (repeated keys
/// kept) and the position of its closing brace.
struct JsonObjectSpan {
  std::vector<JsonMember> members;
  std::size_t close = 0;

  /// The first member named `key`, or nullptr. The pointer points into
  /// this object, so a temporary one cannot be asked.
  const JsonMember* Find(std::string_view key) const&;
  const JsonMember* Find(std::string_view key) const&& = delete;
};

/// Scans one text; the text must outlive the scanner. Every function throws
/// RawJsonError when the text does not have the shape it expects.
class RawJsonScanner {
 public:
  explicit RawJsonScanner(const std::string& text) : text_(text) {}

  /// The first position at or after `i` that is not JSON white space.
  std::size_t SkipSpace(std::size_t i) const;

  /// One past the end of the value starting at `i` (an empty scalar is an
  /// error).
  std::size_t ValueEnd(std::size_t i) const;

  /// The object starting at the first non-space character at or after `i`.
  JsonObjectSpan Object(std::size_t i) const;

  /// The elements of the array `array` (which must start with '[').
  std::vector<JsonSpan> ArrayElements(const JsonSpan& array) const;

  /// Where text goes to follow the last element of the container `value`
  /// (after its last non-space character before the closing bracket), and
  /// whether the container is empty.
  std::size_t InsertionPoint(const JsonSpan& value, bool& empty) const;

  /// The characters of `span`.
  std::string_view Text(const JsonSpan& span) const {
    return std::string_view(text_).substr(span.begin, span.end - span.begin);
  }

 private:
  std::size_t StringEnd(std::size_t i) const;

  const std::string& text_;
};

}  // namespace herdbench::results
