#include "bench/gate/callgrind_output.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace herdbench::gate {
namespace {

std::vector<std::string> Fields(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

bool StartsWith(const std::string& line, const char* prefix) {
  return line.rfind(prefix, 0) == 0;
}

// The value in column `index` of a "totals:"/"summary:" line's numbers.
bool ColumnValue(const std::string& numbers, std::size_t index,
                 std::uint64_t& value) {
  const std::vector<std::string> fields = Fields(numbers);
  if (index >= fields.size()) return false;
  const std::string& f = fields[index];
  if (f.empty() || f.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  try {
    value = std::stoull(f);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace

std::uint64_t ParseCallgrindInstructionTotal(const std::string& text,
                                             const std::string& source) {
  std::istringstream in(text);
  bool have_events = false;
  std::size_t ir_index = 0;
  std::uint64_t totals = 0, summaries = 0;
  bool have_totals = false, have_summary = false;
  for (std::string line; std::getline(in, line);) {
    if (StartsWith(line, "events:")) {
      const std::vector<std::string> events = Fields(line.substr(7));
      std::size_t i = 0;
      while (i < events.size() && events[i] != "Ir") ++i;
      if (i == events.size()) {
        throw CallgrindOutputError(source +
                                   ": callgrind output does not count Ir "
                                   "(events: " +
                                   line.substr(7) + ")");
      }
      have_events = true;
      ir_index = i;
    } else if (StartsWith(line, "totals:") || StartsWith(line, "summary:")) {
      const bool is_totals = line[0] == 't';
      if (!have_events) {
        throw CallgrindOutputError(source + ": '" + line +
                                   "' before any 'events:' line");
      }
      std::uint64_t value = 0;
      if (!ColumnValue(line.substr(is_totals ? 7 : 8), ir_index, value)) {
        throw CallgrindOutputError(source + ": unreadable line '" + line + "'");
      }
      (is_totals ? totals : summaries) += value;
      (is_totals ? have_totals : have_summary) = true;
    }
  }
  if (!have_events) {
    throw CallgrindOutputError(source +
                               ": not a callgrind output (no 'events:' line)");
  }
  if (have_totals) return totals;
  if (have_summary) return summaries;
  throw CallgrindOutputError(source +
                             ": callgrind output has no totals or summary");
}

std::uint64_t ReadCallgrindInstructionTotal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw CallgrindOutputError(path + ": cannot read the callgrind output");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseCallgrindInstructionTotal(text.str(), path);
}

}  // namespace herdbench::gate
