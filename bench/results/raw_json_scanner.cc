#include "bench/results/raw_json_scanner.h"

namespace herdbench::results {
namespace {

bool IsJsonSpace(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

bool IsDelimiter(char c) {
  return c == ',' || c == '}' || c == ']' || IsJsonSpace(c);
}

[[noreturn]] void Fail(const std::string& what) {
  throw RawJsonError(what);
}

}  // namespace

const JsonMember* JsonObjectSpan::Find(std::string_view key) const& {
  for (const JsonMember& member : members) {
    if (member.key == key) return &member;
  }
  return nullptr;
}

std::size_t RawJsonScanner::SkipSpace(std::size_t i) const {
  while (i < text_.size() && IsJsonSpace(text_[i])) ++i;
  return i;
}

std::size_t RawJsonScanner::StringEnd(std::size_t i) const {
  for (++i; i < text_.size(); ++i) {
    if (text_[i] == '\\') {
      ++i;
    } else if (text_[i] == '"') {
      return i + 1;
    }
  }
  Fail("unterminated string");
}

std::size_t RawJsonScanner::ValueEnd(std::size_t i) const {
  if (i >= text_.size()) Fail("value expected at the end of the text");
  if (text_[i] == '"') return StringEnd(i);
  if (text_[i] == '{' || text_[i] == '[') {
    int depth = 0;
    for (; i < text_.size(); ++i) {
      const char c = text_[i];
      if (c == '"') {
        i = StringEnd(i) - 1;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if (c == '}' || c == ']') {
        if (--depth == 0) return i + 1;
      }
    }
    Fail("unbalanced brackets");
  }
  const std::size_t start = i;
  while (i < text_.size() && !IsDelimiter(text_[i])) ++i;
  if (i == start) Fail("value expected at offset " + std::to_string(i));
  return i;
}

JsonObjectSpan RawJsonScanner::Object(std::size_t i) const {
  JsonObjectSpan object;
  i = SkipSpace(i);
  if (i >= text_.size() || text_[i] != '{') Fail("expected a JSON object");
  i = SkipSpace(i + 1);
  if (i < text_.size() && text_[i] == '}') {
    object.close = i;
    return object;
  }
  while (true) {
    if (i >= text_.size() || text_[i] != '"') Fail("expected a key");
    const std::size_t key_end = StringEnd(i);
    JsonMember member;
    member.key = text_.substr(i + 1, key_end - i - 2);
    i = SkipSpace(key_end);
    if (i >= text_.size() || text_[i] != ':') Fail("expected ':'");
    member.value.begin = SkipSpace(i + 1);
    member.value.end = ValueEnd(member.value.begin);
    i = SkipSpace(member.value.end);
    object.members.push_back(std::move(member));
    if (i < text_.size() && text_[i] == ',') {
      i = SkipSpace(i + 1);
    } else if (i < text_.size() && text_[i] == '}') {
      object.close = i;
      return object;
    } else {
      Fail("expected ',' or '}'");
    }
  }
}

std::vector<JsonSpan> RawJsonScanner::ArrayElements(
    const JsonSpan& array) const {
  if (array.begin >= text_.size() || text_[array.begin] != '[') {
    Fail("expected an array");
  }
  std::vector<JsonSpan> elements;
  std::size_t i = SkipSpace(array.begin + 1);
  const std::size_t close = array.end - 1;
  while (i < close) {
    const std::size_t end = ValueEnd(i);
    elements.push_back({i, end});
    i = SkipSpace(end);
    if (i < close && text_[i] == ',') {
      i = SkipSpace(i + 1);
    } else if (i != close) {
      Fail("expected ',' or ']'");
    }
  }
  return elements;
}

std::size_t RawJsonScanner::InsertionPoint(const JsonSpan& value,
                                           bool& empty) const {
  std::size_t i = value.end - 1;  // the closing bracket
  while (i > value.begin && IsJsonSpace(text_[i - 1])) --i;
  empty = i == value.begin + 1;
  return i;
}

}  // namespace herdbench::results
