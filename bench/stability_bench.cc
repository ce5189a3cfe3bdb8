// Support-function and membership LPs of the robust model (spec/stability.md STB-004, STB-005):
// time per LP, simplex iterations per LP, and the warm/cold ratio measured in the same process.
// Scenarios: wall_push (the stabiliplus-like set of issue 3), and every stance of ridge and
// stairs_handrail.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability/robust_lp.h"

namespace polystance {
namespace {

Scenario Sample(const std::string& name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

std::vector<Vec3> Directions(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) out.push_back(Vec3(g(rng), g(rng), g(rng)).normalized());
  return out;
}

// Support queries; warm: each from the previous optimal basis (the projection's access pattern).
void SupportQueries(benchmark::State& state, const std::string& scenario_name, std::size_t stance, bool warm) {
  const Scenario s = Sample(scenario_name);
  RobustLp lp(RobustModel(s, s.stances[stance]));
  const auto directions = Directions(256, 1);
  std::size_t next = 0;
  long lps = 0, iterations = 0, failures = 0;
  lp.Support(directions[0]);
  for (auto _ : state) {
    if (!warm) lp.ResetSupportBasis();
    const SupportResult r = lp.Support(directions[next++ % directions.size()]);
    benchmark::DoNotOptimize(r.value);
    ++lps;
    iterations += r.iterations;
    failures += r.status != LpStatus::kOptimal;
  }
  state.counters["iterations_per_lp"] = static_cast<double>(iterations) / static_cast<double>(lps);
  state.counters["failures"] = static_cast<double>(failures);
  state.SetLabel(scenario_name + "/" + s.stances[stance].name + (warm ? " warm" : " cold"));
}

void Membership(benchmark::State& state, bool with_margin) {
  const Scenario s = Sample("wall_push");
  RobustLp lp(RobustModel(s, s.stances[0]));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 256; ++i) points.push_back(Vec3(u(rng), u(rng), 1.0 + u(rng)));
  std::size_t next = 0;
  long lps = 0, iterations = 0, robust = 0;
  for (auto _ : state) {
    const RobustnessResult r = lp.Check(points[next++ % points.size()], with_margin);
    benchmark::DoNotOptimize(r.robust);
    ++lps;
    iterations += r.iterations;
    robust += r.robust;
  }
  state.counters["iterations_per_check"] = static_cast<double>(iterations) / static_cast<double>(lps);
  state.counters["robust_fraction"] = static_cast<double>(robust) / static_cast<double>(lps);
}

// Warm vs cold on the same 200 directions, in this process: the ratio is what matters.
void PrintWarmColdRatio() {
  const Scenario s = Sample("wall_push");
  const auto directions = Directions(200, 3);
  double times[2] = {0.0, 0.0};
  long iterations[2] = {0, 0};
  for (int warm = 0; warm < 2; ++warm) {
    RobustLp lp(RobustModel(s, s.stances[0]));
    lp.Support(directions.back());
    const auto start = std::chrono::steady_clock::now();
    for (const Vec3& d : directions) {
      if (!warm) lp.ResetSupportBasis();
      iterations[warm] += lp.Support(d).iterations;
    }
    times[warm] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  std::printf("wall_push support LPs (200 directions): cold %.3f ms/LP, %.1f iterations/LP; warm %.3f ms/LP, "
              "%.1f iterations/LP; cold/warm time ratio %.2f, iteration ratio %.2f\n",
              times[0] / 200, iterations[0] / 200.0, times[1] / 200, iterations[1] / 200.0, times[0] / times[1],
              static_cast<double>(iterations[0]) / static_cast<double>(iterations[1]));
}

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  using namespace polystance;
  for (bool warm : {false, true})
    benchmark::RegisterBenchmark(warm ? "SupportWarm/wall_push" : "SupportCold/wall_push",
                                 [warm](benchmark::State& st) { SupportQueries(st, "wall_push", 0, warm); })
        ->Unit(benchmark::kMicrosecond);
  for (const char* name : {"ridge", "stairs_handrail"}) {
    const Scenario s = Sample(name);
    for (std::size_t i = 0; i < s.stances.size(); ++i)
      benchmark::RegisterBenchmark(("SupportWarm/" + std::string(name) + "/" + s.stances[i].name).c_str(),
                                   [name = std::string(name), i](benchmark::State& st) { SupportQueries(st, name, i, true); })
          ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("Membership/wall_push", [](benchmark::State& st) { Membership(st, false); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("MembershipAndMargin/wall_push", [](benchmark::State& st) { Membership(st, true); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintWarmColdRatio();
  return 0;
}
