// MPC timing-search benchmark (spec/mpc.md MPC-011 … MPC-013): mintim (sparse and condensed QPs),
// exhaustive and fast on synthetic stance plans with 60–74-facet polyhedra and an octahedral G,
// K = 15 and K = 10, N = 2, dt 0.15 s, Wx 1, Wu 1e−4. Prints absolute times and ratios to
// mintim-sparse measured in the same process.
//
// Usage: mpc_bench [problems=20]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "polystance/mpc/mpc_solver.h"
#include "polystance/testing/mpc_synthetic.h"

namespace {

using namespace polystance;
using namespace polystance::mpc;

struct Row {
  const char* name;
  TimingSearch search;
  QpFormulation formulation;
  QpBackend backend;
  bool incumbent = true;
  double ms = 0.0;
  long qps = 0;
  long infeasible = 0;
  double worst_gap = 0.0;  // max (cost − exhaustive cost) / (1 + exhaustive cost)
};

std::vector<StanceConstraints> Plan() {
  std::vector<StanceConstraints> out;
  const int facets[] = {60, 66, 74, 62, 70};
  for (int i = 0; i < 5; ++i) {
    out.push_back(testing::TangentPolyhedronStance(testing::PathCenter(i, 0.3, 0.05), Vec3(0.22, 0.15, 0.12),
                                                   facets[i], testing::OctahedronG(0.6)));
  }
  return out;
}

void Run(int horizon, int problems) {
  const std::vector<StanceConstraints> plan = Plan();
  MpcOptions options;
  options.horizon = horizon;
  options.lookahead = 2;
  MpcSolver solver(plan, options);
  const QpFormulation sparse = QpFormulation::kSparse, condensed = QpFormulation::kCondensed;
  const QpBackend ipm = QpBackend::kInteriorPoint, as = QpBackend::kActiveSet, lazy = QpBackend::kActiveSetLazy;
  // Row 0, the paper's method (condensed QPs, dual active set, Algorithm 1), is the baseline.
  std::vector<Row> rows = {{"mintim condensed-AS", TimingSearch::kMintim, condensed, as},
                           {"mintim sparse-IPM", TimingSearch::kMintim, sparse, ipm},
                           {"mintim condensed-IPM", TimingSearch::kMintim, condensed, ipm},
                           {"exhaustive cond.-AS", TimingSearch::kExhaustive, condensed, as},
                           {"exhaustive sparse-IPM", TimingSearch::kExhaustive, sparse, ipm},
                           {"fast condensed-AS", TimingSearch::kFast, condensed, as},
                           {"fast sparse-IPM", TimingSearch::kFast, sparse, ipm},
                           {"mintim cond.-AS-lazy", TimingSearch::kMintim, condensed, lazy},
                           {"exhaustive AS-lazy", TimingSearch::kExhaustive, condensed, lazy},
                           {"fast cond.-AS-lazy", TimingSearch::kFast, condensed, lazy},
                           {"B&B-only cond.-AS-lazy", TimingSearch::kFast, condensed, lazy, false},
                           {"B&B-only sparse-IPM", TimingSearch::kFast, sparse, ipm, false}};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  int solved = 0;
  for (int p = 0; p < problems; ++p) {
    const int n0 = p % 3;
    ComState x0;
    x0.c = testing::PathCenter(n0, 0.3, 0.05) + Vec3(0.08 * d(rng), 0.05 * d(rng), 0.04 * d(rng));
    x0.cd = Vec3(0.1 * d(rng), 0.05 * d(rng), 0.0);
    const Vec3 target = testing::PathCenter(n0 + 2, 0.3, 0.05) + Vec3(0.05 * d(rng), 0.05 * d(rng), 0.0);
    double reference = 0.0;
    bool ok = true;
    for (Row& row : rows) {
      solver.SetSearch(row.search);
      solver.SetFormulation(row.formulation);
      solver.SetBackend(row.backend);
      solver.SetFastIncumbent(row.incumbent);
      solver.Solve(x0, n0, target);  // warm-up: first use builds the formulation (Setup)
      const auto start = std::chrono::steady_clock::now();
      const MpcResult& r = solver.Solve(x0, n0, target);
      row.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      benchmark::DoNotOptimize(r.cost);
      row.qps += r.qp_solves;
      row.infeasible += r.qp_infeasible;
      if (r.status != MpcStatus::kOk) ok = false;
      if (row.search == TimingSearch::kExhaustive && row.backend == ipm) reference = r.cost;
    }
    if (!ok) continue;
    ++solved;
    for (Row& row : rows) {
      solver.SetSearch(row.search);
      solver.SetFormulation(row.formulation);
      solver.SetBackend(row.backend);
      solver.SetFastIncumbent(row.incumbent);
      const MpcResult& r = solver.Solve(x0, n0, target);
      row.worst_gap = std::max(row.worst_gap, (r.cost - reference) / (1.0 + reference));
    }
  }
  std::printf("\nK = %d, N = 2, %d problems (%d feasible), 5 stances of 60-74 facets, octahedral G\n", horizon,
              problems, solved);
  std::printf("%-24s %10s %10s %8s %10s %10s %12s\n", "search", "ms/MPC", "ratio", "QPs", "infeas.", "ms/QP",
              "cost gap");
  const double base = rows[0].ms;
  for (const Row& row : rows) {
    std::printf("%-24s %10.3f %10.3f %8.1f %10.1f %10.4f %12.2e\n", row.name, row.ms / problems, row.ms / base,
                static_cast<double>(row.qps) / problems, static_cast<double>(row.infeasible) / problems,
                row.ms / std::max(1L, row.qps), row.worst_gap);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int problems = argc > 1 ? std::atoi(argv[1]) : 20;
  Run(15, problems);
  Run(10, problems);
  return 0;
}
