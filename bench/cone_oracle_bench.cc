// The exact-cone oracle (spec/cone_oracle.md) against LP membership (RobustLp::Check, STB-005) on
// the same CoM positions: per sample stance, points of its linearized inner polyhedron (vertices
// pulled 5 % toward the centroid, and the centroid), the median time per call of each, and their
// ratio, in the same process. Run: build/release/bench/cone_oracle_bench
//   POLYSTANCE_ECO_RUNS=N passes over the points per measurement (default 5).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "polystance/cone_oracle/exact_cone_oracle.h"
#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance {
namespace {

Scenario Sample(const char* name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

struct Case {
  std::string name;
  Scenario scenario;
  std::size_t stance = 0;
  std::vector<Vec3> points;
};

std::vector<Case> Cases() {
  std::vector<Case> out;
  for (const char* sample : {"flat_square", "ridge", "wall_push", "stairs_handrail"}) {
    const Scenario s = Sample(sample);
    for (std::size_t k = 0; k < s.stances.size(); k += 3) {  // every third stance keeps it short
      RobustPolyhedronOptions options;
      options.method = PolyhedronMethod::kPrisms;
      options.projection.precision = 1e-2;
      const RobustPolyhedron p = ComputeRobustPolyhedron(s, k, options);
      if (p.status() != ProjectionStatus::kOk) continue;
      Case c{std::string(sample) + "/" + s.stances[k].name, s, k, {}};
      Vec3 centroid = Vec3::Zero();
      for (const auto& v : p.projection.inner.vertices) centroid += Vec3(v.x, v.y, v.z);
      centroid /= static_cast<double>(p.projection.inner.vertices.size());
      for (const auto& v : p.projection.inner.vertices) c.points.push_back(Vec3(v.x, v.y, v.z) + 0.05 * (centroid - Vec3(v.x, v.y, v.z)));
      c.points.push_back(centroid);
      out.push_back(c);
    }
  }
  return out;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median over `runs` passes of the time per call [µs] of `call` over the points.
template <class Call>
double MicrosecondsPerCall(const std::vector<Vec3>& points, int runs, Call call) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto a = std::chrono::steady_clock::now();
    for (const Vec3& c : points) call(c);
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count() /
                static_cast<double>(points.size()));
  }
  return Median(t);
}

void Report() {
  const char* env = std::getenv("POLYSTANCE_ECO_RUNS");
  const int runs = env != nullptr ? std::max(1, std::atoi(env)) : 5;
  std::printf("%-34s %6s %12s %12s %8s %8s %10s\n", "stance", "points", "oracle_us", "lp_us", "ratio", "found",
              "lm_iters");
  for (const Case& c : Cases()) {
    const RobustModel model(c.scenario, c.scenario.stances[c.stance]);
    ExactConeOracle oracle{RobustModel(model)};
    RobustLp lp{RobustModel(model)};
    int found = 0, robust = 0;
    long iterations = 0;
    for (const Vec3& p : c.points) {
      const ExactConeResult r = oracle.Find(p);
      found += r.found() ? 1 : 0;
      iterations += r.iterations;
      robust += lp.Check(p, false).robust ? 1 : 0;
    }
    const double oracle_us = MicrosecondsPerCall(c.points, runs, [&](const Vec3& p) { benchmark::DoNotOptimize(oracle.Find(p)); });
    const double lp_us = MicrosecondsPerCall(c.points, runs, [&](const Vec3& p) { benchmark::DoNotOptimize(lp.Check(p, false)); });
    std::printf("%-34s %6zu %12.1f %12.1f %8.2f %5d/%-3d %9.1f\n", c.name.c_str(), c.points.size(), oracle_us, lp_us,
                oracle_us / lp_us, found, robust, static_cast<double>(iterations) / static_cast<double>(c.points.size()));
  }
}

void ExactConeRidge(benchmark::State& state) {
  const Scenario s = Sample("ridge");
  ExactConeOracle oracle(RobustModel(s, s.stances[0]));
  RobustLp lp(RobustModel(s, s.stances[0]));
  const Vec3 c = 0.5 * (lp.Support(Vec3(0, 0, 1)).point + lp.Support(Vec3(0, 0, -1)).point);
  for (auto _ : state) benchmark::DoNotOptimize(oracle.Find(c));
}
BENCHMARK(ExactConeRidge)->Unit(benchmark::kMicrosecond);

void LpMembershipRidge(benchmark::State& state) {
  const Scenario s = Sample("ridge");
  RobustLp lp(RobustModel(s, s.stances[0]));
  const Vec3 c = 0.5 * (lp.Support(Vec3(0, 0, 1)).point + lp.Support(Vec3(0, 0, -1)).point);
  for (auto _ : state) benchmark::DoNotOptimize(lp.Check(c, false));
}
BENCHMARK(LpMembershipRidge)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace polystance

int main(int argc, char** argv) {
  polystance::Report();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
