#include "allocation_counter.hpp"

#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TACTUS_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define TACTUS_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef TACTUS_COUNT_ALLOCATIONS
#define TACTUS_COUNT_ALLOCATIONS 1
#endif

namespace {
thread_local bool counting = false;
thread_local std::size_t count = 0;
}  // namespace

#if TACTUS_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  if (counting) ++count;
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  if (counting) ++count;
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  if (counting) ++count;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  if (counting) ++count;
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  if (counting) ++count;
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  if (counting) ++count;
  *out = __libc_memalign(a, n);
  return *out == nullptr && n != 0 ? 12 /* ENOMEM */ : 0;
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace tactus::test {

bool AllocationCounter::available() { return TACTUS_COUNT_ALLOCATIONS != 0; }

void AllocationCounter::start() {
  count = 0;
  counting = true;
}

std::size_t AllocationCounter::stop() {
  counting = false;
  return count;
}

}  // namespace tactus::test
