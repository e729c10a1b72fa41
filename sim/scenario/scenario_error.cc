#include <utility>

#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench {
namespace {

std::string ComposeWhat(const std::string& file, const std::string& field,
                        const std::string& message) {
  const std::string where = Excerpt(file, 200);
  if (field.empty()) return where + ": " + message;
  return where + ": field '" + Excerpt(field, 120) + "': " + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, std::string field,
                             std::string message)
    : std::runtime_error(ComposeWhat(file, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace herdbench
