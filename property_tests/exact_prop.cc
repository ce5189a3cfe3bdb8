// Floating vs exact robust polyhedra on random contact sets (spec/exact_polyhedron.md EXP-003):
// same status, each inner inside the other's outer, and the Hausdorff distance between the two
// inner polyhedra within the bound max(d_H(I, O)) of the two results. The sets are trimmed to
// 2–3 contacts, 4 cone generators and 2 vertices of G (±a e_x) so that the exact path stays cheap
// (CI runs 200 cases in release and under ASan).
// RC_PARAMS sets the seed and the count.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/testing/random_stances.h"

namespace polystance {
namespace {

Scenario SmallRandomStance(unsigned seed) {
  std::mt19937 rng(seed);
  // ≤ 3 contacts, 4-sided cones, 2 vertices of G: small enough for the exact loop.
  return testing::TrimmedStance(testing::RandomStanceScenario(rng), 3, 4, 2, false);
}

double Excursion(const geometry::Polytope3d& inner, const geometry::Polytope3d& outer) {
  double worst = 0.0;
  for (const auto& v : inner.vertices)
    for (const auto& h : outer.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, v) - h.offset);
  return worst;
}

RC_GTEST_PROP(ExactProperties, EXP_003_FloatingAndExactAgreeWithinTheirGaps, ()) {
  const unsigned seed = *rc::gen::inRange<unsigned>(0, 1u << 30);
  const Scenario s = SmallRandomStance(seed);
  RobustPolyhedronOptions fo;
  fo.projection.precision = 1e-2;
  ExactPolyhedronOptions eo;
  eo.projection.precision = 1e-2;
  const RobustPolyhedron f = ComputeRobustPolyhedron(s, 0, fo);
  const ExactPolyhedron e = ComputeExactPolyhedron(s, 0, eo);
  RC_TAG(ToString(e.status));
  // A set with no interior may be empty exactly and a point within the floating tolerances, or
  // the reverse: then both say so (EXP-003).
  auto flat = [](ProjectionStatus st) { return st == ProjectionStatus::kEmpty || st == ProjectionStatus::kDegenerate; };
  RC_ASSERT(f.status() == e.status || (flat(f.status()) && flat(e.status)));
  RC_ASSERT(e.certified_queries + e.fallback_queries == e.support_queries);
  if (e.status != ProjectionStatus::kOk) return;
  const double tol = 1e-9 * (s.com_box.max() - s.com_box.min()).norm();
  RC_ASSERT(Excursion(f.projection.inner, e.outer.rounded) <= tol);
  RC_ASSERT(Excursion(e.inner.rounded, f.projection.outer) <= tol);
  RC_ASSERT(e.gap_volume_value >= 0.0);
  // I_e ⊆ S ⊆ O_f, so every point of I_e is within d_H(I_f, O_f) of I_f, and symmetrically.
  const double bound = std::max(f.hausdorff, geometry::Hausdorff(e.inner.rounded, e.outer.rounded).distance);
  RC_ASSERT(geometry::Hausdorff(f.projection.inner, e.inner.rounded).distance <= bound + tol);
}

}  // namespace
}  // namespace polystance
