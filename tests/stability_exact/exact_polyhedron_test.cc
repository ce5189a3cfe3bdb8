// The exact robust polyhedron (spec/exact_polyhedron.md EXP-*): exact recovery of a polytope,
// both loops and both support paths, agreement with the floating path, statuses and inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability_exact/exact_cwc.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/stability_exact/polyhedron_verifier.h"
#include "polystance/testing/random_stances.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::FlatSquare;
using testing::Sample;

const Vec3 kLo(-1, -1, 0.2), kHi(1, 1, 1.2);

ExactPolyhedronOptions Options(double precision, ExactLoop loop, ExactSupportPath path = ExactSupportPath::kCertified) {
  ExactPolyhedronOptions o;
  o.projection.precision = precision;
  o.loop = loop;
  o.support_path = path;
  return o;
}

// max over halfspaces of nᵀc − b for the rounded polytope (unit normals): > 0 outside.
double Violation(const geometry::Polytope3d& p, const geometry::Vec3d& c) {
  double worst = -INFINITY;
  for (const auto& h : p.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, c) - h.offset);
  return worst;
}

TEST(ExactPolyhedron, EXP_001_EXP_002_EXP_005_FlatSquareIsRecoveredExactlyByEveryLoopAndPath) {
  // A polytope: with precision 0 the exact loop ends with I = O = S, gap exactly 0. The floating
  // loop finds every vertex of S exactly (I = S) but cuts with rounded directions: S's side facets
  // have normals ∝ (w_z, 0, w_x) of the exact w'_j, no double direction is parallel to them, and
  // O exceeds S by a rounding (STB-011: the LP's data are exact).
  const Scenario s = FlatSquare(0.1, 10.0, 0.5, kLo, kHi);
  const double k = 0.5 / 9.81;
  const double volume = 4.0 / (3.0 * k) * (std::pow(0.1 - k * 0.2, 3) - std::pow(0.1 - k * 1.2, 3));
  std::string reference_volume;
  for (ExactLoop loop : {ExactLoop::kFloatingCertified, ExactLoop::kExact}) {
    for (ExactSupportPath path : {ExactSupportPath::kCertified, ExactSupportPath::kExactSimplex}) {
      // Precision 0: the exact support points and values even with short_coordinates (EXP-005).
      const ExactPolyhedron r = ComputeExactPolyhedron(s, 0, Options(0.0, loop, path));
      EXPECT_EQ(r.rounded_inner_points, 0);
      SCOPED_TRACE(std::string(ToString(loop)) + " " + ToString(path));
      ASSERT_EQ(r.status, ProjectionStatus::kOk) << r.message;
      if (loop == ExactLoop::kExact) {
        EXPECT_EQ(r.gap_volume, "0");
        EXPECT_EQ(r.inner.volume, r.outer.volume);
      } else {
        EXPECT_GE(r.gap_volume_value, 0.0);
        EXPECT_LE(r.gap_volume_value, 1e-15 * volume);
      }
      EXPECT_EQ(r.inner.vertices.size(), 8u);
      EXPECT_NEAR(r.inner.volume_value, volume, 1e-12);
      if (reference_volume.empty()) reference_volume = r.inner.volume;
      EXPECT_EQ(r.inner.volume, reference_volume);  // the same exact set, whichever way
      if (path == ExactSupportPath::kCertified) {
        EXPECT_EQ(r.certified_queries + r.fallback_queries, r.support_queries);
        EXPECT_GT(r.certified_queries, 0);
      } else {
        EXPECT_EQ(r.certified_queries + r.fallback_queries, 0);
      }
      for (std::size_t v = 0; v < r.inner.vertices.size(); ++v) {
        const auto& c = r.inner.rounded.vertices[v];
        EXPECT_NEAR(std::abs(c.x), 0.1 - k * c.z, 1e-12);
        EXPECT_NEAR(std::abs(c.y), 0.1 - k * c.z, 1e-12);
      }
    }
  }
}

TEST(ExactPolyhedron, EXP_003_AgreesWithTheFloatingPath) {
  const Scenario s = Sample("ridge");
  for (std::size_t stance : {std::size_t{0}, std::size_t{1}}) {
    RobustPolyhedronOptions fo;
    fo.projection.precision = 1e-3;
    const RobustPolyhedron f = ComputeRobustPolyhedron(s, stance, fo);
    const ExactPolyhedron e = ComputeExactPolyhedron(s, stance, Options(1e-3, ExactLoop::kFloatingCertified));
    ASSERT_EQ(f.status(), ProjectionStatus::kOk);
    ASSERT_EQ(e.status, ProjectionStatus::kOk) << e.message;
    // Each inner lies in the other's outer (up to the floating path's tolerances).
    for (const auto& v : e.inner.rounded.vertices) EXPECT_LE(Violation(f.projection.outer, v), 1e-9);
    for (const auto& v : f.projection.inner.vertices) EXPECT_LE(Violation(e.outer.rounded, v), 1e-9);
    EXPECT_LE(e.gap_volume_value, 1e-3 * 1.2);  // the floating loop stops on its own estimate of the gap
    EXPECT_NEAR(e.inner.volume_value, f.projection.inner_volume, 1e-3);
    EXPECT_GE(e.gap_volume_value, 0.0);
  }
}

