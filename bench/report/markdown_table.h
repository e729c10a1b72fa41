#pragma once

// Markdown table lines for the report's sections.

#include <string>
#include <vector>

namespace herdbench::report {

/// "| a | b |\n".
inline std::string Row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

/// The header row and its "|---|" separator line.
inline std::string Header(const std::vector<std::string>& cells) {
  std::string out = Row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) out += "---|";
  return out + "\n";
}

}  // namespace herdbench::report
