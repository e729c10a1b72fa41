#include <herdbench/solvers/backend_descriptor.h>

namespace herdbench {

std::string BackendDescriptor::HowToEnable() const {
  if (available()) return "";
  return "reconfigure with -D" + std::string(cmake_option) + "=ON";
}

std::string BackendDescriptor::LibraryVersion() const {
  if (version != nullptr) return version();
  return "not built (" + std::string(cmake_option) + "=OFF)";
}

}  // namespace herdbench
