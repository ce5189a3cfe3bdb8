// Scenario loader fuzzer: bytes → parse → schema → semantics (spec/ci.md FUZ-001).
// Checks: FUZ-001, SCN-019, SCN-020
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "polystance/core/scenario_io.h"

namespace {

void Fail(const char* why) {
  std::fprintf(stderr, "scenario_fuzzer invariant broken: %s\n", why);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 16)) return 0;  // scenario files are small; bound the work per input
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto result = polystance::LoadScenarioFromString(text);
  if (result.ok() != result.scenario.has_value()) Fail("status and scenario disagree");
  if (result.ok() != result.problems.empty()) Fail("an accepted file has problems, or a rejected one none");
  for (const auto& problem : result.problems)
    if (problem.path.empty() || problem.reason.empty()) Fail("a problem without path or reason");
  if (result.ok()) {
    const auto again = polystance::LoadScenarioFromString(polystance::ScenarioToJson(*result.scenario).dump());
    if (!again.ok()) Fail("the re-serialised scenario does not load");
    if (!(*again.scenario == *result.scenario)) Fail("the round trip changed the scenario");
  }
  return 0;
}
