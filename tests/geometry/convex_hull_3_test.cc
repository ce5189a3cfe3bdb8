// Incremental 3D hull over double: brute-force comparisons, degenerate inputs, determinism.

#include "polystance/geometry/convex_hull_3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include "polystance/testing/geometry_random.h"

namespace polystance::geometry {
namespace {

using Hull = ConvexHull3<double>;
using testing::CubeVertices;
using testing::RandomPointsInCube;
using testing::RandomPointsOnSphere;

// Every point is inside or on (≤ τ for every facet) and every facet's vertices are on its plane.
void ExpectValidHull(const Hull& hull, const std::vector<Vec3d>& points) {
  ASSERT_EQ(hull.status(), HullStatus::kOk);
  const double tol = hull.tolerance();
  for (const auto& f : hull.facets()) {
    EXPECT_NEAR(std::sqrt(SquaredNorm(f.normal)), 1.0, 1e-12);
    for (int v : f.vertices) EXPECT_NEAR(hull.SignedDistance(f, hull.points()[v]), 0.0, 4 * tol);
    for (const auto& p : points) EXPECT_LE(hull.SignedDistance(f, p), tol);
    // Neighbour links are symmetric and share the edge reversed.
    for (int e = 0; e < 3; ++e) {
      const auto& g = hull.facets()[f.neighbors[e]];
      int a = f.vertices[e], b = f.vertices[(e + 1) % 3];
      bool found = false;
      for (int k = 0; k < 3; ++k) found |= (g.vertices[k] == b && g.vertices[(k + 1) % 3] == a);
      EXPECT_TRUE(found);
    }
  }
  // Euler: a closed triangulated sphere has F = 2V − 4.
  EXPECT_EQ(hull.facets().size(), 2 * hull.Vertices().size() - 4);
}

TEST(ConvexHull3, GEO_002_GEO_006_Tetrahedron) {
  Hull hull;
  std::vector<Vec3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_EQ(hull.Build(pts), HullStatus::kOk);
  ExpectValidHull(hull, pts);
  EXPECT_EQ(hull.facets().size(), 4u);
  EXPECT_NEAR(hull.Volume(), 1.0 / 6.0, 1e-15);
  // Outward normals: the face on z = 0 has normal −e_z and offset 0.
  bool found = false;
  for (const auto& f : hull.facets()) {
    if (std::abs(f.normal.z + 1.0) < 1e-12) {
      found = true;
      EXPECT_NEAR(f.offset, 0.0, 1e-15);
    }
  }
  EXPECT_TRUE(found);
}

TEST(ConvexHull3, GEO_001_GEO_002_DegenerateInputsReportDegenerate) {
  Hull hull;
  EXPECT_EQ(hull.status(), HullStatus::kNotRun);
  EXPECT_EQ(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), HullStatus::kDegenerate);
  // Coplanar (z = 0).
  EXPECT_EQ(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}}),
            HullStatus::kDegenerate);
  // Collinear.
  EXPECT_EQ(hull.Build({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}), HullStatus::kDegenerate);
  // All duplicates.
  EXPECT_EQ(hull.Build({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}), HullStatus::kDegenerate);
  // Coplanar within τ = 1e-10·L is still degenerate; 1e-6 off the plane is not.
  EXPECT_EQ(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-12}}), HullStatus::kDegenerate);
  EXPECT_EQ(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-6}}), HullStatus::kOk);
  // Insert before a valid build does nothing.
  Hull fresh;
  EXPECT_EQ(fresh.Insert({0, 0, 0}).outcome, InsertOutcome::kNotBuilt);
}

TEST(ConvexHull3, GEO_022_ContractViolations) {
  Hull hull;
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, nan, 0}, {0, 0, 1}}), std::invalid_argument);
  ASSERT_EQ(hull.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), HullStatus::kOk);
  EXPECT_THROW(hull.Insert({std::numeric_limits<double>::infinity(), 0, 0}), std::invalid_argument);
  HullOptions bad;
  bad.relative_tolerance = -1;
  std::string why;
  EXPECT_FALSE(bad.Validate(&why));
  EXPECT_NE(why.find("relative_tolerance"), std::string::npos);
  Hull h2(bad);
  EXPECT_EQ(h2.Build(CubeVertices()), HullStatus::kInvalidOptions);
}

