// MPC timing-search benchmark (spec/mpc.md MPC-011 … MPC-013): mintim (sparse and condensed QPs),
// exhaustive and fast on synthetic stance plans with 60–74-facet polyhedra and an octahedral G,
// K = 15 and K = 10, N = 2, dt 0.15 s, Wx 1, Wu 1e−4. Prints absolute times and ratios to
// mintim-sparse measured in the same process.
//
// Usage: mpc_bench [problems=20] [no-ipm]  the timing table (synthetic, ridge, stairs_handrail)
//        mpc_bench study [problems=100] the [paper] §III-B study: how often the break rule of
//                                       mintim loses optimality or feasibility vs exhaustive
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "polystance/core/scenario_io.h"
#include "polystance/mpc/mpc_solver.h"
#include "polystance/stability/robust_polyhedron.h"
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

// Centre of each stance: the mean of its polyhedron's vertices.
std::vector<Vec3> Centres(const std::vector<StanceConstraints>& plan) {
  std::vector<Vec3> out;
  for (const StanceConstraints& s : plan) {
    const std::vector<Vec3> v = s.p_vertices.empty() ? PolyhedronVertices(s.h_p, s.b_p) : s.p_vertices;
    Vec3 m = Vec3::Zero();
    for (const Vec3& p : v) m += p;
    out.push_back(m / static_cast<double>(v.size()));
  }
  return out;
}

// The stance plan of a scenario file: robust inner polyhedra (stability module) and each G.
std::vector<StanceConstraints> ScenarioPlan(const std::string& name, double* polyhedra_ms, int* max_facets) {
  const ScenarioLoadResult loaded = LoadScenarioFromFile(std::string(POLYSTANCE_SOURCE_DIR) + "/scenarios/" + name + ".json");
  std::vector<StanceConstraints> plan;
  if (!loaded.ok()) return plan;
  const Scenario& sc = *loaded.scenario;
  for (std::size_t i = 0; i < sc.stances.size(); ++i) {
    const RobustPolyhedron p = ComputeRobustPolyhedron(sc, i);
    *polyhedra_ms += p.time_ms;
    const auto& inner = p.projection.inner;
    if (inner.halfspaces.empty()) return {};
    RowMatrix3 h(static_cast<int>(inner.halfspaces.size()), 3);
    Eigen::VectorXd b(h.rows());
    for (int k = 0; k < h.rows(); ++k) {
      h.row(k) << inner.halfspaces[k].normal.x, inner.halfspaces[k].normal.y, inner.halfspaces[k].normal.z;
      b[k] = inner.halfspaces[k].offset;
    }
    *max_facets = std::max(*max_facets, static_cast<int>(h.rows()));
    StanceConstraints s = MakeStanceConstraints(h, b, sc.AccelerationPolytopeOf(i));
    for (const auto& v : inner.vertices) s.p_vertices.emplace_back(v.x, v.y, v.z);
    plan.push_back(std::move(s));
  }
  return plan;
}

void Run(const char* label, const std::vector<StanceConstraints>& plan, int horizon, int problems, bool with_ipm) {
  const std::vector<Vec3> centres = Centres(plan);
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
    const int n0 = p % std::max(1, static_cast<int>(plan.size()) - 2);
    ComState x0;
    x0.c = centres[n0];
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 c = centres[n0] + Vec3(0.05 * d(rng), 0.03 * d(rng), 0.02 * d(rng));
      if (MaxViolation(plan[n0].h_p, plan[n0].b_p, c) < -1e-3) {
        x0.c = c;
        break;
      }
    }
    const Vec3 target = centres[std::min<int>(n0 + 2, static_cast<int>(plan.size()) - 1)];
    double reference = 0.0;
    bool ok = true;
    for (Row& row : rows) {
      if (!with_ipm && row.backend == ipm) continue;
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
      if (row.search == TimingSearch::kExhaustive && row.backend == as) reference = r.cost;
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
  std::printf("\n%s: K = %d, N = 2, %d problems (%d feasible)\n", label, horizon, problems, solved);
  std::printf("%-24s %10s %10s %8s %10s %10s %12s\n", "search", "ms/MPC", "ratio", "QPs", "infeas.", "ms/QP",
              "cost gap");
  const double base = rows[0].ms;
  for (const Row& row : rows) {
    if (!with_ipm && row.backend == ipm) continue;
    std::printf("%-24s %10.3f %10.3f %8.1f %10.1f %10.4f %12.2e\n", row.name, row.ms / problems, row.ms / base,
                static_cast<double>(row.qps) / problems, static_cast<double>(row.infeasible) / problems,
                row.ms / std::max(1L, row.qps), row.worst_gap);
  }
}

// A point uniformly inside a stance polyhedron (rejection in the bounding box of its vertices).
Vec3 SampleInside(const StanceConstraints& s, std::mt19937& rng, double margin) {
  const std::vector<Vec3> v = PolyhedronVertices(s.h_p, s.b_p);
  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    const Vec3 c(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                 lo.z() + u(rng) * (hi.z() - lo.z()));
    if (MaxViolation(s.h_p, s.b_p, c) <= -margin) return c;
  }
}

