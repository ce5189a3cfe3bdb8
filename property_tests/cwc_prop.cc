// The exact projection and the exact CWC describe the same rational set (spec/cwc.md CWC-009):
// inner ⊆ CWC ⊆ outer decided in rationals, the same emptiness, and equal vertex sets when the
// projection's exact gap is 0. The stances are trimmed to 3 point contacts (surfaces as points),
// 4 cone generators and 1 or 2 vertices of G; the exact projection runs at precision 0 with at most
// 40 iterations (a capped run still brackets S exactly).
// Cost: one case runs an exact projection and an exact CWC (up to ~1 s in release), so this
// property runs a tenth of RC_PARAMS' max_success (20 cases in CI) to stay under a minute in
// release and under ASan. RC_PARAMS sets the seed and the count.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "polystance/stability_exact/exact_cwc.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/testing/random_stances.h"

namespace polystance {
namespace {

void ExactProjectionBracketsTheExactCwc() {
  const unsigned seed = *rc::gen::inRange<unsigned>(0, 1u << 30);
  // One case in three: G = {a_1} (P is a prism over a polygon, few facets) and the all-rational
  // loop, whose finished runs can end with gap exactly 0 (then the vertex sets must be equal);
  // else G = {±a e_x} and the floating loop.
  const bool exact_loop = *rc::gen::inRange(0, 3) == 0;
  std::mt19937 rng(seed);
  const Scenario s = testing::TrimmedStance(testing::RandomStanceScenario(rng), 3, 4, exact_loop ? 1 : 2, true);
  ExactPolyhedronOptions eo;
  eo.projection.precision = 0.0;
  eo.projection.max_iterations = 40;
  eo.loop = exact_loop ? ExactLoop::kExact : ExactLoop::kFloatingCertified;
  const ExactPolyhedron p = ComputeExactPolyhedron(s, 0, eo);
  const ExactCwcPolyhedron c = ComputeExactCwcPolyhedron(s, 0);
  RC_TAG(exact_loop ? "exact loop" : "floating loop", ToString(p.status), ToString(c.status));
  RC_ASSERT(c.status != CwcStatus::kNumericalFailure);
  // Exactly empty S (an infeasible exact LP) has no CWC interior; the CWC's empty/degenerate split
  // is by a δ relaxation (CWC-004), so either is allowed.
  if (p.status == ProjectionStatus::kEmpty) RC_ASSERT(c.status == CwcStatus::kEmpty || c.status == CwcStatus::kDegenerate);
  if (p.status != ProjectionStatus::kOk && p.status != ProjectionStatus::kIterationLimit) return;
  RC_ASSERT(c.status == CwcStatus::kOk);  // vol(inner) > 0 and inner ⊆ S
  std::string why;
  const bool inner_in_cwc = ExactlyWithin(p.inner, c.polytope, &why);  // I ⊆ S
  RC_LOG() << why;
  RC_ASSERT(inner_in_cwc);
  const bool cwc_in_outer = ExactlyWithin(c.polytope, p.outer, &why);  // S ⊆ O
  RC_LOG() << why;
  RC_ASSERT(cwc_in_outer);
  RC_CLASSIFY(p.gap_volume == "0", "zero gap");
  if (p.gap_volume == "0") {
    auto inner = p.inner.vertices, cwc = c.polytope.vertices;
    std::sort(inner.begin(), inner.end());
    std::sort(cwc.begin(), cwc.end());
    RC_ASSERT(inner == cwc);
  }
}

TEST(CwcProperties, CWC_009_ExactProjectionBracketsTheExactCwc) {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = std::max(1, params.maxSuccess / 10);
  rc::detail::TestMetadata metadata;
  metadata.id = "CwcProperties/CWC_009_ExactProjectionBracketsTheExactCwc";
  metadata.description = "CWC_009_ExactProjectionBracketsTheExactCwc";
  const auto result = rc::detail::checkTestable(&ExactProjectionBracketsTheExactCwc, metadata, params);
  if (!result.template is<rc::detail::SuccessResult>()) {
    std::ostringstream message;
    rc::detail::printResultMessage(result, message);
    FAIL() << message.str();
  } else {
    rc::detail::printResultMessage(result, std::cout);
    std::cout << "\n";
  }
}

}  // namespace
}  // namespace polystance
