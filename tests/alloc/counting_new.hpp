#pragma once
// Heap allocations counted by the replaced global operator new (counting_new.cpp),
// for the tests of this executable: from every thread, while counting is on.
#include <atomic>

namespace skinlab::alloc_test {

extern std::atomic<bool> counting;
extern std::atomic<long> allocations;

// Allocations made by f() on any thread while it runs.
template <class F>
long allocations_during(F&& f) {
  const long before = allocations.load();
  counting = true;
  f();
  counting = false;
  return allocations.load() - before;
}

}  // namespace skinlab::alloc_test
