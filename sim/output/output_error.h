#pragma once

#include <stdexcept>

namespace herdbench {

/// An output that could not be written: names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace herdbench
