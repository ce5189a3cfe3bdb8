// Exact LP (spec/lp_exact.md): floating solve vs the certified path (LPX-005) vs a full exact
// solve (LPX-001), on the robust support LPs of the stability module (wall_push, stance 0: the
// support function's LP along random directions) and on random bounded LPs of ~40 × 400 and
// 10 × 40. Each benchmark processes a whole set per iteration; `Ratios/*` times the three paths in
// the same process and reports certify/float, exact/float and how often the certified path
// needed the exact fallback. Run: build/<preset>/bench/lp_exact_bench [--benchmark_filter=Ratios]
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/lp/simplex.h"
#include "polystance/lp_exact/exact_lp.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/testing/lp_random.h"

namespace polystance {
namespace {

using Solver = Simplex<double>;

struct LpSet {
  std::string name;
  std::vector<LpProblem<double>> problems;
  std::vector<Solver::Summary> floating;  // one floating solve of each, for the certified path
};

Solver::Summary SolveFloat(const LpProblem<double>& p) {
  Solver solver;
  solver.Load(p);
  Solver::Summary s;
  solver.Solve(&s);
  return s;
}

LpSet Finish(std::string name, std::vector<LpProblem<double>> problems) {
  LpSet set{std::move(name), std::move(problems), {}};
  for (const auto& p : set.problems) set.floating.push_back(SolveFloat(p));
  return set;
}

// The support LP of wall_push stance 0 with objective −dᵀc' along `count` random directions.
LpSet RobustSupport(int count) {
  const Scenario s = *LoadScenarioFromString(SampleScenarioText("wall_push")).scenario;
  const LpProblem<double> base = BuildRobustLp(RobustModel(s, s.stances[0]), RobustLpKind::kSupport);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<LpProblem<double>> problems;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    LpProblem<double> p = base;
    p.c.setZero();
    p.c.head<3>() = -d / d.cwiseAbs().maxCoeff();
    problems.push_back(std::move(p));
  }
  return Finish("robust_support", std::move(problems));
}

LpSet Random(int m, int n, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<LpProblem<double>> problems;
  for (int k = 0; k < count; ++k) problems.push_back(testing::RandomBoundedLp(rng, m, n));
  return Finish("random_" + std::to_string(m) + "x" + std::to_string(n), std::move(problems));
}

const std::vector<LpSet>& Sets() {
  static const std::vector<LpSet> sets = {RobustSupport(8), Random(40, 400, 3, 11), Random(10, 40, 16, 12)};
  return sets;
}

enum class Path { kFloat, kCertified, kExact };

struct Tally {
  int lps = 0, certified = 0, fallback = 0, fallback_iterations = 0, disagreements = 0;
  double certified_ms = 0.0, fallback_ms = 0.0;  // certified path: time split by outcome
};

// One pass of `path` over the set.
void RunPath(const LpSet& set, Path path, Tally* tally) {
  for (std::size_t k = 0; k < set.problems.size(); ++k) {
    const LpProblem<double>& p = set.problems[k];
    ++tally->lps;
    if (path == Path::kFloat) {
      benchmark::DoNotOptimize(SolveFloat(p).objective);
    } else if (path == Path::kCertified) {
      const auto start = std::chrono::steady_clock::now();
      const ExactLpResult r = CertifyFloatingOptimum(p, set.floating[k]);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      (r.certified ? tally->certified_ms : tally->fallback_ms) += ms;
      tally->certified += r.certified;
      tally->fallback += r.fallback_used;
      if (r.fallback_used) tally->fallback_iterations += r.iterations;
      tally->disagreements += r.status != set.floating[k].status;
    } else {
      const ExactLpResult r = SolveExact(p);
      tally->disagreements += r.status != set.floating[k].status;
    }
  }
}

void Dimensions(benchmark::State& state, const LpSet& set) {
  state.counters["rows"] = static_cast<double>(set.problems.front().rows());
  state.counters["cols"] = static_cast<double>(set.problems.front().cols());
  state.counters["lps"] = static_cast<double>(set.problems.size());
  state.SetLabel(set.name);
}

void PathBench(benchmark::State& state, std::size_t which, Path path) {
  const LpSet& set = Sets()[which];
  Tally tally;
  for (auto _ : state) RunPath(set, path, &tally);
  Dimensions(state, set);
  if (path == Path::kCertified) {
    state.counters["fallback_rate"] = static_cast<double>(tally.fallback) / tally.lps;
    state.counters["certified_rate"] = static_cast<double>(tally.certified) / tally.lps;
    if (tally.fallback > 0)
      state.counters["iterations_per_fallback"] = static_cast<double>(tally.fallback_iterations) / tally.fallback;
  }
  state.counters["disagreements"] = tally.disagreements;
}

// The three paths timed in the same process, per LP in ms, and their ratios to the float solve.
void Ratios(benchmark::State& state, std::size_t which) {
  const LpSet& set = Sets()[which];
  using Clock = std::chrono::steady_clock;
  double ms[3] = {0, 0, 0};
  Tally tallies[3];
  for (auto _ : state) {
    for (int path = 0; path < 3; ++path) {
      const auto start = Clock::now();
      RunPath(set, static_cast<Path>(path), &tallies[path]);
      ms[path] += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
  }
  const double lps = tallies[0].lps;
  Dimensions(state, set);
  state.counters["float_ms"] = ms[0] / lps;
  state.counters["certify_ms"] = ms[1] / lps;
  state.counters["exact_ms"] = ms[2] / lps;
  state.counters["certify_over_float"] = ms[1] / ms[0];
  state.counters["exact_over_float"] = ms[2] / ms[0];
  state.counters["fallback_rate"] = tallies[1].fallback / lps;
  if (tallies[1].fallback > 0) {
    state.counters["iterations_per_fallback"] = static_cast<double>(tallies[1].fallback_iterations) / tallies[1].fallback;
    state.counters["fallback_ms"] = tallies[1].fallback_ms / tallies[1].fallback;
  }
  if (tallies[1].certified > 0) state.counters["certified_ms"] = tallies[1].certified_ms / tallies[1].certified;
  state.counters["disagreements"] = tallies[1].disagreements + tallies[2].disagreements;
}

void Register() {
  const char* names[] = {"Float", "Certified", "Exact"};
  for (std::size_t which = 0; which < 3; ++which) {
    for (int path = 0; path < 3; ++path)
      benchmark::RegisterBenchmark((std::string(names[path]) + "/" + std::to_string(which)).c_str(),
                                   [which, path](benchmark::State& state) {
                                     PathBench(state, which, static_cast<Path>(path));
                                   })
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Ratios/" + std::to_string(which)).c_str(),
                                 [which](benchmark::State& state) { Ratios(state, which); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  polystance::Register();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
