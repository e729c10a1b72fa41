#pragma once

// Counts heap allocations made by the current thread inside a scope.
//
// allocation_counter.cc replaces malloc, calloc, realloc, free and the
// aligned allocators with definitions that forward to glibc's __libc_*
// entry points and count while a thread_local flag is on. operator new in
// libstdc++ calls malloc, and the executable's definitions interpose the C
// library's for every shared library too (libceres, libnlopt, ...), so
// allocations anywhere in the process on this thread are seen.
//
// Under sanitizers (HERDBENCH_SANITIZED) the sanitizer runtime owns malloc,
// nothing is replaced and AllocationCountingAvailable() is false: tests
// should GTEST_SKIP.

namespace herdbench::testing {

/// True when the malloc replacement is compiled in.
bool AllocationCountingAvailable();

/// Counts allocations (malloc, calloc, realloc, aligned allocations, hence
/// operator new) on this thread from construction until Stop() or
/// destruction. Scopes do not nest: an inner counter stops the outer one.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Stops counting (idempotent); count() keeps its value.
  void Stop();
  /// Allocations counted so far (0 when counting is unavailable).
  long count() const;

 private:
  bool running_ = true;
  long stopped_count_ = 0;
};

}  // namespace herdbench::testing
