// LP-012: the pivot loop does not allocate. Every malloc of the process is counted (Eigen and
// operator new both end in malloc) while a solve reuses a Summary sized by an earlier solve.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <random>

#include "polystance/lp/simplex.h"
#include "polystance/testing/lp_random.h"

#if defined(__SANITIZE_ADDRESS__)
#define POLYSTANCE_NO_MALLOC_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POLYSTANCE_NO_MALLOC_HOOK 1
#endif
#endif

namespace {
std::atomic<long> g_mallocs{0};
std::atomic<bool> g_counting{false};
}  // namespace

#if !defined(POLYSTANCE_NO_MALLOC_HOOK) && defined(__GLIBC__)
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* ptr, size_t size);
void* malloc(size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
}
#define POLYSTANCE_MALLOC_HOOKED 1
#endif

namespace polystance {
namespace {

[[maybe_unused]] long CountMallocs(const std::function<void()>& body) {
  g_mallocs = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_mallocs.load();
}

TEST(SimplexAllocation, LP_012_NoAllocationInsideThePivotLoop) {
#ifndef POLYSTANCE_MALLOC_HOOKED
  GTEST_SKIP() << "malloc interposition unavailable (sanitizer build or not glibc)";
#else
  // The hook itself works: an allocation is seen.
  EXPECT_GE(CountMallocs([] { volatile void* p = std::malloc(64); std::free(const_cast<void*>(p)); }), 1);
  std::mt19937 rng(1);
  const LpProblem<double> p = testing::RandomBoundedLp(rng, 20, 50);
  Simplex<double> solver;
  solver.Load(p);
  Simplex<double>::Summary s;
  ASSERT_EQ(solver.Solve(&s), LpStatus::kOptimal);  // sizes the summary
  solver.ResetBasis();
  Eigen::VectorXd c = p.c;
  c.reverseInPlace();
  LpStatus cold = LpStatus::kNotRun, warm = LpStatus::kNotRun;
  const long mallocs = CountMallocs([&] {
    cold = solver.Solve(&s);  // cold: phase 1 and phase 2
  });
  const int cold_pivots = s.pivots;
  const long warm_mallocs = CountMallocs([&] {
    solver.SetObjective(c);
    warm = solver.Solve(&s);
  });
  EXPECT_EQ(cold, LpStatus::kOptimal);
  EXPECT_EQ(warm, LpStatus::kOptimal);
  EXPECT_GT(cold_pivots, 20);
  EXPECT_GT(s.pivots, 0);
  EXPECT_EQ(mallocs, 0);
  EXPECT_EQ(warm_mallocs, 0);
#endif
}

}  // namespace
}  // namespace polystance
