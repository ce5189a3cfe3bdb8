// CWC method vs recursive projection (spec/cwc.md): per stance, the median time of each method
// over the same process, and their ratio; first without force bounds (flat_square, and ridge /
// stairs_handrail with their force-bounded hand contacts removed), then the samples as they are
// (hands and wall_push with fmin/fmax: the lifted cone of CWC-005, m = lifted coordinates).
// Run: build/release/bench/cwc_bench
//   POLYSTANCE_CWC_RUNS=N runs per measurement (default 21).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance {
namespace {

Scenario Sample(const char* name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

// The sample with the contacts that carry fmin > 0 or fmax < ∞ removed (CWC-005).
Scenario WithoutBoundedContacts(Scenario s) {
  std::vector<Stance> kept;
  for (Stance stance : s.stances) {
    std::vector<Contact> contacts;
    for (const Contact& c : stance.contacts) {
      bool bounded = false;
      for (const ContactPoint& p : c.UnilateralPoints()) bounded = bounded || p.bounds.min > 0.0 || std::isfinite(p.bounds.max);
      if (!bounded) contacts.push_back(c);
    }
    stance.contacts = contacts;
    if (!contacts.empty()) kept.push_back(stance);
  }
  s.stances = kept;
  return s;
}

template <class F>
double MedianMs(int runs, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

void Row(const char* name, const Scenario& s, int runs) {
  for (std::size_t i = 0; i < s.stances.size(); ++i) {
    CwcPolyhedron cwc;
    RobustPolyhedron proj, proj3;
    RobustPolyhedronOptions exact, coarse;
    exact.projection.precision = 0.0;
    coarse.projection.precision = 1e-3;
    const double t_cwc = MedianMs(runs, [&] { cwc = ComputeCwcPolyhedron(s, i); });
    const double t_proj = MedianMs(runs, [&] { proj = ComputeRobustPolyhedron(s, i, exact); });
    const double t_proj3 = MedianMs(runs, [&] { proj3 = ComputeRobustPolyhedron(s, i, coarse); });
    std::printf("%-18s %-16s %2d %6d %6d %8d %9.3f %9.3f %9.3f %8.2f %8.2f %10.2e  %s/%s\n", name,
                s.stances[i].name.c_str(), cwc.lifted_coordinates, cwc.cwc_generators, cwc.cwc_facets,
                cwc.dd.max_intermediate_rays, t_cwc, cwc.dd_time_ms, t_proj, t_proj / t_cwc, t_proj3 / t_cwc,
                std::abs(cwc.volume - proj.projection.inner_volume), ToString(cwc.status), ToString(proj.status()));
  }
}

void Table() {
  const char* env = std::getenv("POLYSTANCE_CWC_RUNS");
  const int runs = env ? std::max(1, std::atoi(env)) : 21;
  std::printf("%-18s %-16s %2s %6s %6s %8s %9s %9s %9s %8s %8s %10s\n", "scenario", "stance", "m", "C_gen", "C_fac",
              "dd_rays", "cwc_ms", "dd_ms", "proj_ms", "p/c", "p3/c", "vol_diff");
  for (const char* name : {"flat_square", "ridge", "stairs_handrail"}) Row(name, WithoutBoundedContacts(Sample(name)), runs);
  std::printf("-- with force bounds --\n");
  for (const char* name : {"ridge", "stairs_handrail", "wall_push"}) Row(name, Sample(name), runs);
  std::printf("m: lifted coordinates; C_gen/C_fac: generators/facets of the (lifted) cone; dd_rays: largest "
              "intermediate ray count; p/c: projection to completion (precision 0) / CWC; p3/c: projection at 1e-3 "
              "m^3 / CWC.\n");
}

// Stance 0 of a sample: ridge's start (no bounds), wall_push's push (4 points with fmin/fmax: R^10).
void CwcSample(benchmark::State& state, const char* name) {
  const Scenario s = Sample(name);
  CwcPolyhedron r;
  for (auto _ : state) {
    r = ComputeCwcPolyhedron(s, 0);
    benchmark::DoNotOptimize(r.volume);
  }
  state.counters["facets"] = r.cwc_facets;
  state.SetLabel(ToString(r.status));
}
BENCHMARK_CAPTURE(CwcSample, RidgeStart, "ridge")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CwcSample, WallPush, "wall_push")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  polystance::Table();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