TEST(ConvexHull3, GEO_004_GEO_006_GEO_007_CubeWithInteriorPoints) {
  std::vector<Vec3d> pts = CubeVertices();
  for (const auto& p : RandomPointsInCube(50, 7)) pts.push_back(Vec3d{0.005, 0.005, 0.005} + 0.495 * (p + Vec3d{1, 1, 1}));
  std::mt19937_64 rng(3);
  std::shuffle(pts.begin(), pts.end(), rng);
  Hull hull;
  ASSERT_EQ(hull.Build(pts), HullStatus::kOk);
  ExpectValidHull(hull, pts);
  EXPECT_NEAR(hull.Volume(), 1.0, 1e-12);
  EXPECT_EQ(hull.Vertices().size(), 8u);
  EXPECT_EQ(hull.facets().size(), 12u);
  auto merged = hull.MergedFacets();
  ASSERT_EQ(merged.size(), 6u);
  for (const auto& m : merged) {
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.triangle_ids.size(), 2u);
    // Counter-clockwise seen from outside: the Newell normal points along the outward normal.
    Vec3d newell;
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
      newell = newell + Cross(hull.points()[m.vertices[k]],
                              hull.points()[m.vertices[(k + 1) % m.vertices.size()]]);
    }
    EXPECT_NEAR(Dot(newell, m.normal), 2.0, 1e-12);  // twice the unit area
  }
  Polytope3d poly = hull.ToPolytope();
  EXPECT_EQ(poly.vertices.size(), 8u);
  EXPECT_EQ(poly.faces.size(), 6u);
  EXPECT_NEAR(PolytopeVolume(poly), 1.0, 1e-12);
}

TEST(ConvexHull3, GEO_003_InsertOutsideInsideOnBoundary) {
  Hull hull;
  ASSERT_EQ(hull.Build(CubeVertices()), HullStatus::kOk);
  EXPECT_EQ(hull.Insert({0.5, 0.5, 0.5}).outcome, InsertOutcome::kInside);
  EXPECT_EQ(hull.Insert({0.5, 0.5, 1.0}).outcome, InsertOutcome::kOnBoundary);   // face centre
  EXPECT_EQ(hull.Insert({1.0, 1.0, 1.0}).outcome, InsertOutcome::kOnBoundary);   // duplicate
  EXPECT_EQ(hull.Insert({0.5, 0.5, 1.0 + 1e-12}).outcome, InsertOutcome::kOnBoundary);  // < τ
  auto r = hull.Insert({0.5, 0.5, 2.0});  // apex above the top face: a roof
  EXPECT_EQ(r.outcome, InsertOutcome::kAdded);
  EXPECT_EQ(r.facets_removed, 2);
  EXPECT_EQ(r.facets_added, 4);
  EXPECT_EQ(r.vertex, 8);
  EXPECT_NEAR(hull.Volume(), 1.0 + 1.0 / 3.0, 1e-12);
  EXPECT_EQ(hull.ExtremeVertices().size(), 9u);
  // Beyond everything: all old top vertices become interior, the hull is a new tetra-like shape.
  r = hull.Insert({0.5, 0.5, 100.0});
  EXPECT_EQ(r.outcome, InsertOutcome::kAdded);
  EXPECT_FALSE(hull.IsHullVertex(8));
  EXPECT_TRUE(hull.IsHullVertex(9));
  EXPECT_EQ(hull.source(9), 8 + 5);  // the sixth offer after a Build of 8 points (0-based)
  EXPECT_NEAR(hull.Volume(), 1.0 + 99.0 / 3.0, 1e-9);
}

