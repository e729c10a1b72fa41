#include "bench/gate/instruction_results.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "bench/benchmark_names.h"
#include "bench/results/raw_json_scanner.h"
#include <herdbench/sim/text/json_input.h>
#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::gate {
namespace {

using results::JsonObjectSpan;
using results::JsonSpan;
using results::RawJsonError;
using results::RawJsonScanner;

[[noreturn]] void Fail(const std::string& source, const std::string& message) {
  throw ResultsShapeError(source +
                          ": not a Google Benchmark results file: " + message);
}

// The member `key` of `object`, which must be an object ('{') or an array
// ('[') as `opener` says.
const JsonSpan& FindContainer(const std::string& text,
                              const JsonObjectSpan& object,
                              const std::string& key, char opener,
                              const std::string& source) {
  const char* what = opener == '{' ? "an object" : "an array";
  const results::JsonMember* member = object.Find(key);
  if (member == nullptr) {
    Fail(source, "no \"" + key + "\" " + (opener == '{' ? "object" : "array"));
  }
  if (text[member->value.begin] != opener) {
    Fail(source, "\"" + key + "\" is not " + what);
  }
  return member->value;
}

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
      {bench_names::counter::kInstructions, std::to_string(c.instructions)},
      {metrics::CounterName(metrics::Metric::kSolves),
       std::to_string(c.solves)},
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
  bool ctx_empty = false, bench_empty = false;
  std::size_t ctx_at = 0, bench_at = 0;
  try {
    const RawJsonScanner scan(results_json);
    const std::size_t open = scan.SkipSpace(0);
    if (open >= results_json.size() || results_json[open] != '{') {
      Fail(source, "the text is not a JSON object");
    }
    const JsonObjectSpan top = scan.Object(open);
    const JsonSpan& ctx =
        FindContainer(results_json, top, "context", '{', source);
    const JsonSpan& benchmarks =
        FindContainer(results_json, top, "benchmarks", '[', source);
    const JsonObjectSpan ctx_object = scan.Object(ctx.begin);
    for (const auto& [key, value] : context) {
      if (ctx_object.Find(key) != nullptr) {
        Fail(source, "context already has \"" + key + "\"");
      }
    }
    ctx_at = scan.InsertionPoint(ctx, ctx_empty);
    bench_at = scan.InsertionPoint(benchmarks, bench_empty);
  } catch (const RawJsonError& e) {
    Fail(source, e.what());
  }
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

std::string ReplaceContextString(const std::string& results_json,
                                 const std::string& source,
                                 const std::string& key,
                                 const std::string& value) {
  JsonSpan old;
  try {
    const RawJsonScanner scan(results_json);
    const JsonObjectSpan top = scan.Object(0);
    const JsonSpan& ctx =
        FindContainer(results_json, top, "context", '{', source);
    const JsonObjectSpan ctx_object = scan.Object(ctx.begin);
    const results::JsonMember* member = ctx_object.Find(key);
    if (member == nullptr) Fail(source, "no context \"" + key + "\"");
    old = member->value;
  } catch (const RawJsonError& e) {
    Fail(source, e.what());
  }
  if (results_json[old.begin] != '"') {
    Fail(source, "context \"" + key + "\" is not a string");
  }
  std::string out = results_json;
  out.replace(old.begin, old.end - old.begin, Quoted(value));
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
  try {
    CheckJsonText(text, source);
  } catch (const JsonInputError& e) {
    fail(e.problem());
  }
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