void Study(const char* name, const std::vector<StanceConstraints>& plan, bool planar, int horizon, int problems) {
  MpcOptions options;
  options.horizon = horizon;
  options.lookahead = 2;
  options.formulation = QpFormulation::kCondensed;
  options.backend = QpBackend::kActiveSetLazy;
  MpcSolver solver(plan, options);
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  int both = 0, lost = 0, lost_feasibility = 0, none = 0, mintim_only = 0;
  // The break rule alone: mintim against the best of Algorithm 1's own space without the break.
  int break_lost = 0, break_lost_feasibility = 0, space_lost = 0, nobreak_feasible = 0;
  double worst = 0.0, sum = 0.0;
  const int last_start = static_cast<int>(plan.size()) - 3;
  for (int p = 0; p < problems; ++p) {
    const int n0 = p % (last_start + 1);
    ComState x0;
    x0.c = SampleInside(plan[n0], rng, 0.01);
    x0.cd = Vec3(0.2 * d(rng), 0.2 * d(rng), planar ? 0.0 : 0.1 * d(rng));
    Vec3 target = SampleInside(plan[n0 + 2], rng, 0.0) + Vec3(0.2 * d(rng), 0.2 * d(rng), 0.0);
    if (planar) target.z() = x0.c.z();
    solver.SetSearch(TimingSearch::kExhaustive);
    const MpcResult exhaustive = solver.Solve(x0, n0, target);
    solver.SetSearch(TimingSearch::kMintim);
    const MpcResult mintim = solver.Solve(x0, n0, target);
    const bool e = exhaustive.status == MpcStatus::kOk, m = mintim.status == MpcStatus::kOk;
    double nobreak = std::numeric_limits<double>::infinity();
    const int n_eff = solver.EffectiveLookahead(n0);
    ForEachStaircase(horizon, n_eff, [&](const Timing& t) {
      for (int j = 1; j < n_eff; ++j) {
        if (t.tau[j] == t.tau[j - 1]) return;  // Algorithm 1 has τ_1 < τ_2 ≤ K
      }
      Timing full = NoSwitchTiming(2, horizon);
      for (int j = 0; j < n_eff; ++j) full.tau[j] = t.tau[j];
      const MpcResult& r = solver.SolveTiming(x0, n0, target, full, QpFormulation::kCondensed, QpBackend::kActiveSetLazy);
      if (r.status == MpcStatus::kOk) nobreak = std::min(nobreak, r.cost);
    });
    if (std::isfinite(nobreak)) {
      ++nobreak_feasible;
      if (!m) ++break_lost_feasibility;
      else if ((mintim.cost - nobreak) / (1.0 + nobreak) > 1e-7) ++break_lost;
      if (e && (nobreak - exhaustive.cost) / (1.0 + exhaustive.cost) > 1e-7) ++space_lost;
    }
    if (e && m) {
      ++both;
      const double gap = (mintim.cost - exhaustive.cost) / (1.0 + exhaustive.cost);
      if (gap > 1e-7) {
        ++lost;
        worst = std::max(worst, (mintim.cost - exhaustive.cost) / exhaustive.cost);
        sum += (mintim.cost - exhaustive.cost) / exhaustive.cost;
      }
    } else if (e) {
      ++lost_feasibility;
    } else if (m) {
      ++mintim_only;
    } else {
      ++none;
    }
  }
  std::printf("%-34s K=%2d: %3d problems: both feasible %3d, mintim suboptimal %3d (%.1f %%, mean loss %.2f %%, "
              "worst %.2f %%), mintim infeasible but exhaustive feasible %d (%.1f %%), both infeasible %d, "
              "inconsistent %d\n",
              name, horizon, problems, both, lost, 100.0 * lost / std::max(1, both + lost_feasibility),
              lost ? 100.0 * sum / lost : 0.0, 100.0 * worst, lost_feasibility,
              100.0 * lost_feasibility / std::max(1, both + lost_feasibility), none, mintim_only);
  std::printf("%-34s       break rule alone (vs Algorithm 1's space without break, %d feasible): suboptimal %d "
              "(%.1f %%), infeasible %d (%.1f %%); the space itself misses the optimum in %d\n",
              "", nobreak_feasible, break_lost, 100.0 * break_lost / std::max(1, nobreak_feasible),
              break_lost_feasibility, 100.0 * break_lost_feasibility / std::max(1, nobreak_feasible), space_lost);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "study") {
    const int problems = argc > 2 ? std::atoi(argv[2]) : 100;
    std::vector<StanceConstraints> square;
    const int facets[] = {60, 66, 74, 62, 70};
    for (int i = 0; i < 5; ++i) {
      square.push_back(testing::TangentPolyhedronStance(testing::PathCenter(i, 0.3, 0.0), Vec3(0.22, 0.15, 0.12),
                                                        facets[i], testing::PaperSquareG(0.5)));
    }
    for (int horizon : {10, 15}) {
      Study("tangent path, octahedral G 0.6", Plan(), false, horizon, problems);
      Study("tangent path, eq. 26 square G 0.5", square, true, horizon, problems);
    }
    return 0;
  }
  const int problems = argc > 1 ? std::atoi(argv[1]) : 20;
  const bool with_ipm = !(argc > 2 && std::string(argv[2]) == "no-ipm");
  for (int horizon : {15, 10}) {
    Run("synthetic, 5 stances of 60-74 facets, octahedral G", Plan(), horizon, problems, with_ipm);
  }
  for (const char* name : {"ridge", "stairs_handrail"}) {
    double polyhedra_ms = 0.0;
    int max_facets = 0;
    const std::vector<StanceConstraints> plan = ScenarioPlan(name, &polyhedra_ms, &max_facets);
    if (plan.empty()) {
      std::printf("\n%s: no polyhedra\n", name);
      continue;
    }
    std::printf("\n%s: %zu stances, up to %d facets, polyhedra in %.1f ms", name, plan.size(), max_facets, polyhedra_ms);
    for (int horizon : {15, 10}) Run(name, plan, horizon, problems, with_ipm);
  }
  return 0;
}