TEST(ConvexHull3, GEO_003_LocateDoesNotInsert) {
  Hull hull;
  EXPECT_EQ(hull.Locate({0, 0, 0}), PointLocation::kOutside);  // not built
  ASSERT_EQ(hull.Build(CubeVertices()), HullStatus::kOk);
  EXPECT_EQ(hull.Locate({0.5, 0.5, 0.5}), PointLocation::kInside);
  EXPECT_EQ(hull.Locate({0.5, 0.5, 1.0}), PointLocation::kOnBoundary);
  EXPECT_EQ(hull.Locate({1.0, 1.0, 1.0}), PointLocation::kOnBoundary);
  EXPECT_EQ(hull.Locate({0.5, 0.5, 1.1}), PointLocation::kOutside);
  EXPECT_EQ(hull.facets().size(), 12u);
  EXPECT_EQ(hull.numerical_failures(), 0);
  EXPECT_THROW(hull.Locate({std::nan(""), 0, 0}), std::invalid_argument);
}

TEST(ConvexHull3, GEO_001_LengthScaleSetsTheTolerance) {
  // A micrometre cube: τ follows its own size by default.
  std::vector<Vec3d> small;
  for (const auto& p : CubeVertices(0.0, 1e-6)) small.push_back(p);
  Hull h;
  ASSERT_EQ(h.Build(small), HullStatus::kOk);
  EXPECT_NEAR(h.tolerance(), 1e-10 * std::sqrt(3.0) * 1e-6, 1e-22);
  EXPECT_EQ(h.Insert({0.5e-6, 0.5e-6, 1e-6 + 1e-15}).outcome, InsertOutcome::kAdded);
  // With a fixed length scale of 1 the same offset is within τ = 1e−10.
  HullOptions fixed;
  fixed.length_scale = 1.0;
  Hull g(fixed);
  ASSERT_EQ(g.Build(small), HullStatus::kOk);
  EXPECT_EQ(g.tolerance(), 1e-10);
  EXPECT_EQ(g.Insert({0.5e-6, 0.5e-6, 1e-6 + 1e-15}).outcome, InsertOutcome::kOnBoundary);
  HullOptions bad;
  bad.length_scale = -1;
  EXPECT_FALSE(bad.Validate(nullptr));
}

TEST(ConvexHull3, GEO_008_CoplanarAndCollinearInsertions) {
  Hull hull;
  ASSERT_EQ(hull.Build(CubeVertices()), HullStatus::kOk);
  // In the plane z = 1, beyond x = 1: the top face becomes a pentagon, the triangles stay planar.
  ASSERT_EQ(hull.Insert({2.0, 0.5, 1.0}).outcome, InsertOutcome::kAdded);
  std::vector<Vec3d> pts = CubeVertices();
  pts.push_back({2.0, 0.5, 1.0});
  ExpectValidHull(hull, pts);
  int pentagons = 0;
  for (const auto& m : hull.MergedFacets()) {
    if (std::abs(m.normal.z - 1.0) < 1e-12) {
      EXPECT_EQ(m.vertices.size(), 5u);
      ++pentagons;
    }
  }
  EXPECT_EQ(pentagons, 1);
  EXPECT_NEAR(hull.Volume(), 1.0 + 1.0 / 3.0, 1e-12);  // a pyramid on the face x = 1
  // On the line of the edge y = 0, z = 0: (1,0,0) is then inside the edge, not extreme.
  ASSERT_EQ(hull.Insert({3.0, 0.0, 0.0}).outcome, InsertOutcome::kAdded);
  auto extreme = hull.ExtremeVertices();
  auto is_extreme = [&](int v) { return std::count(extreme.begin(), extreme.end(), v) > 0; };
  EXPECT_FALSE(is_extreme(1));  // cube vertex (1,0,0)
  EXPECT_TRUE(is_extreme(0));
  Polytope3d poly = hull.ToPolytope();
  EXPECT_NEAR(PolytopeVolume(poly), hull.Volume(), 1e-12);
  for (const auto& face : poly.faces) EXPECT_GE(face.size(), 3u);
}

