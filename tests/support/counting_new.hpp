// The global operator new replaced by one that counts its calls while `counting` is set, for
// the tests that check a loop allocates nothing. Include it in exactly one file of a test
// binary (it defines the replacement).
#pragma once

#include <cstdlib>
#include <new>

namespace {
bool counting = false;
long allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
