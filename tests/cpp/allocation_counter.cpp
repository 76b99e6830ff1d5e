#include "allocation_counter.hpp"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define TWOWHEEL_COUNT_ALLOCATIONS 1
#endif

namespace {
thread_local std::size_t allocations = 0;
}

#ifdef TWOWHEEL_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

// Every operator new, std::allocator and Eigen::aligned_malloc ends up in one of these.
void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  ++allocations;
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}
#endif

namespace twowheel::testing {

AllocationCounter::AllocationCounter() : start_(allocations) {}
std::size_t AllocationCounter::count() const { return allocations - start_; }
bool AllocationCounter::supported() {
#ifdef TWOWHEEL_COUNT_ALLOCATIONS
  return true;
#else
  return false;
#endif
}

}  // namespace twowheel::testing