// Regression (found by the near-degenerate property): grid points jittered by ~τ. A point just
// beyond one triangle of a coplanar group, and outside it in the plane, used to get a cone facet
// folded over the coplanar neighbour — the hull turned inside out (a vertex 2.3 beyond a facet).
// Thin slivers (near-duplicates, near-collinear triples) had normals tilted by rounding. Fixed by
// growing the visible set across coplanar folds, long-double normals from the two shortest
// edges, the interior-point orientation check and the kThinFacetFactor·τ rules.
TEST(ConvexHull3, GEO_003_GEO_004_CoplanarFoldAndSliverRegression) {
  const std::vector<Vec3d> pts = {
      {0.99999999982956622, 2.000000000331168, -0.99999999948177043},
      {-2.999999999321036, -0.99999999916584437, -2.999999999495627},
      {1.1708663459165611e-09, -9.1590846704242234e-10, 1.9999999997602842},
      {1.0000000001995322, -3.0000000006249241, -3.0000000009990471},
      {-2.999999999046679, 2.0000000001967608, 2.9999999998406515},
      {1.5380611171211629e-10, -0.99999999913397464, 1.9999999992960946},
      {-2.999999999595393, -1.999999998823591, 1.999999999965359},
      {0.9999999988499183, 3.0000000007108336, 3.000000000620767},
      {-2.999999999321036, 3.0000000005417853, 2.0000000003270113},
      {1.999999999934875, 0.99999999893028546, -0.99999999870165468},
      {1.0000000008438552, -2.9999999986587, 1.9999999994554432},
      {1.9999999998129385, -0.99999999864345779, 1.0000000003311682},
      {-1.0000000001150082, -2.9999999993473634, 0.99999999930163708},
      {0.99999999982818055, 1.9999999991436741, 2.5911480081230406e-10},
      {1.0000000009408501, -1.1958078775455528e-09, -5.4594241454571012e-10},
      {-1.9999999994388156, -2.0000000002258593, -4.3786244415341219e-10},
      {2.9999999994235735, -7.6210235533030607e-10, -0.99999999897601155},
      {7.6210235533030607e-10, 1.9999999994568289, -2.0000000013509998},
      {2.0000000012290631, -1.073871500692704e-09, -3.0000000013482282},
      {-0.99999999915891613, -2.0000000003283969, 1.9999999996660607},
      {-2.0000000009200654, -1.0115176716202243e-09, -0.99999999949562679},
      {-2.0000000010184458, -1.0000000006540224, 1.0087463903281141e-09},
      {-1.0000000012872601, 3.0000000002147744, 3.0000000001967608},
      {-9.9904690580572845e-10, 1.9999999997020872, 2.0000000012484622},
      {-2.0000000009214509, 1.0000000007108336, 2.9999999999792153},
      {0.99999999982818055, -2.9999999998351088, 3.0000000005085301},
      {3.0000000004087641, -1.1085125168440815e-11, -3.9213630283359385e-10},
      {2.9999999990785491, -3.0000000011182122, -4.5726141319818361e-11},
      {2.9999999991034905, -1.9999999998475795, 1.0000000008064429},
      {1.0835709852150897e-09, -1.9999999992226556, 3.00000000034641}};
  Hull hull;
  ASSERT_EQ(hull.Build({{-4, -4, -4}, {4, -4, -4}, {-4, 4, -4}, {-4, -4, 4}}), HullStatus::kOk);
  std::vector<Vec3d> kept;
  for (const auto& p : pts) {
    if (hull.Insert(p).outcome != InsertOutcome::kNumericalFailure) kept.push_back(p);
  }
  EXPECT_GE(kept.size(), pts.size() - 3);
  EXPECT_EQ(hull.facets().size(), 2 * hull.Vertices().size() - 4);
  for (const auto& f : hull.facets()) {
    for (const auto& p : kept) {
      EXPECT_LE(hull.SignedDistance(f, p), Hull::kThinFacetFactor * hull.tolerance());
    }
  }
}

