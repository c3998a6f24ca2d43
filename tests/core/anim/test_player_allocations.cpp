// Counts heap allocations for the player's no-allocation test. These
// replacements serve the whole test program (plain malloc/free underneath);
// they live in a file of their own so that the compiler, inlining containers
// elsewhere, never sees malloc paired with a sized delete.
#include <atomic>
#include <cstdlib>
#include <new>

namespace skinlab::test {

std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};

}  // namespace skinlab::test

void* operator new(std::size_t size) {
  if (skinlab::test::g_count_allocations.load(std::memory_order_relaxed)) ++skinlab::test::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
