#include <herdbench/solvers/solver_registry.h>

#include <deque>
#include <mutex>
#include <stdexcept>

#include <herdbench/solvers/builtin_backends.h>
#include <herdbench/solvers/unavailable_root_solver.h>

namespace herdbench {
namespace {

/// The registry's state: built-in descriptors first, then copies of the
/// registered ones (a deque: their addresses never change).
struct Registry {
  std::mutex mutex;
  std::vector<const BackendDescriptor*> backends;
  std::vector<std::string> names;
  std::deque<BackendDescriptor> registered;

  Registry() {
    for (const BackendDescriptor* d : BuiltInBackends()) {
      backends.push_back(d);
      names.emplace_back(d->name);
    }
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

void RegisterRootSolver(const BackendDescriptor& descriptor) {
  if (descriptor.name.empty()) {
    throw std::invalid_argument("RegisterRootSolver: the backend has no name");
  }
  if (descriptor.make_solver == nullptr) {
    throw std::invalid_argument("RegisterRootSolver: backend '" +
                                std::string(descriptor.name) +
                                "' has no make_solver factory");
  }
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const BackendDescriptor* d : r.backends) {
    if (d->name == descriptor.name) {
      throw std::invalid_argument(
          "RegisterRootSolver: a backend named '" +
          std::string(descriptor.name) +
          "' is already registered (names must be unique)");
    }
  }
  r.registered.push_back(descriptor);
  r.backends.push_back(&r.registered.back());
  r.names.emplace_back(descriptor.name);
}

std::vector<const BackendDescriptor*> RegisteredBackends() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.backends;
}

const BackendDescriptor* FindBackend(std::string_view name) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const BackendDescriptor* d : r.backends) {
    if (d->name == name) return d;
  }
  return nullptr;
}

const std::vector<std::string>& RegisteredSolverNames() {
  return TheRegistry().names;
}

std::unique_ptr<RootSolver> MakeRootSolver(std::string_view name) {
  const BackendDescriptor* d = FindBackend(name);
  if (d == nullptr) return nullptr;
  if (!d->available()) return std::make_unique<UnavailableRootSolver>(*d);
  return d->make_solver();
}

std::unique_ptr<RootSolver> MakeRootSolverOrThrow(std::string_view name) {
  auto solver = MakeRootSolver(name);
  if (solver) return solver;
  std::string list;
  for (const auto& n : RegisteredSolverNames()) {
    list += (list.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown solver '" + std::string(name) +
                              "' (known: " + list + ")");
}

}  // namespace herdbench