// Regression (hv fuzzer, CI rehearsal 2026-12-15; fuzz/corpus/hv/regression_coplanar_tilt.bin):
// eight points on the plane y = 0 to within ~τ/4 plus an apex. Each cone facet across the
// near-planar face took its own thin triangle's plane (tilted by ~τ/height); the tilts added up
// until a hull vertex lay 19τ beyond a facet of the same face. Cone facets that continue a
// coplanar facet now take its plane.
TEST(ConvexHull3, GEO_003_CoplanarFaceKeepsOnePlaneRegression) {
  const std::vector<Vec3d> pts = {{-0x1.000000004p-16, -0x1.fffffffep-17, 0x1p-48},
                                  {0x1.4p-12, 0x1.4p-46, 0x0p+0},
                                  {0x0p+0, 0x1p-46, 0x0p+0},
                                  {0x1.38p-11, 0x0p+0, 0x1p-46},
                                  {0x0p+0, 0x0p+0, 0x1.00000018cp-16},
                                  {0x1.000000002p-13, 0x1p-48, 0x1.4p-12},
                                  {0x1.4p-14, 0x0p+0, 0x0p+0},
                                  {0x0p+0, 0x1.4p-46, 0x0p+0},
                                  {0x0p+0, 0x1p-46, 0x1.ffffffe94p-16}};
  Hull hull;
  ASSERT_EQ(hull.Build(pts), HullStatus::kOk);
  EXPECT_EQ(hull.numerical_failures(), 0);
  EXPECT_EQ(hull.facets().size(), 2 * hull.Vertices().size() - 4);
  for (const auto& f : hull.facets()) {
    for (const auto& p : pts) EXPECT_LE(hull.SignedDistance(f, p), hull.tolerance());
  }
}

// Regression (hv fuzzer, CI of 2026-12-21; fuzz/corpus/hv/regression_thin_hull_edge.bin): six
// points on the planes y = 0 and y = 2⁻²⁹ ≈ 11τ. The initial tetrahedron is that thin, so its
// edge p1p3 joins two facets at an angle ≈ 2·10⁻⁹: p2, 0.04 beyond the edge, is within τ of both
// planes and was dropped "on the boundary"; the facet p1p3p4 added next left it 0.0106 = 6·10⁷ τ
// outside. Build now re-offers every point not accepted that is outside at the end.
TEST(ConvexHull3, GEO_003_ThinHullReoffersPointsLeftOutsideRegression) {
  const double e = 0x1p-29, tiny = -0x1.8p-32;
  const std::vector<Vec3d> pts = {{-0.375, e, 0.0}, {1.0000000105937943, e, e}, {e, 0.0, 1.0},
                                  {-0.0625, 0.0, 1.0}, {1.0, 0.0, e},            {e, 0.0, tiny}};
  Hull hull;
  ASSERT_EQ(hull.Build(pts), HullStatus::kOk);
  EXPECT_EQ(hull.numerical_failures(), 0);
  EXPECT_EQ(hull.facets().size(), 2 * hull.Vertices().size() - 4);
  // p2 is an extreme point of the exact hull: (0, 0, 1) lies 0.04 beyond the segment p3p4.
  const auto vertices = hull.Vertices();
  bool has_p2 = false;
  for (int v : vertices) has_p2 |= hull.points()[v] == pts[2];
  EXPECT_TRUE(has_p2);
  for (const auto& f : hull.facets()) {
    for (const auto& p : pts) EXPECT_LE(hull.SignedDistance(f, p), hull.tolerance());
  }
}

