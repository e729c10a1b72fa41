#include "bench/gate/instruction_results.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

namespace herdbench::gate {
namespace {

// A member of a JSON object: its raw key (as written between the quotes)
// and where its value starts and ends (one past the last character).
struct Member {
  std::string key;
  std::size_t begin = 0, end = 0;
};

// An object as scanned: its members and the position of its closing brace.
struct ScannedObject {
  std::vector<Member> members;
  std::size_t close = 0;
};

class Scanner {
 public:
  Scanner(const std::string& text, const std::string& source)
      : text_(text), source_(source) {}

  std::size_t SkipSpace(std::size_t i) const {
    while (i < text_.size() &&
           std::isspace(static_cast<unsigned char>(text_[i]))) {
      ++i;
    }
    return i;
  }

  // `i` at an opening quote; returns the position after the closing one.
  std::size_t SkipString(std::size_t i) const {
    for (++i; i < text_.size(); ++i) {
      if (text_[i] == '\\') {
        ++i;
      } else if (text_[i] == '"') {
        return i + 1;
      }
    }
    Fail("unterminated string");
  }

  // `i` at the start of a value; returns the position after it. Containers
  // are matched bracket by bracket (strings skipped); anything else (a
  // number, true/false/null, a bare NaN token) runs up to the next
  // delimiter.
  std::size_t SkipValue(std::size_t i) const {
    if (i >= text_.size()) Fail("value expected at the end of the text");
    if (text_[i] == '"') return SkipString(i);
    if (text_[i] == '{' || text_[i] == '[') {
      int depth = 0;
      for (; i < text_.size(); ++i) {
        const char c = text_[i];
        if (c == '"') {
          i = SkipString(i) - 1;
        } else if (c == '{' || c == '[') {
          ++depth;
        } else if (c == '}' || c == ']') {
          if (--depth == 0) return i + 1;
        }
      }
      Fail("unbalanced brackets");
    }
    const std::size_t start = i;
    while (i < text_.size() && text_[i] != ',' && text_[i] != '}' &&
           text_[i] != ']' &&
           !std::isspace(static_cast<unsigned char>(text_[i]))) {
      ++i;
    }
    if (i == start) Fail("value expected at offset " + std::to_string(i));
    return i;
  }

  // `open` at a '{'.
  ScannedObject ScanObject(std::size_t open) const {
    ScannedObject object;
    std::size_t i = SkipSpace(open + 1);
    if (i < text_.size() && text_[i] == '}') {
      object.close = i;
      return object;
    }
    while (true) {
      if (i >= text_.size() || text_[i] != '"') Fail("object key expected");
      const std::size_t key_end = SkipString(i);
      Member member;
      member.key = text_.substr(i + 1, key_end - i - 2);
      i = SkipSpace(key_end);
      if (i >= text_.size() || text_[i] != ':') Fail("':' expected");
      member.begin = SkipSpace(i + 1);
      member.end = SkipValue(member.begin);
      object.members.push_back(member);
      i = SkipSpace(member.end);
      if (i < text_.size() && text_[i] == ',') {
        i = SkipSpace(i + 1);
      } else if (i < text_.size() && text_[i] == '}') {
        object.close = i;
        return object;
      } else {
        Fail("',' or '}' expected");
      }
    }
  }

  const Member& Find(const ScannedObject& object, const std::string& key,
                     char opener) const {
    for (const Member& m : object.members) {
      if (m.key == key) {
        if (text_[m.begin] != opener) {
          Fail(std::string("\"") + key + "\" is not " +
               (opener == '{' ? "an object" : "an array"));
        }
        return m;
      }
    }
    Fail("no \"" + key + "\" " + (opener == '{' ? "object" : "array"));
  }

  // Where to insert after the last element of the container member `m`,
  // and whether it has none.
  std::size_t InsertionPoint(const Member& m, bool& empty) const {
    std::size_t i = m.end - 1;  // the closing bracket
    while (i > m.begin &&
           std::isspace(static_cast<unsigned char>(text_[i - 1]))) {
      --i;
    }
    empty = i == m.begin + 1;
    return i;
  }

  [[noreturn]] void Fail(const std::string& message) const {
    throw ResultsShapeError(
        source_ + ": not a Google Benchmark results file: " + message);
  }