TEST(ExactPolyhedron, EXP_003_GEO_016_RegressionHausdorffBetweenInnersNearTheBoundary) {
  // A random stance where a vertex of the floating inner polyhedron lies within rounding of the
  // exact inner's boundary: the face search of DistanceToPolytope missed the face it lies on and
  // reported 0.33 m instead of ~0 (bound: the larger d_H(I, O), 0.04 m).
  std::mt19937 rng(125502923u);
  Scenario s = testing::RandomStanceScenario(rng);
  s.friction_sides = 4;
  auto& contacts = s.stances[0].contacts;
  if (contacts.size() > 3) contacts.erase(contacts.begin() + 3, contacts.end());
  const auto& g = s.acceleration_polytope.vertices();
  s.acceleration_polytope = AccelerationPolytope(std::vector<Vec3>(g.begin(), g.begin() + 4));
  RobustPolyhedronOptions fo;
  fo.projection.precision = 1e-2;
  const RobustPolyhedron f = ComputeRobustPolyhedron(s, 0, fo);
  const ExactPolyhedron e = ComputeExactPolyhedron(s, 0, Options(1e-2, ExactLoop::kFloatingCertified));
  ASSERT_EQ(f.status(), ProjectionStatus::kOk);
  ASSERT_EQ(e.status, ProjectionStatus::kOk);
  const double bound = std::max(f.hausdorff, geometry::Hausdorff(e.inner.rounded, e.outer.rounded).distance);
  EXPECT_LE(geometry::Hausdorff(f.projection.inner, e.inner.rounded).distance, bound + 1e-9);
}

TEST(ExactPolyhedron, EXP_005_ShortCoordinatesKeepTheExactBoundsAtLowerCost) {
  // Short coordinates: the inner vertices are doubles proved in S exactly, the outer offsets
  // the exact support values rounded up. Same queries; O ⊇ the exact-values O; volumes within 1e−6.
  const Scenario s = Sample("ridge");
  ExactPolyhedronOptions exact_values = Options(1e-2, ExactLoop::kFloatingCertified);
  exact_values.short_coordinates = false;
  const ExactPolyhedron e = ComputeExactPolyhedron(s, 0, exact_values);
  const ExactPolyhedron r = ComputeExactPolyhedron(s, 0, Options(1e-2, ExactLoop::kFloatingCertified));
  ASSERT_EQ(e.status, ProjectionStatus::kOk) << e.message;
  ASSERT_EQ(r.status, ProjectionStatus::kOk) << r.message;
  EXPECT_EQ(e.rounded_inner_points, 0);
  EXPECT_EQ(r.support_queries, e.support_queries);
  EXPECT_EQ(r.certified_queries + r.fallback_queries, r.support_queries);
  EXPECT_GT(r.rounded_inner_points, 0);
  EXPECT_LE(r.rounded_inner_points, r.support_queries);
  // Most are proved by a tetrahedron of exact support points, not by a membership LP; the
  // verifier below rechecks each of them by its own exact LP.
  EXPECT_GT(r.tetrahedron_proved_points, r.rounded_inner_points / 2);
  EXPECT_LE(r.tetrahedron_proved_points, r.rounded_inner_points);
  EXPECT_GE(r.outer.volume_value, e.outer.volume_value * (1.0 - 1e-15));
  EXPECT_NEAR(r.outer.volume_value / e.outer.volume_value, 1.0, 1e-6);
  EXPECT_NEAR(r.inner.volume_value / e.inner.volume_value, 1.0, 1e-6);
  EXPECT_GE(r.gap_volume_value, 0.0);
  // Every inner vertex is then a double (rounded == exact): the verifier proves each in S.
  ASSERT_EQ(r.rounded_inner_points, r.support_queries);
  std::vector<Vec3> vertices;
  for (const auto& c : r.inner.rounded.vertices) vertices.emplace_back(c.x, c.y, c.z);
  const PolyhedronVerification v = VerifyPolyhedron(RobustModel(s, s.stances[0]), vertices, {});
  EXPECT_TRUE(v.certified) << v.message;
}

