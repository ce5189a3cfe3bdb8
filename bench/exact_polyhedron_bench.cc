// Exact vs floating robust polyhedra (issue 4, spec/exact_polyhedron.md): the time ratio
// exact/double (counter exact_over_float) on the stabiliplus-like set (WallPush/2: ε = 1e-2,
// WallPush/3: ε = 1e-3) and the paper's stances, run in the same process, and
// an agreement report over random contact sets. Run: build/release/bench/exact_polyhedron_bench
//   POLYSTANCE_EXACT_SWEEP=N random sets in the report (default 100; 0 skips it; 1000 for the
//   issue's figure, ≈ an hour); POLYSTANCE_EXACT_PRECISION=EPS their precision (default 1e-2).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

// POLYSTANCE_EXACT_BOOST=0: without the precision boost (EXP-006), for an A/B comparison.
void SetBoostFromEnvironment(ExactPolyhedronOptions* eo) {
  if (const char* boost = std::getenv("POLYSTANCE_EXACT_BOOST")) eo->precision_boost = std::string(boost) != "0";
}

// One stance both ways; the counters say the cost of each and how the exact answers came about.
void Compare(benchmark::State& state, const Scenario& s, std::size_t stance, double precision, ExactLoop loop) {
  RobustPolyhedronOptions fo;
  fo.projection.precision = precision;
  ExactPolyhedronOptions eo;
  eo.projection.precision = precision;
  eo.loop = loop;
  SetBoostFromEnvironment(&eo);
  double float_ms = 0, exact_ms = 0;
  ExactPolyhedron e;
  for (auto _ : state) {
    const RobustPolyhedron f = ComputeRobustPolyhedron(s, stance, fo);
    e = ComputeExactPolyhedron(s, stance, eo);
    float_ms += f.time_ms;
    exact_ms += e.time_ms;
    benchmark::DoNotOptimize(e.inner.volume_value);
  }
  state.counters["float_ms"] = benchmark::Counter(float_ms, benchmark::Counter::kAvgIterations);
  state.counters["exact_ms"] = benchmark::Counter(exact_ms, benchmark::Counter::kAvgIterations);
  // The figure: exact time / floating time of the same stance and precision, same process
  // (target ≤ 5 on WallPush; wall times, so a loaded machine shifts both).
  state.counters["exact_over_float"] = exact_ms / float_ms;
  state.counters["lps"] = e.support_queries;
  state.counters["certified"] = e.support_queries > 0 ? double(e.certified_queries) / e.support_queries : 0.0;
  state.counters["fallbacks"] = e.fallback_queries;
  state.counters["rounded_inner"] = e.rounded_inner_points;
  state.counters["tetrahedron_proved"] = e.tetrahedron_proved_points;
  state.counters["exact_iterations"] = e.exact_iterations;
  state.counters["exact_lp_ms"] = e.exact_lp_ms;
  state.counters["exact_geometry_ms"] = e.exact_geometry_ms;
  state.counters["boost_iterations"] = e.boost_iterations;
  state.counters["boost_lp_ms"] = e.boost_lp_ms;
  state.SetLabel(s.stances[stance].name + " " + ToString(loop) + " " + ToString(e.status));
}

void WallPush(benchmark::State& state) {
  Compare(state, testing::Sample("wall_push"), 0, std::pow(10.0, -static_cast<double>(state.range(0))),
          ExactLoop::kFloatingCertified);
}
BENCHMARK(WallPush)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

void PaperStances(benchmark::State& state, const char* name) {
  Compare(state, testing::Sample(name), static_cast<std::size_t>(state.range(0)), 1e-3, ExactLoop::kFloatingCertified);
}
BENCHMARK_CAPTURE(PaperStances, ridge, "ridge")->DenseRange(0, 8)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(PaperStances, stairs_handrail, "stairs_handrail")->DenseRange(0, 12)->Unit(benchmark::kMillisecond)->Iterations(1);

