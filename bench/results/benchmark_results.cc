// Placeholder: the parser lands with the compare work.
#include "bench/results/benchmark_results.h"

namespace herdbench::results {

ResultsError::ResultsError(std::string file, std::string field,
                           std::string message)
    : std::runtime_error(file + ": " +
                         (field.empty() ? "" : "field '" + field + "': ") +
                         message),
      file_(std::move(file)),
      field_(std::move(field)) {}

}  // namespace herdbench::results
