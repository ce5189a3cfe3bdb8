// Robust-polyhedron benchmark (issue 3): the stabiliplus-like set (sample wall_push) at three
// precisions, the paper's scenarios per stance, and a sweep over random contact sets that counts
// every outcome. Run: build/release/bench/projection_bench [--benchmark_filter=...]
//   POLYSTANCE_SWEEP=N sets the number of random contact sets (default 1000; 0 skips the sweep);
//   POLYSTANCE_SWEEP_METHOD=projection|prisms the method of the sweep (default prisms);
//   POLYSTANCE_SWEEP_CROSSCHECK=K also runs the other method on every K-th set (default 25) and
//   reports sets where the statuses differ or an inner polyhedron leaves the other's outer one.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/testing/random_stances.h"

namespace polystance {
namespace {

Scenario Sample(const char* name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

// range(0): −log10 precision; range(1): 0 = projection, 1 = prisms (the ratio in the same process).
void WallPush(benchmark::State& state) {
  const Scenario s = Sample("wall_push");
  RobustPolyhedronOptions options;
  options.projection.precision = std::pow(10.0, -static_cast<double>(state.range(0)));
  options.method = state.range(1) ? PolyhedronMethod::kPrisms : PolyhedronMethod::kProjection;
  RobustPolyhedron r;
  for (auto _ : state) {
    r = ComputeRobustPolyhedron(s, 0, options);
    benchmark::DoNotOptimize(r.projection.inner_volume);
  }
  state.counters["iterations"] = r.projection.iterations;
  state.counters["lps"] = r.projection.support_queries;
  state.counters["pivots_per_lp"] = static_cast<double>(r.lp_iterations) / r.projection.support_queries;
  state.counters["inner_vertices"] = static_cast<double>(r.projection.inner.vertices.size());
  state.counters["gap_m3"] = r.projection.gap_volume;
  state.counters["ok"] = r.status() == ProjectionStatus::kOk;
  state.counters["support_ms"] = r.projection.support_ms;
  state.SetLabel(std::string(ToString(options.method)) + " " + ToString(r.status()));
}
BENCHMARK(WallPush)->ArgsProduct({{2, 3, 4}, {0, 1}})->Unit(benchmark::kMillisecond)->Repetitions(20)->ReportAggregatesOnly(true);

// Cold start per LP (the baseline of the warm-start ratio, same process).
void WallPushColdLps(benchmark::State& state) {
  const Scenario s = Sample("wall_push");
  RobustPolyhedronOptions options;
  options.projection.precision = 1e-3;
  options.warm_start = false;
  RobustPolyhedron r;
  for (auto _ : state) r = ComputeRobustPolyhedron(s, 0, options);
  state.counters["lps"] = r.projection.support_queries;
  state.counters["pivots_per_lp"] = static_cast<double>(r.lp_iterations) / r.projection.support_queries;
}
BENCHMARK(WallPushColdLps)->Unit(benchmark::kMillisecond);

void PaperStances(benchmark::State& state, const char* name) {
  const Scenario s = Sample(name);
  const std::size_t stance = static_cast<std::size_t>(state.range(0));
  RobustPolyhedronOptions options;
  options.method = state.range(1) ? PolyhedronMethod::kPrisms : PolyhedronMethod::kProjection;
  RobustPolyhedron r;
  for (auto _ : state) r = ComputeRobustPolyhedron(s, stance, options);
  state.counters["lps"] = r.projection.support_queries;
  state.counters["inner_vertices"] = static_cast<double>(r.projection.inner.vertices.size());
  state.SetLabel(s.stances[stance].name + " " + ToString(options.method) + " " + ToString(r.status()));
}
BENCHMARK_CAPTURE(PaperStances, ridge, "ridge")->ArgsProduct({benchmark::CreateDenseRange(0, 8, 1), {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperStances, stairs_handrail, "stairs_handrail")
    ->ArgsProduct({benchmark::CreateDenseRange(0, 12, 1), {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Random contact sets (testing::RandomStanceScenario); counts each outcome.
void RandomSweep() {
  const char* env = std::getenv("POLYSTANCE_SWEEP");
  const int count = env ? std::atoi(env) : 1000;
  if (count <= 0) return;
  const char* method_env = std::getenv("POLYSTANCE_SWEEP_METHOD");
  const PolyhedronMethod method = method_env && std::string(method_env) == "projection" ? PolyhedronMethod::kProjection
                                                                                        : PolyhedronMethod::kPrisms;
  std::mt19937 rng(20261214);
  std::map<std::string, int> outcomes;
  double total_ms = 0;
  const char* cross_env = std::getenv("POLYSTANCE_SWEEP_CROSSCHECK");
  const int cross_every = std::max(1, cross_env ? std::atoi(cross_env) : 25);
  int cross_checked = 0, cross_disagreements = 0;
  for (int n = 0; n < count; ++n) {
    const Scenario s = testing::RandomStanceScenario(rng);  // the same draws as before the helper existed
    RobustPolyhedronOptions options;
    options.projection.precision = 1e-3;
    options.method = method;
    const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, options);
    total_ms += r.time_ms;
    ++outcomes[ToString(r.status())];
    if (n % cross_every == 0) {
      // The other method on the same set: same status, and each inner inside the other's outer.
      RobustPolyhedronOptions other = options;
      other.method = method == PolyhedronMethod::kPrisms ? PolyhedronMethod::kProjection : PolyhedronMethod::kPrisms;
      const RobustPolyhedron q = ComputeRobustPolyhedron(s, 0, other);
      ++cross_checked;
      const double tol = 1e-7 * (s.com_box.max() - s.com_box.min()).norm();
      auto outside = [&](const geometry::Polytope3d& inner, const geometry::Polytope3d& outer) {
        double worst = 0.0;
        for (const auto& v : inner.vertices)
          for (const auto& h : outer.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, v) - h.offset);
        return worst;
      };
      const bool both_ok = r.status() == ProjectionStatus::kOk && q.status() == ProjectionStatus::kOk;
      const double worst = both_ok ? std::max(outside(r.projection.inner, q.projection.outer),
                                              outside(q.projection.inner, r.projection.outer))
                                   : 0.0;
      if (r.status() != q.status() || worst > tol) {
        ++cross_disagreements;
        std::printf("random set %d: %s %s vs %s %s, inner outside the other's outer by %.3g\n%s\n", n,
                    ToString(options.method), ToString(r.status()), ToString(other.method), ToString(q.status()), worst,
                    ScenarioToJson(s).dump().c_str());
      }
    }
    if (r.status() == ProjectionStatus::kNumericalFailure || r.status() == ProjectionStatus::kIterationLimit)
      std::printf("random set %d: %s: %s (%d queries, %d failed)\n%s\n", n, ToString(r.status()),
                  r.projection.message.c_str(), r.projection.support_queries, r.projection.failed_queries,
                  ScenarioToJson(s).dump().c_str());
  }
  std::printf("random contact sets (%s): %d, mean %.2f ms each; outcomes:", ToString(method), count, total_ms / count);
  for (const auto& [status, n] : outcomes) std::printf(" %s %d", status.c_str(), n);
  std::printf("\ncross-checked against the other method: %d sets, %d disagreements\n", cross_checked,
              cross_disagreements);
}

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  polystance::RandomSweep();
  benchmark::Shutdown();
  return 0;
}
