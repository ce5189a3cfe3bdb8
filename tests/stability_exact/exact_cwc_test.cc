// The CWC method in rationals (spec/cwc.md CWC-007): the analytic force-bounded square, agreement
// with the floating CWC, exact strings.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability/robust_model.h"
#include "polystance/stability_exact/exact_cwc.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::BoundedSquare;
using testing::FlatSquare;
using testing::Sample;

double Diagonal(const Scenario& s) { return (s.com_box.max() - s.com_box.min()).norm(); }

// Same status, except that a set without interior within the floating tolerances (double
// `degenerate` or `empty`) may be exactly a sliver (`ok`, volume ≤ 1e−9 · diagonal³) or exactly
// flat the other way; when both are ok, the rounded exact polytope within 1e−7 · box diagonal of
// the floating one (Hausdorff both ways) and the volumes within 1e−7 relative.
void ExpectSameAsDouble(const Scenario& s, const std::string& what, int* compared_ok) {
  const CwcPolyhedron d = ComputeCwcPolyhedron(s, 0);
  const ExactCwcPolyhedron e = ComputeExactCwcPolyhedron(s, 0);
  EXPECT_EQ(e.lifted_coordinates, d.lifted_coordinates) << what;
  const auto flat = [](CwcStatus st) { return st == CwcStatus::kEmpty || st == CwcStatus::kDegenerate; };
  if (flat(d.status) && e.status == CwcStatus::kOk) {
    EXPECT_LE(e.polytope.volume_value, 1e-9 * std::pow(Diagonal(s), 3)) << what;
    return;
  }
  if (flat(d.status) && flat(e.status)) return;
  ASSERT_EQ(ToString(e.status), std::string(ToString(d.status))) << what << ": " << e.message << " / " << d.message;
  if (d.status != CwcStatus::kOk) return;
  ++*compared_ok;
  EXPECT_LE(geometry::Hausdorff(e.polytope.rounded, d.polytope).distance, 1e-7 * Diagonal(s)) << what;
  EXPECT_NEAR(e.polytope.volume_value, d.volume, 1e-7 * std::abs(d.volume) + 1e-12) << what;
  EXPECT_EQ(e.polytope.vertices.size(), e.polytope.rounded.vertices.size());
  EXPECT_EQ(e.halfspaces.size(), e.rounded_halfspaces.size());
}

TEST(ExactCwc, CWC_007_BoundedSquareIsTheDiamondPrismExactly) {
  // W = 64 · 8 = 512 N and f0 = 32 N: the LP's bounds f0/W and (W/2 − f0)/W are exact, so the exact
  // set is exactly the diamond prism (with W = 58 · 9.81 the rounded bounds cut its corners).
  const double h = 0.25, z0 = 0.0, z1 = 1.0, f0 = 32.0;
  const Scenario s = BoundedSquare(h, f0, Vec3(-1, -1, z0), Vec3(1, 1, z1), 64.0, 8.0);
  const ExactCwcPolyhedron r = ComputeExactCwcPolyhedron(s, 0);
  ASSERT_EQ(r.status, CwcStatus::kOk) << r.message;
  EXPECT_EQ(r.lifted_coordinates, 4);
  ASSERT_EQ(r.polytope.vertices.size(), 8u) << r.BriefReport();
  const double rho = h * (1 - 4 * f0 / 512.0);  // 3h/4
  for (const auto& v : r.polytope.rounded.vertices) {
    EXPECT_NEAR(std::abs(v.x) + std::abs(v.y), rho, 1e-12);
    EXPECT_NEAR(std::abs(v.x) * std::abs(v.y), 0.0, 1e-12);  // on an axis
    EXPECT_TRUE(v.z == z0 || v.z == z1);
  }
  // The box bounds are exact: z = 0 and z = 1 come out as the strings "0" and "1".
  for (const auto& v : r.polytope.vertices) EXPECT_TRUE(v[2] == "0" || v[2] == "1") << v[2];
  EXPECT_NEAR(r.polytope.volume_value, 2 * rho * rho * (z1 - z0), 1e-12);
  EXPECT_EQ(r.halfspaces.size(), 4u);
  EXPECT_TRUE(r.touches_box);
}

TEST(ExactCwc, CWC_007_AgreesWithTheFloatingCwc) {
  int ok = 0;
  ExpectSameAsDouble(FlatSquare(0.15, 0.5, 1.5, Vec3(-1, -1, 0.0), Vec3(1, 1, 1.0)), "flat square", &ok);
  ExpectSameAsDouble(BoundedSquare(0.2, 10.0, Vec3(-1, -1, 0.1), Vec3(1, 1, 1.2)), "bounded square", &ok);
  EXPECT_EQ(ok, 2);
  // The apex of the flat-square pyramid is at z = h/k: a box above it holds no robust CoM.
  ExpectSameAsDouble(FlatSquare(0.1, 10.0, 0.5, Vec3(-1, -1, 0.1 * 9.81 / 0.5 + 0.1), Vec3(1, 1, 4)), "empty", &ok);
  std::mt19937 rng(31);
  int bounded = 0;
  for (int t = 0; t < 12; ++t) {
    // Three contacts, surfaces as points, 4 generators, 2 vertices of G: the rationals stay small.
    const Scenario s = testing::TrimmedStance(testing::RandomStanceScenario(rng), 3, 4, 2, true);
    bounded += RobustModel(s, s.stances[0]).bounded_points().empty() ? 0 : 1;
    ExpectSameAsDouble(s, "random " + std::to_string(t), &ok);
  }
  EXPECT_GE(bounded, 2);
  EXPECT_GE(ok, 5);  // full-dimensional cases compared by distance
}

TEST(ExactCwc, CWC_007_OptionsAndStanceIndex) {
  CwcOptions bad;
  bad.degenerate_relaxation = 1.0;
  EXPECT_EQ(ComputeExactCwcPolyhedron(Sample("flat_square"), 0, bad).status, CwcStatus::kInvalidOptions);
  EXPECT_THROW(ComputeExactCwcPolyhedron(Sample("flat_square"), 99), std::out_of_range);
  CwcOptions small;
  small.dd.max_rays = 10;
  const ExactCwcPolyhedron capped = ComputeExactCwcPolyhedron(Sample("wall_push"), 0, small);
  EXPECT_EQ(capped.status, CwcStatus::kNumericalFailure);
  EXPECT_NE(capped.message.find("max_rays"), std::string::npos) << capped.message;
}

}  // namespace
}  // namespace polystance