// The all-rational loop on a small stance: how much the exact geometry costs.
void ExactLoopRidge(benchmark::State& state) {
  Compare(state, testing::Sample("ridge"), 0, 1e-3, state.range(0) ? ExactLoop::kExact : ExactLoop::kFloatingCertified);
}
BENCHMARK(ExactLoopRidge)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Agreement over random sets: Hausdorff distance between the floating and the exact inner
// polyhedra, volume ratio, facet-count difference, certified fraction, time ratio.
void AgreementReport() {
  const char* env = std::getenv("POLYSTANCE_EXACT_SWEEP");
  const int count = env ? std::atoi(env) : 100;
  if (count <= 0) return;
  const char* eps_env = std::getenv("POLYSTANCE_EXACT_PRECISION");
  const double precision = eps_env ? std::atof(eps_env) : 1e-2;
  std::mt19937 rng(20261215);
  int compared = 0, status_differs = 0;
  long queries = 0, certified = 0;
  double max_hausdorff = 0, max_volume_deviation = 0, max_containment = 0;
  int max_facet_difference = 0;
  std::vector<double> ratios;
  double float_total = 0, exact_total = 0;
  // POLYSTANCE_EXACT_FIRST = k compares sets k … count − 1 only (the earlier ones are drawn and
  // skipped, so the sets are the same), to split a sweep over processes.
  const char* first_env = std::getenv("POLYSTANCE_EXACT_FIRST");
  const int first = first_env ? std::max(0, std::atoi(first_env)) : 0;
  // POLYSTANCE_EXACT_DIGEST: one line per set with the exact inner and outer volumes hashed, to
  // compare two runs (e.g. POLYSTANCE_EXACT_BOOST=0 and 1) set by set.
  const bool digest = std::getenv("POLYSTANCE_EXACT_DIGEST") != nullptr;
  for (int n = 0; n < count; ++n) {
    const Scenario s = testing::RandomStanceScenario(rng);
    if (n < first) continue;
    RobustPolyhedronOptions fo;
    fo.projection.precision = precision;
    ExactPolyhedronOptions eo;
    eo.projection.precision = precision;
    SetBoostFromEnvironment(&eo);
    const RobustPolyhedron f = ComputeRobustPolyhedron(s, 0, fo);
    const ExactPolyhedron e = ComputeExactPolyhedron(s, 0, eo);
    if (digest)  // the exact result in short: equal lines ⇔ (almost surely) the same rationals
      std::printf("set %d %s %d LPs, inner %zu %016zx %.17g, outer %zu %016zx %.17g\n", n, ToString(e.status),
                  e.support_queries, e.inner.vertices.size(), std::hash<std::string>{}(e.inner.volume),
                  e.inner.volume_value, e.outer.halfspaces.size(), std::hash<std::string>{}(e.outer.volume),
                  e.outer.volume_value);
    queries += e.support_queries;
    certified += e.certified_queries;
    float_total += f.time_ms;
    exact_total += e.time_ms;
    if (f.status() != e.status) {
      ++status_differs;
      std::printf("random set %d: floating %s, exact %s (%s)\n", n, ToString(f.status()), ToString(e.status),
                  e.message.c_str());
      continue;
    }
    if (e.status != ProjectionStatus::kOk) continue;
    ++compared;
    ratios.push_back(e.time_ms / f.time_ms);
    max_hausdorff = std::max(max_hausdorff, geometry::Hausdorff(f.projection.inner, e.inner.rounded).distance);
    max_volume_deviation =
        std::max(max_volume_deviation, std::abs(e.inner.volume_value / f.projection.inner_volume - 1.0));
    max_facet_difference = std::max(
        max_facet_difference, std::abs(static_cast<int>(e.inner.rounded.faces.size()) -
                                       static_cast<int>(f.projection.inner.faces.size())));
    // Each inner inside the other's outer: the worst excursion (0 when contained).
    for (const auto& v : f.projection.inner.vertices)
      for (const auto& h : e.outer.rounded.halfspaces)
        max_containment = std::max(max_containment, geometry::Dot(h.normal, v) - h.offset);
    for (const auto& v : e.inner.rounded.vertices)
      for (const auto& h : f.projection.outer.halfspaces)
        max_containment = std::max(max_containment, geometry::Dot(h.normal, v) - h.offset);
  }
  std::printf("exact vs floating over random sets %d … %d at precision %g: %d ok sets compared, %d status differences\n",
              first, count - 1, precision, compared, status_differs);
  std::printf("  max Hausdorff(inner_float, inner_exact) %.3g m, max |vol ratio - 1| %.3g, max facet-count difference %d,"
              " max containment excursion %.3g m\n",
              max_hausdorff, max_volume_deviation, max_facet_difference, max_containment);
  std::printf("  certified queries %ld of %ld (%.1f%%), time ratio exact/double median %.1f, overall %.1f\n", certified,
              queries, queries ? 100.0 * certified / queries : 0.0, Median(ratios),
              float_total > 0 ? exact_total / float_total : 0.0);
  std::printf("  totals: floating %.1f ms, exact %.1f ms\n", float_total, exact_total);
}

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  polystance::AgreementReport();
  benchmark::Shutdown();
  return 0;
}
