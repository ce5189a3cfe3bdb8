// The interior point's iteration loop does not allocate (spec/qp.md QP-007): malloc is
// interposed in this executable and the calls made by Solve are counted for two iteration caps;
// the counts must be equal, so no allocation depends on the number of iterations.
#include <atomic>
#include <cstddef>
#include <cstdlib>

#include <gtest/gtest.h>

#include "polystance/qp/ipm_solver.h"
#include "polystance/qp/qps_reader.h"
#include "qp_test_data.h"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
std::atomic<long> g_calls{0};
std::atomic<bool> g_counting{false};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}

namespace polystance {
namespace {

long AllocationsInSolve(const QpProblem& p, int max_iterations, int* iterations) {
  QpIpmSolver::Options o;
  o.max_iterations = max_iterations;
  o.eps_inaccurate = 1e-300;  // same final status (max_iterations) for both caps
  QpIpmSolver solver(o);
  solver.Setup(p);
  g_calls = 0;
  g_counting = true;
  const QpSummary& s = solver.Solve();
  g_counting = false;
  *iterations = s.iterations;
  return g_calls.load();
}

TEST(IpmAllocation, QP_007_IterationLoopDoesNotAllocate) {
  for (const std::string name : {"LIPMWALK0", "WHLIPBAL0"}) {
    const QpProblem p = ReadQpsFile((testing::QpDataDir() / "mpc" / (name + ".qps")).string());
    int few = 0, more = 0;
    const long a = AllocationsInSolve(p, 2, &few);
    const long b = AllocationsInSolve(p, 6, &more);
    ASSERT_EQ(few, 2);
    ASSERT_EQ(more, 6);
    EXPECT_GT(a, 0);  // the counter works: reporting allocates the result vectors
    EXPECT_EQ(a, b) << name << ": allocations grow with the iteration count";
  }
}

}  // namespace
}  // namespace polystance
