// Exact verifier benchmark and the issue-4 done-when report (spec/stability_exact.md VER-009):
// every floating polyhedron of the sample scenarios ridge and stairs_handrail (all stances,
// methods projection and prisms) and of N random contact sets is verified exactly; prints counts,
// the certified fraction, the fast-certified fraction of the exact LPs and the verify/floating
// time ratio. Run: build/release/bench/verifier_bench [--benchmark_filter=...]
//   POLYSTANCE_VERIFY_SWEEP=N random contact sets (default 1000; 0 skips them);
//   POLYSTANCE_SWEEP_METHOD=projection|prisms|both the method on the random sets (default both);
//   POLYSTANCE_VERIFY_SAMPLES=0 skips the sample scenarios;
//   POLYSTANCE_CERTIFICATION_MARGIN=δ the floating path's margin (default: the option's default).
//   POLYSTANCE_VERIFY_STATUS=s verifies only the floating results of status s (e.g. degenerate).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/stability_exact/polyhedron_verifier.h"
#include "polystance/testing/random_stances.h"

namespace polystance {
namespace {

Scenario Sample(const char* name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

RobustPolyhedronOptions Floating(PolyhedronMethod method) {
  RobustPolyhedronOptions o;
  o.method = method;
  if (const char* margin = std::getenv("POLYSTANCE_CERTIFICATION_MARGIN")) o.certification_margin = std::atof(margin);
  return o;
}

struct Tally {
  int polyhedra = 0, certified = 0, exact_lps = 0, fast = 0, fallbacks = 0;
  double floating_ms = 0.0, verify_ms = 0.0;
  std::map<std::string, int> statuses, failure_kinds;
  std::vector<std::string> failures;

  void Add(const std::string& label, const RobustPolyhedron& r, const PolyhedronVerification& v) {
    ++polyhedra;
    certified += v.certified ? 1 : 0;
    exact_lps += v.exact_lps;
    fast += v.fast_certified;
    fallbacks += v.fallbacks;
    floating_ms += r.time_ms;
    verify_ms += v.time_ms;
    ++statuses[ToString(r.status())];
    for (const auto& f : v.failures) ++failure_kinds[ToString(f.kind)];
    if (!v.certified) failures.push_back(label + ": " + v.message);
  }
  void Print(const char* title) const {
    std::printf("%s: %d polyhedra, %d certified (%.2f%%); %d exact LPs, %.2f%% fast-certified, %d fallbacks; "
                "floating %.1f ms, verify %.1f ms, ratio %.1f\n",
                title, polyhedra, certified, polyhedra ? 100.0 * certified / polyhedra : 0.0, exact_lps,
                exact_lps ? 100.0 * fast / exact_lps : 0.0, fallbacks, floating_ms, verify_ms,
                floating_ms > 0 ? verify_ms / floating_ms : 0.0);
    for (const auto& [status, n] : statuses) std::printf("  status %s: %d\n", status.c_str(), n);
    for (const auto& [kind, n] : failure_kinds) std::printf("  failure %s: %d\n", kind.c_str(), n);
    for (std::size_t i = 0; i < failures.size() && i < 20; ++i) std::printf("  %s\n", failures[i].c_str());
  }
};

// The done-when report, run once: samples, then random sets.
void DoneWhenReport(benchmark::State& state) {
  const char* sweep_env = std::getenv("POLYSTANCE_VERIFY_SWEEP");
  const int count = sweep_env ? std::atoi(sweep_env) : 1000;
  const char* method_env = std::getenv("POLYSTANCE_SWEEP_METHOD");
  const std::string methods = method_env ? method_env : "both";
  for (auto _ : state) {
    Tally samples, random;
    const char* samples_env = std::getenv("POLYSTANCE_VERIFY_SAMPLES");
    for (const char* name : {"ridge", "stairs_handrail"}) {
      if (samples_env && std::atoi(samples_env) == 0) break;
      const Scenario s = Sample(name);
      for (std::size_t i = 0; i < s.stances.size(); ++i)
        for (PolyhedronMethod method : {PolyhedronMethod::kProjection, PolyhedronMethod::kPrisms}) {
          const RobustPolyhedron r = ComputeRobustPolyhedron(s, i, Floating(method));
          samples.Add(std::string(name) + "/" + s.stances[i].name + "/" + ToString(method), r,
                      VerifyRobustPolyhedron(s, i, r));
        }
    }
    samples.Print("samples (ridge, stairs_handrail; projection and prisms)");
    std::fflush(stdout);
    const std::vector<Scenario> sets = testing::RandomStanceScenarios(20261215, count);
    // POLYSTANCE_VERIFY_FIRST = k verifies sets k … count − 1 only, so that a sweep can be split
    // over processes (same sets: the generator is seeded once for all count).
    const char* first_env = std::getenv("POLYSTANCE_VERIFY_FIRST");
    const std::size_t first = first_env ? static_cast<std::size_t>(std::max(0, std::atoi(first_env))) : 0;
    // POLYSTANCE_VERIFY_STATUS = s verifies only the floating results of status s (e.g.
    // degenerate), to re-check one kind of claim without the cost of the others.
    const char* status_env = std::getenv("POLYSTANCE_VERIFY_STATUS");
    for (std::size_t n = first; n < sets.size(); ++n)
      for (PolyhedronMethod method : {PolyhedronMethod::kProjection, PolyhedronMethod::kPrisms}) {
        if (methods != "both" && methods != ToString(method)) continue;
        const RobustPolyhedron r = ComputeRobustPolyhedron(sets[n], 0, Floating(method));
        if (status_env && std::string(status_env) != ToString(r.status())) continue;
        random.Add("random set " + std::to_string(n) + "/" + ToString(method), r, VerifyRobustPolyhedron(sets[n], 0, r));
        if (random.polyhedra % 10 == 0) {  // a running tally, so that a long sweep shows progress
          std::printf("  ... %d random polyhedra, %d certified\n", random.polyhedra, random.certified);
          std::fflush(stdout);
        }
      }
    random.Print(("random contact sets (" + std::to_string(count) + ", " + methods + ")").c_str());
    state.counters["certified"] = samples.certified + random.certified;
    state.counters["polyhedra"] = samples.polyhedra + random.polyhedra;
  }
}
BENCHMARK(DoneWhenReport)->Iterations(1)->Unit(benchmark::kMillisecond);

// One sample polyhedron: floating computation vs its exact verification (the ratio in one process).
void VerifyRidgeStance(benchmark::State& state) {
  const Scenario s = Sample("ridge");
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, Floating(PolyhedronMethod::kProjection));
  PolyhedronVerification v;
  for (auto _ : state) v = VerifyRobustPolyhedron(s, 0, r);
  state.counters["certified"] = v.certified;
  state.counters["floating_ms"] = r.time_ms;
  state.counters["exact_lps"] = v.exact_lps;
  state.counters["fast_certified"] = v.fast_certified;
}
BENCHMARK(VerifyRidgeStance)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace polystance

BENCHMARK_MAIN();
