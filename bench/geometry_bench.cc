// Geometry kernels: hull insertion, clipping by cuts, support gaps, 6D double description.
// Run: build/<dir>/bench/geometry_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/geometry/support_gap.h"
#include "polystance/testing/geometry_cones.h"
#include "polystance/testing/geometry_random.h"

namespace {

using namespace polystance;
using geometry::Vec3d;

// All points extreme (sphere): every insertion changes the hull — the worst case.
void BM_HullBuildSphere(benchmark::State& state) {
  const auto pts = testing::RandomPointsOnSphere(static_cast<int>(state.range(0)), 1);
  geometry::ConvexHull3<double> hull;
  for (auto _ : state) {
    hull.Build(pts);
    benchmark::DoNotOptimize(hull.facets().data());
  }
  state.counters["facets"] = static_cast<double>(hull.facets().size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_HullBuildSphere)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Points in a cube: most insertions are inside (one pass over the facets).
void BM_HullBuildCube(benchmark::State& state) {
  const auto pts = testing::RandomPointsInCube(static_cast<int>(state.range(0)), 2);
  geometry::ConvexHull3<double> hull;
  for (auto _ : state) {
    hull.Build(pts);
    benchmark::DoNotOptimize(hull.facets().data());
  }
  state.counters["facets"] = static_cast<double>(hull.facets().size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_HullBuildCube)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The box [−2, 2]³ cut by n tangent planes of the unit sphere.
void BM_OuterCuts(benchmark::State& state) {
  const auto normals = testing::RandomPointsOnSphere(static_cast<int>(state.range(0)), 3);
  std::size_t vertices = 0;
  for (auto _ : state) {
    geometry::OuterPolytope3<double> outer({-2, -2, -2}, {2, 2, 2});
    for (const auto& n : normals) outer.Cut(n, 1.0);
    vertices = outer.vertices().size();
    benchmark::DoNotOptimize(outer.vertices().data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_OuterCuts)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

// Support gaps of an inner hull of n sphere points against an outer polytope of n tangent cuts.
void BM_SupportGaps(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto pts = testing::RandomPointsOnSphere(n, 4);
  geometry::ConvexHull3<double> inner;
  inner.Build(pts);
  geometry::OuterPolytope3<double> outer({-2, -2, -2}, {2, 2, 2});
  for (const auto& p : pts) outer.Cut(p, 1.0);
  std::vector<geometry::SupportGap<double>> gaps;
  for (auto _ : state) {
    geometry::ComputeSupportGaps(inner, outer, &gaps);
    benchmark::DoNotOptimize(geometry::LargestGapFacet(inner, gaps));
  }
  state.counters["pairs"] = static_cast<double>(inner.facets().size() * outer.vertices().size());
}
BENCHMARK(BM_SupportGaps)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

// Face form of the 4-contact wrench cone (issue 3's stabiliplus-like contacts), k friction sides.
void BM_WrenchConeFaces(benchmark::State& state) {
  std::vector<Vec3d> pos, nrm;
  testing::FourContacts(&pos, &nrm);
  geometry::ConeGenerators<double> v;
  v.dim = 6;
  v.rays = testing::WrenchConeGenerators(pos, nrm, 0.5, static_cast<int>(state.range(0)));
  geometry::ConeFaces<double> h;
  for (auto _ : state) {
    h = geometry::ComputeConeFaces(v);
    benchmark::DoNotOptimize(h.inequalities.data());
  }
  state.counters["generators"] = static_cast<double>(v.rays.size());
  state.counters["facets"] = static_cast<double>(h.inequalities.size());
  state.counters["max_rays"] = h.summary.max_intermediate_rays;
  state.counters["candidates"] = static_cast<double>(h.summary.candidate_pairs);
}
BENCHMARK(BM_WrenchConeFaces)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