TEST(ConvexHull3, GEO_004_RandomPointsMatchBruteForceFacets) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::vector<Vec3d> pts = RandomPointsInCube(25, seed);
    Hull hull;
    ASSERT_EQ(hull.Build(pts), HullStatus::kOk);
    ExpectValidHull(hull, pts);
    // Brute force: a triple is a facet iff every other point is strictly on one side.
    std::set<std::array<int, 3>> brute;
    const int n = static_cast<int>(pts.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          Vec3d nrm = Cross(pts[j] - pts[i], pts[k] - pts[i]);
          int pos = 0, neg = 0;
          for (int l = 0; l < n; ++l) {
            double s = Dot(nrm, pts[l] - pts[i]);
            if (l == i || l == j || l == k) continue;
            (s > 0 ? pos : neg)++;
          }
          if (pos == 0 || neg == 0) brute.insert({i, j, k});
        }
    std::set<std::array<int, 3>> found;
    for (const auto& f : hull.facets()) {
      std::array<int, 3> t;
      for (int e = 0; e < 3; ++e) t[e] = static_cast<int>(hull.source(f.vertices[e]));
      std::sort(t.begin(), t.end());
      found.insert(t);
    }
    EXPECT_EQ(found, brute) << "seed " << seed;
  }
}

TEST(ConvexHull3, GEO_005_InsertionOrderDoesNotChangeTheHull) {
  std::vector<Vec3d> pts = RandomPointsOnSphere(200, 11);
  for (const auto& p : RandomPointsInCube(100, 12)) pts.push_back(0.5 * p);
  Hull ref;
  ASSERT_EQ(ref.Build(pts), HullStatus::kOk);
  auto vertex_set = [](const Hull& h) {
    std::set<std::array<double, 3>> s;
    for (int v : h.Vertices()) s.insert({h.points()[v].x, h.points()[v].y, h.points()[v].z});
    return s;
  };
  const auto ref_set = vertex_set(ref);
  EXPECT_EQ(ref_set.size(), 200u);  // points on a sphere are all extreme
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec3d> shuffled = pts;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    Hull h;
    ASSERT_EQ(h.Build(shuffled), HullStatus::kOk);
    EXPECT_EQ(vertex_set(h), ref_set);
    EXPECT_NEAR(h.Volume(), ref.Volume(), 1e-12);
  }
  // The sphere's volume is approached from below.
  EXPECT_LT(ref.Volume(), 4.0 / 3.0 * M_PI);
  EXPECT_GT(ref.Volume(), 0.9 * 4.0 / 3.0 * M_PI);
}

TEST(ConvexHull3, GEO_005_DeterministicIdsAndFinalFlags) {
  std::vector<Vec3d> pts = RandomPointsInCube(60, 21);
  Hull a, b;
  ASSERT_EQ(a.Build(pts), HullStatus::kOk);
  ASSERT_EQ(b.Build(pts), HullStatus::kOk);
  ASSERT_EQ(a.facets().size(), b.facets().size());
  for (std::size_t f = 0; f < a.facets().size(); ++f) {
    EXPECT_EQ(a.facets()[f].id, b.facets()[f].id);
    EXPECT_EQ(a.facets()[f].vertices, b.facets()[f].vertices);
    EXPECT_EQ(a.facets()[f].offset, b.facets()[f].offset);  // bitwise equal
    if (f > 0) {
      EXPECT_LT(a.facets()[f - 1].id, a.facets()[f].id);
    }
  }
  // Final flags: set on every facet, then an insertion keeps them on the untouched facets only.
  for (const auto& f : a.facets()) EXPECT_TRUE(a.SetFinal(f.id));
  EXPECT_TRUE(a.AllFinal());
  std::vector<std::uint64_t> before;
  for (const auto& f : a.facets()) before.push_back(f.id);
  auto r = a.Insert({5, 0, 0});
  ASSERT_EQ(r.outcome, InsertOutcome::kAdded);
  EXPECT_FALSE(a.AllFinal());
  int survived = 0;
  for (std::uint64_t id : before) {
    int k = a.FindFacet(id);
    if (k < 0) {
      EXPECT_FALSE(a.SetFinal(id));
      continue;
    }
    ++survived;
    EXPECT_TRUE(a.facets()[k].final);
  }
  EXPECT_EQ(survived, static_cast<int>(before.size()) - r.facets_removed);
  for (const auto& f : a.facets()) {
    if (f.id > before.back()) {
      EXPECT_FALSE(f.final);
    }
  }
}

}  // namespace
}  // namespace polystance::geometry