// The precision boost (EXP-006) only changes the basis the exact simplex starts from: the exact
// support values are the same, so on and off give inner and outer bounds of one S (each inner
// within the other's outer, exactly). Where the support LPs' optima are unique (ridge) the results
// are the same rationals; wall_push has ties (S has edges on the box floor that a query direction
// can be orthogonal to), where the exact simplex proves whichever optimal vertex its basis gives
// and the two runs go on from different points. On wall_push the boost saves exact pivots, and
// since a double basis is certified exactly before the boost runs (EXP-007), most queries there
// skip the long double solve.
TEST(ExactPolyhedron, EXP_006_EXP_007_PrecisionBoostGivesTheSameExactResultWithFewerExactPivots) {
  for (const char* name : {"ridge", "wall_push"}) {
    SCOPED_TRACE(name);
    const Scenario s = Sample(name);
    ExactPolyhedronOptions off = Options(1e-2, ExactLoop::kFloatingCertified);
    off.precision_boost = false;
    const ExactPolyhedron a = ComputeExactPolyhedron(s, 0, off);
    const ExactPolyhedron b = ComputeExactPolyhedron(s, 0, Options(1e-2, ExactLoop::kFloatingCertified));
    ASSERT_EQ(a.status, ProjectionStatus::kOk) << a.message;
    ASSERT_EQ(b.status, ProjectionStatus::kOk) << b.message;
    EXPECT_EQ(a.boost_iterations, 0);
    EXPECT_EQ(a.boost_queries, 0);
    EXPECT_EQ(a.boost_lp_ms, 0.0);
    EXPECT_GT(b.boost_lp_ms, 0.0);
    EXPECT_EQ(b.certified_queries + b.fallback_queries, b.support_queries);
    std::string why;
    EXPECT_TRUE(ExactlyWithin(a.inner, b.outer, &why)) << why;
    EXPECT_TRUE(ExactlyWithin(b.inner, a.outer, &why)) << why;
    EXPECT_LE(b.exact_iterations, a.exact_iterations);
    if (std::string(name) == "ridge") {
      EXPECT_EQ(b.support_queries, a.support_queries);
      EXPECT_EQ(b.inner.vertices, a.inner.vertices);
      EXPECT_EQ(b.inner.volume, a.inner.volume);
      EXPECT_EQ(b.outer.halfspaces, a.outer.halfspaces);
      EXPECT_EQ(b.outer.volume, a.outer.volume);
      EXPECT_EQ(b.gap_volume, a.gap_volume);
      EXPECT_GE(b.certified_queries, a.certified_queries);
    } else {
      // Measured behaviour (counts, not time): the double bases need exact pivots here.
      EXPECT_GT(a.fallback_queries, 0);
      EXPECT_LT(b.exact_iterations, a.exact_iterations);
      // EXP-007: only the queries the certifier did not settle went through the boost (all would
      // without it), and the boost certifies at least as many.
      EXPECT_GT(b.boost_queries, 0);
      EXPECT_LT(2 * b.boost_queries, b.support_queries);
      EXPECT_GE(b.certified_queries, a.certified_queries);
    }
  }
}

TEST(ExactPolyhedron, EXP_004_OutcomesAndInputs) {
  {  // a box that excludes every robust point: empty, from an exact infeasibility.
    const Scenario s = FlatSquare(0.1, 10.0, 0.5, Vec3(0.5, 0.5, 0.2), Vec3(1, 1, 1.2));
    for (ExactLoop loop : {ExactLoop::kFloatingCertified, ExactLoop::kExact})
      EXPECT_EQ(ComputeExactPolyhedron(s, 0, Options(1e-3, loop)).status, ProjectionStatus::kEmpty);
  }
  {  // collinear contacts with G = {0}: no interior.
    Scenario s = FlatSquare(0.1, 1.0, 0.5, kLo, kHi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    s.stances[0].contacts = {Contact::Point("a", Vec3(-0.1, 0, 0), Mat3::Identity(), 1.0),
                             Contact::Point("b", Vec3(0.1, 0, 0), Mat3::Identity(), 1.0)};
    for (ExactLoop loop : {ExactLoop::kFloatingCertified, ExactLoop::kExact}) {
      const ExactPolyhedron r = ComputeExactPolyhedron(s, 0, Options(1e-3, loop));
      EXPECT_EQ(r.status, ProjectionStatus::kDegenerate) << ToString(loop);
      EXPECT_TRUE(r.inner.vertices.empty());
    }
  }
  const Scenario s = FlatSquare(0.1, 10.0, 0.5, kLo, kHi);
  ExactPolyhedronOptions bad;
  bad.projection.precision = -1.0;
  const ExactPolyhedron r = ComputeExactPolyhedron(s, 0, bad);
  EXPECT_EQ(r.status, ProjectionStatus::kInvalidOptions);
  EXPECT_NE(r.message.find("precision"), std::string::npos);
  bad = ExactPolyhedronOptions{};
  bad.max_exact_iterations = -1;
  EXPECT_NE(ComputeExactPolyhedron(s, 0, bad).message.find("max_exact_iterations"), std::string::npos);
  EXPECT_THROW(ComputeExactPolyhedron(s, 7), std::out_of_range);
}

}  // namespace
}  // namespace polystance
