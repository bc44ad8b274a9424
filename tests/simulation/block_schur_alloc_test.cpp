// BlockSchurSolver allocates nothing in factorize and solve (block_schur_solver.hpp): every
// heap allocation of this executable goes through the malloc family below (operator new and
// Eigen's aligned allocator call malloc), which counts them while `counting` is set. Its own
// executable, so that the interposed malloc affects no other test. Under AddressSanitizer,
// which owns malloc (an interposed one crashes its start-up), the count comes from the
// sanitizer's own allocation hook instead.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <random>
#include <vector>

#include "allmin/simulation/block_schur_solver.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime calls this (weak in the runtime, defined here) on every allocation.
extern "C" void __sanitizer_malloc_hook(const volatile void*, size_t) {
  count();
}
#else
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* pointer, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* pointer);
}

extern "C" {
void* malloc(size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(size_t count_, size_t size) noexcept {
  count();
  return __libc_calloc(count_, size);
}
void* realloc(void* pointer, size_t size) noexcept {
  count();
  return __libc_realloc(pointer, size);
}
void* memalign(size_t alignment, size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, size_t alignment, size_t size) noexcept {
  count();
  *pointer = __libc_memalign(alignment, size);
  return *pointer ? 0 : 12;  // ENOMEM
}
void free(void* pointer) noexcept {
  __libc_free(pointer);
}
}
#endif

namespace allmin {
namespace {

TEST(BlockSchurSolver, NoAllocationInFactorizeOrSolve) {
  // The check works: a std::vector (operator new) and an Eigen vector (its aligned malloc)
  // allocate.
  counting = true;
  std::vector<double>* probe = new std::vector<double>(100);
  counting = false;
  delete probe;
  ASSERT_GE(allocations.load(), 2);
  allocations = 0;
  counting = true;
  {
    Eigen::VectorXd eigen_probe(100);
    eigen_probe.setZero();
  }
  counting = false;
  ASSERT_EQ(allocations.load(), 1);
  // Structure of a hinge model: q 0-9 kinematic on qd 10-19, 2 x 2 and 3 x 3 blocks after.
  const int nq = 10, muscles = 8, pairs = 3;
  const int n = 2 * nq + 2 * muscles + 3 * pairs;
  std::vector<std::vector<int>> blocks;
  for (int m = 0; m < muscles; ++m) blocks.push_back({2 * nq + m, 2 * nq + muscles + m});
  for (int i = 2 * nq + 2 * muscles; i < n; i += 3) blocks.push_back({i, i + 1, i + 2});
  std::vector<std::pair<int, int>> kinematic;
  for (int k = 0; k < nq; ++k) kinematic.emplace_back(k, nq + k);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::MatrixXd J =
      Eigen::MatrixXd::NullaryExpr(n, n, [&](Eigen::Index, Eigen::Index) { return uniform(rng); });
  for (size_t a = 0; a < blocks.size(); ++a) {
    for (size_t b = 0; b < blocks.size(); ++b) {
      if (a == b) continue;
      for (int i : blocks[a]) {
        for (int j : blocks[b]) J(i, j) = 0;
      }
    }
  }
  for (const auto& [p, v] : kinematic) {
    J.row(p).setZero();
    J(p, v) = 1;
  }
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - 0.01 * J;
  Eigen::MatrixXd inexact = A;
  inexact(0, nq + 1) = 1e-9;  // not kinematic: the whole-core LU
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  BlockSchurSolver solver(n, blocks, kinematic);
  allocations = 0;
  counting = true;
  const bool reduced_ok = solver.factorize(A.data());
  const bool reduced = solver.reduced();
  solver.solve(x.data());
  const bool inexact_ok = solver.factorize(inexact.data());
  const bool fallback = !solver.reduced();
  solver.solve(x.data());
  counting = false;
  EXPECT_TRUE(reduced_ok && reduced && inexact_ok && fallback);
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace allmin
