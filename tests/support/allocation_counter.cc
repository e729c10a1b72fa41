#include "tests/support/allocation_counter.h"

#include <cerrno>
#include <cstddef>
#include <cstdlib>

namespace herdbench::testing {
namespace {

// Plain, constant-initialised thread_locals: reading them needs no TLS
// initialiser and no allocation (this code runs inside malloc).
thread_local bool t_counting = false;
thread_local long t_count = 0;

}  // namespace

#ifndef HERDBENCH_SANITIZED

bool AllocationCountingAvailable() { return true; }

namespace detail {
inline void Count() {
  if (t_counting) ++t_count;
}
}  // namespace detail

#else

bool AllocationCountingAvailable() { return false; }

#endif

AllocationCounter::AllocationCounter() {
  t_count = 0;
  t_counting = true;
}

AllocationCounter::~AllocationCounter() { Stop(); }

void AllocationCounter::Stop() {
  if (!running_) return;
  t_counting = false;
  stopped_count_ = t_count;
  running_ = false;
}

long AllocationCounter::count() const {
  return running_ ? t_count : stopped_count_;
}

}  // namespace herdbench::testing

#ifndef HERDBENCH_SANITIZED

// glibc's own allocator entry points (exported by libc.so.6 on every glibc
// version Debian ships).
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void __libc_free(void* pointer);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
}

using herdbench::testing::detail::Count;

// The replacements. Their exception specifications match glibc's
// declarations in <stdlib.h> / <malloc.h> (__THROW is noexcept in C++).
extern "C" {

void* malloc(std::size_t size) noexcept {
  Count();
  return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) noexcept {
  Count();
  return __libc_calloc(count, size);
}

void* realloc(void* pointer, std::size_t size) noexcept {
  Count();
  return __libc_realloc(pointer, size);
}

void free(void* pointer) noexcept { __libc_free(pointer); }

void* memalign(std::size_t alignment, std::size_t size) noexcept {
  Count();
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  Count();
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment,
                   std::size_t size) noexcept {
  Count();
  // posix_memalign's contract: a power of two multiple of sizeof(void*).
  if (alignment == 0 || alignment % sizeof(void*) != 0 ||
      (alignment & (alignment - 1)) != 0) {
    return EINVAL;
  }
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void* reallocarray(void* pointer, std::size_t count,
                   std::size_t size) noexcept {
  if (size != 0 && count > static_cast<std::size_t>(-1) / size) {
    errno = ENOMEM;
    return nullptr;
  }
  return realloc(pointer, count * size);  // counted there
}

void* valloc(std::size_t size) noexcept {
  Count();
  return __libc_valloc(size);
}

void* pvalloc(std::size_t size) noexcept {
  Count();
  return __libc_pvalloc(size);
}

}  // extern "C"

#endif  // HERDBENCH_SANITIZED