 private:
  const std::string& text_;
  const std::string& source_;
};

std::string Quoted(const std::string& s) {
  return nlohmann::json(s).dump();
}

// Bare NaN / Infinity / -Infinity outside strings replaced by null.
std::string NullNonFinite(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  auto boundary = [&](std::size_t i) {
    return i >= text.size() ||
           !(std::isalnum(static_cast<unsigned char>(text[i])) ||
             text[i] == '_');
  };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
      i = std::min(i + 1, text.size());
      out.append(text, start, i - start);
      continue;
    }
    bool replaced = false;
    for (const char* token : {"-Infinity", "Infinity", "NaN"}) {
      const std::string t = token;
      if (text.compare(i, t.size(), t) == 0 && boundary(i + t.size()) &&
          (i == 0 || boundary(i - 1))) {
        out += "null";
        i += t.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

}  // namespace

std::string FormatInstructionEntry(const InstructionCount& c) {
  const std::string name = Quoted(kInstructionsPrefix + c.backend);
  const std::pair<const char*, std::string> fields[] = {
      {"name", name},
      {"run_name", name},
      {"run_type", "\"iteration\""},
      {"repetitions", "1"},
      {"repetition_index", "0"},
      {"threads", "1"},
      {"iterations", "1"},
      {"real_time", "0"},
      {"cpu_time", "0"},
      {"time_unit", "\"ns\""},
      {"instructions", std::to_string(c.instructions)},
      {"solves", std::to_string(c.solves)},
  };
  std::string out = "    {";
  const char* separator = "\n";
  for (const auto& [key, value] : fields) {
    out += separator;
    out += "      \"" + std::string(key) + "\": " + value;
    separator = ",\n";
  }
  return out + "\n    }";
}

std::string AppendInstructionResults(
    const std::string& results_json, const std::string& source,
    const ContextEntries& context,
    const std::vector<InstructionCount>& counts) {
  const Scanner scan(results_json, source);
  const std::size_t open = scan.SkipSpace(0);
  if (open >= results_json.size() || results_json[open] != '{') {
    scan.Fail("the text is not a JSON object");
  }
  const ScannedObject top = scan.ScanObject(open);
  const Member& ctx = scan.Find(top, "context", '{');
  const Member& benchmarks = scan.Find(top, "benchmarks", '[');
  const ScannedObject ctx_object = scan.ScanObject(ctx.begin);
  for (const auto& [key, value] : context) {
    for (const Member& m : ctx_object.members) {
      if (m.key == key) scan.Fail("context already has \"" + key + "\"");
    }
  }

  bool ctx_empty = false, bench_empty = false;
  const std::size_t ctx_at = scan.InsertionPoint(ctx, ctx_empty);
  const std::size_t bench_at = scan.InsertionPoint(benchmarks, bench_empty);
  std::string ctx_text, bench_text;
  for (const auto& [key, value] : context) {
    ctx_text += (ctx_empty && ctx_text.empty() ? "\n" : ",\n");
    ctx_text += "    " + Quoted(key) + ": " + Quoted(value);
  }
  for (const InstructionCount& c : counts) {
    bench_text += (bench_empty && bench_text.empty() ? "\n" : ",\n");
    bench_text += FormatInstructionEntry(c);
  }
  // Insert the later position first so the earlier one stays valid.
  std::string out = results_json;
  const bool ctx_first = ctx_at < bench_at;
  const std::size_t first_at = ctx_first ? ctx_at : bench_at;
  const std::size_t second_at = ctx_first ? bench_at : ctx_at;
  out.insert(second_at, ctx_first ? bench_text : ctx_text);
  out.insert(first_at, ctx_first ? ctx_text : bench_text);
  return out;
}

std::string MakeInstructionResults(
    const ContextEntries& context,
    const std::vector<InstructionCount>& counts) {
  const std::string skeleton =
      "{\n  \"context\": {\n  },\n  \"benchmarks\": [\n  ]\n}\n";
  return AppendInstructionResults(skeleton, "(new file)", context, counts);
}

int CheckResultsShape(const std::string& text, const std::string& source) {
  auto fail = [&](const std::string& message) {
    throw ResultsShapeError(source + ": " + message);
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(NullNonFinite(text));
  } catch (const nlohmann::json::parse_error& e) {
    fail(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) fail("not a JSON object");
  if (!j.contains("context") || !j["context"].is_object()) {
    fail("no \"context\" object");
  }
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array()) {
    fail("no \"benchmarks\" array");
  }
  int index = 0;
  for (const auto& entry : j["benchmarks"]) {
    if (!entry.is_object() || !entry.contains("name") ||
        !entry["name"].is_string()) {
      fail("benchmarks[" + std::to_string(index) +
           "] is not an object with a string \"name\"");
    }
    ++index;
  }
  return index;
}

}  // namespace herdbench::gate
