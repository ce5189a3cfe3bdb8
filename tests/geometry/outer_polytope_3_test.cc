// Outer polytope by incremental cuts: analytic clips, brute-force vertex enumeration, support gaps,
// and a miniature recursive projection on a known polytope that must end with inner = outer.

#include "polystance/geometry/outer_polytope_3.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/support_gap.h"
#include "polystance/testing/geometry_random.h"

namespace polystance::geometry {
namespace {

using Outer = OuterPolytope3<double>;

// Every vertex satisfies every facet, lies on ≥ 3 facets, and each face is a closed polygon
// whose vertices are on the facet plane.
void ExpectConsistent(const Outer& o) {
  const double tol = o.tolerance();
  for (std::size_t v = 0; v < o.vertices().size(); ++v) {
    EXPECT_GE(o.incidences()[v].size(), 3u);
    for (const auto& h : o.halfspaces()) {
      double s = Dot(h.normal, o.vertices()[v]) - h.offset;
      EXPECT_LE(s, 4 * tol);
      bool on = std::binary_search(o.incidences()[v].begin(), o.incidences()[v].end(), h.id);
      if (on) {
        EXPECT_NEAR(s, 0.0, 1e-9);
      } else {
        EXPECT_LT(s, 0.0);
      }
    }
  }
  Polytope3d p = o.ToPolytope();
  ASSERT_EQ(p.faces.size(), o.halfspaces().size());
  std::size_t edge_ends = 0;
  for (const auto& f : p.faces) {
    EXPECT_GE(f.size(), 3u);
    edge_ends += f.size();
  }
  // Euler for a convex polytope: V − E + F = 2 with E = Σ|face| / 2.
  EXPECT_EQ(edge_ends % 2, 0u);
  EXPECT_EQ(static_cast<long>(p.vertices.size()) - static_cast<long>(edge_ends / 2) +
                static_cast<long>(p.faces.size()),
            2);
}

TEST(OuterPolytope3, GEO_009_BoxInitialisation) {
  Outer o({-1, -2, 0}, {1, 2, 3});
  EXPECT_EQ(o.vertices().size(), 8u);
  ASSERT_EQ(o.halfspaces().size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(o.halfspaces()[k].origin, HalfspaceOrigin::kBox);
    EXPECT_EQ(o.halfspaces()[k].box_face, k);
    EXPECT_EQ(o.halfspaces()[k].id, static_cast<std::uint64_t>(k));
  }
  EXPECT_EQ(o.halfspaces()[3].normal.y, 1.0);
  EXPECT_EQ(o.halfspaces()[3].offset, 2.0);
  EXPECT_NEAR(o.Volume(), 2.0 * 4.0 * 3.0, 1e-12);
  EXPECT_TRUE(o.HasBoxFacet());
  ExpectConsistent(o);
}

TEST(OuterPolytope3, GEO_010_GEO_011_AnalyticClips) {
  {  // Hexagonal section through the centre: half the cube by symmetry.
    Outer o({0, 0, 0}, {1, 1, 1});
    CutResult r = o.Cut({1, 1, 1}, 1.5, 42);
    ASSERT_EQ(r.status, CutStatus::kCut);
    EXPECT_EQ(r.vertices_removed, 4);
    EXPECT_EQ(r.vertices_added, 6);
    EXPECT_EQ(o.vertices().size(), 10u);
    EXPECT_EQ(o.halfspaces().size(), 7u);
    EXPECT_NEAR(o.Volume(), 0.5, 1e-12);
    const auto& h = o.halfspaces().back();
    EXPECT_EQ(h.origin, HalfspaceOrigin::kCut);
    EXPECT_EQ(h.tag, 42);
    EXPECT_EQ(h.id, r.id);
    EXPECT_NEAR(h.normal.x, 1.0 / std::sqrt(3.0), 1e-15);  // normalized for double
    EXPECT_NEAR(h.offset, 1.5 / std::sqrt(3.0), 1e-15);
    ExpectConsistent(o);
  }
  {  // A corner: a tetrahedron of legs ½ is removed.
    Outer o({0, 0, 0}, {1, 1, 1});
    ASSERT_EQ(o.Cut({1, 1, 1}, 2.5).status, CutStatus::kCut);
    EXPECT_NEAR(o.Volume(), 1.0 - 0.125 / 6.0, 1e-12);
    ExpectConsistent(o);
  }
  {  // Through four vertices: the faces x = 1 and y = 1 disappear, a prism remains.
    Outer o({0, 0, 0}, {1, 1, 1});
    CutResult r = o.Cut({1, 1, 0}, 1.0);
    ASSERT_EQ(r.status, CutStatus::kCut);
    EXPECT_EQ(r.vertices_added, 0);
    EXPECT_EQ(o.vertices().size(), 6u);
    EXPECT_EQ(o.halfspaces().size(), 5u);
    EXPECT_EQ(o.FindHalfspace(1), -1);  // +x face
    EXPECT_EQ(o.FindHalfspace(3), -1);  // +y face
    EXPECT_GE(o.FindHalfspace(0), 0);
    EXPECT_NEAR(o.Volume(), 0.5, 1e-12);
    ExpectConsistent(o);
    EXPECT_EQ(o.Cut({-1, 0, 0}, 0.0).status, CutStatus::kRedundant);  // x ≥ 0 is a facet already
  }
}

TEST(OuterPolytope3, GEO_010_RedundantAndEmptyCuts) {
  Outer o({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(o.Cut({1, 0, 0}, 2.0).status, CutStatus::kRedundant);
  EXPECT_EQ(o.Cut({1, 0, 0}, 1.0).status, CutStatus::kRedundant);  // the face x = 1 itself
  EXPECT_EQ(o.Cut({1, 0, 0}, 1.0 - 1e-12).status, CutStatus::kRedundant);  // within τ
  EXPECT_EQ(o.Cut({1, 1, 1}, 3.0).status, CutStatus::kRedundant);  // touches a vertex
  EXPECT_EQ(o.halfspaces().size(), 6u);
  Outer flat({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(flat.Cut({1, 0, 0}, 0.0).status, CutStatus::kEmpty);  // only the face x = 0 left
  EXPECT_TRUE(flat.empty());
  EXPECT_EQ(flat.Volume(), 0.0);
  EXPECT_EQ(flat.Cut({0, 1, 0}, 0.5).status, CutStatus::kEmpty);
  Outer gone({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(gone.Cut({0, 0, 1}, -1.0).status, CutStatus::kEmpty);
}

TEST(OuterPolytope3, GEO_001_LengthScaleSetsTheTolerance) {
  // A box of diagonal ≈ 34.6 gives τ ≈ 3.5e−9: a cut 1e−9 below a vertex is redundant…
  Outer wide({-10, -10, -10}, {10, 10, 10});
  EXPECT_EQ(wide.Cut({1, 1, 1}, 30.0 - 1e-9).status, CutStatus::kRedundant);
  // …unless the caller states the size of the polytope it expects.
  OuterOptions fine;
  fine.length_scale = 1e-3;
  Outer precise({-10, -10, -10}, {10, 10, 10}, fine);
  EXPECT_EQ(precise.tolerance(), 1e-13);
  EXPECT_EQ(precise.Cut({1, 1, 1}, 30.0 - 1e-9).status, CutStatus::kCut);
  OuterOptions bad;
  bad.length_scale = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(bad.Validate(nullptr));
}

// Found by fuzzing cuts through vertices ± ~τ: the last cut nearly coincides with an earlier facet
// over a region, so 3 vertices of the new face would lie on that facet — a configuration that
// makes the "adjacent iff 2 common facets" rule ambiguous (on another fuzzed sequence, not kept,
// it broke Euler's formula). Such a cut is refused with kNumericalFailure and the polytope stays a
// consistent outer bound.
TEST(OuterPolytope3, GEO_010_NearlyCoincidentCutIsRefused) {
  const std::vector<std::array<double, 4>> cuts = {
      {-1.9999999992489828, -6.2908085330901623e-10, 1.0000000006304666, 6},
      {-1.0000000004350911, 1.0000000005902829, -1.0000000004655754, 4},
      {2.0000000009962755, -1.0000000002203169, -0.99999999900095304, 7.9999999979298524},
      {-1.0000000001399496, 1.0000000008410839, -2.0000000003367107, 0.50000000023417324},
      {2.0000000003103837, -1.9999999994734565, -1.9999999998226381, 0.49999999909933357},
      {-1.999999998989868, 1.0000000000886811, 2.217025033688163e-11, 6},
      {-0.99999999952333962, 1.9999999987446095, 3.3809631763744483e-10, 2},
      {-0.99999999974919906, 2.0000000001136224, -0.99999999986282162, 4},
      {2.000000000404607, -1.0000000002868277, -1.9999999996965447, 3},
      {1.3662416770103303e-09, 1.0000000004392482, -1.9999999991769295, 3},
      {-1.0000000008784962, -0.99999999960509245, -3.8382245895726323e-10, 4},
      {0.99999999963419084, -2.0000000006263097, -0.99999999935290584, 4},
      {-1.9676097173982447e-10, 2.0000000013537709, -2.0000000002632716, 4},
      {-0.99999999924759708, 1.9999999986753276, 0.99999999936260531, 3},
  };
  Outer o({-4, -4, -4}, {4, 4, 4});
  std::vector<CutStatus> statuses;
  for (const auto& c : cuts) statuses.push_back(o.Cut({c[0], c[1], c[2]}, c[3]).status);
  EXPECT_EQ(statuses.back(), CutStatus::kNumericalFailure);
  ExpectConsistent(o);
  for (std::size_t k = 0; k + 1 < statuses.size(); ++k) {
    EXPECT_NE(statuses[k], CutStatus::kNumericalFailure);
  }
  const std::size_t before = o.halfspaces().size();
  const auto& c = cuts.back();
  EXPECT_EQ(o.Cut({c[0], c[1], c[2]}, c[3]).status, CutStatus::kNumericalFailure);
  EXPECT_EQ(o.halfspaces().size(), before);
}

TEST(OuterPolytope3, GEO_022_ContractViolations) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Outer({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(Outer({nan, 0, 0}, {1, 1, 1}), std::invalid_argument);
  Outer o({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(o.Cut({0, 0, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(o.Cut({1, nan, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(o.Cut({1, 0, 0}, nan), std::invalid_argument);
  OuterOptions bad;
  bad.relative_tolerance = nan;
  Outer invalid({0, 0, 0}, {1, 1, 1}, bad);
  EXPECT_EQ(invalid.Cut({1, 0, 0}, 0.5).status, CutStatus::kInvalidOptions);
  EXPECT_EQ(invalid.vertices().size(), 8u);
}

// Brute force: every triple of planes meeting in a point that satisfies all halfspaces.
std::vector<Vec3d> BruteForceVertices(const std::vector<Halfspace3<double>>& hs) {
  std::vector<Vec3d> out;
  const std::size_t n = hs.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d a;
        a.row(0) = ToEigen(hs[i].normal).transpose();
        a.row(1) = ToEigen(hs[j].normal).transpose();
        a.row(2) = ToEigen(hs[k].normal).transpose();
        if (std::abs(a.determinant()) < 1e-9) continue;
        Eigen::Vector3d x = a.inverse() * Eigen::Vector3d(hs[i].offset, hs[j].offset, hs[k].offset);
        bool ok = true;
        for (const auto& h : hs) ok &= Dot(h.normal, FromEigen<double>(x)) - h.offset <= 1e-9;
        if (!ok) continue;
        bool dup = false;
        for (const auto& v : out) dup |= (ToEigen(v) - x).norm() < 1e-7;
        if (!dup) out.push_back(FromEigen<double>(x));
      }
  return out;
}

TEST(OuterPolytope3, GEO_010_RandomTangentCutsMatchBruteForce) {
  // Tangent planes of the unit sphere cut the box [−2, 2]³.
  Outer o({-2, -2, -2}, {2, 2, 2});
  std::vector<Halfspace3<double>> all(o.halfspaces());
  for (const auto& n : testing::RandomPointsOnSphere(40, 17)) {
    CutResult r = o.Cut(n, 1.0);
    ASSERT_NE(r.status, CutStatus::kEmpty);
    Halfspace3<double> h;
    h.normal = n;
    h.offset = 1.0;
    all.push_back(h);
  }
  ExpectConsistent(o);
  std::vector<Vec3d> brute = BruteForceVertices(all);
  ASSERT_EQ(brute.size(), o.vertices().size());
  for (const auto& v : o.vertices()) {
    double best = 1e300;
    for (const auto& b : brute) best = std::min(best, std::sqrt(SquaredNorm(v - b)));
    EXPECT_LT(best, 1e-9);
  }
  EXPECT_GT(o.Volume(), 4.0 / 3.0 * M_PI);
}

TEST(OuterPolytope3, GEO_011_VolumeAndResetMatchAFreshPolytope) {
  // Volume() is PolytopeVolume(ToPolytope()); a Reset polytope cut again equals a new one cut the
  // same way (same ids, vertices, incidences), whatever it held before.
  Outer reused({-2, -2, -2}, {2, 2, 2});
  for (const auto& n : testing::RandomPointsOnSphere(60, 5)) reused.Cut(n, 0.7);
  EXPECT_NEAR(reused.Volume(), PolytopeVolume(reused.ToPolytope()), 1e-12);
  for (std::uint64_t seed : {17u, 18u}) {
    reused.Reset({-2, -2, -2}, {2, 2, 2});
    EXPECT_EQ(reused.vertices().size(), 8u);
    EXPECT_DOUBLE_EQ(reused.Volume(), 64.0);
    Outer fresh({-2, -2, -2}, {2, 2, 2});
    for (const auto& n : testing::RandomPointsOnSphere(40, seed)) {
      const CutResult a = reused.Cut(n, 1.0), b = fresh.Cut(n, 1.0);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.id, b.id);
    }
    ExpectConsistent(reused);
    ASSERT_EQ(reused.vertices().size(), fresh.vertices().size());
    for (std::size_t v = 0; v < fresh.vertices().size(); ++v) {
      EXPECT_EQ(reused.vertices()[v], fresh.vertices()[v]);
      EXPECT_EQ(reused.incidences()[v], fresh.incidences()[v]);
    }
    EXPECT_EQ(reused.Volume(), fresh.Volume());
    EXPECT_NEAR(reused.Volume(), PolytopeVolume(reused.ToPolytope()), 1e-12);
  }
}

TEST(OuterPolytope3, GEO_012_SupportGapsOfTetrahedronInCube) {
  ConvexHull3<double> inner;
  ASSERT_EQ(inner.Build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), HullStatus::kOk);
  Outer outer({0, 0, 0}, {1, 1, 1});
  std::vector<SupportGap<double>> gaps;
  ComputeSupportGaps(inner, outer, &gaps);
  ASSERT_EQ(gaps.size(), 4u);
  int slanted = 0;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    const auto& f = inner.facets()[k];
    if (f.normal.x > 0.1 && f.normal.y > 0.1 && f.normal.z > 0.1) {
      ++slanted;
      EXPECT_NEAR(gaps[k].distance, 2.0 / std::sqrt(3.0), 1e-12);
      EXPECT_EQ(outer.vertices()[gaps[k].outer_vertex], (Vec3d{1, 1, 1}));
      EXPECT_EQ(LargestGapFacet(inner, gaps), static_cast<int>(k));
    } else {
      EXPECT_NEAR(gaps[k].distance, 0.0, 1e-15);  // a facet of the box too
    }
  }
  EXPECT_EQ(slanted, 1);
  for (const auto& f : inner.facets()) inner.SetFinal(f.id);
  EXPECT_EQ(LargestGapFacet(inner, gaps), -1);
}

// A miniature recursive projection on P = conv(points) with the support function
// h(n) = max_i nᵀp_i: it must end with every facet final and vol(I) = vol(O) = vol(P).
TEST(OuterPolytope3, GEO_012_MiniatureProjectionConvergesToThePolytope) {
  std::vector<Vec3d> pts = testing::RandomPointsOnSphere(30, 99);
  auto support = [&](const Vec3d& n) {
    int best = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (Dot(n, pts[i]) > Dot(n, pts[best])) best = static_cast<int>(i);
    }
    return pts[best];
  };
  ConvexHull3<double> ref;
  ASSERT_EQ(ref.Build(pts), HullStatus::kOk);
  std::vector<Vec3d> start;
  Outer outer({-3, -3, -3}, {3, 3, 3});
  for (Vec3d d : {Vec3d{1, 0, 0}, Vec3d{-1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, -1, 0},
                  Vec3d{0, 0, 1}, Vec3d{0, 0, -1}}) {
    start.push_back(support(d));
    outer.Cut(d, Dot(d, support(d)));
  }
  ConvexHull3<double> inner;
  ASSERT_EQ(inner.Build(start), HullStatus::kOk);
  std::vector<SupportGap<double>> gaps;
  int iterations = 0;
  for (; iterations < 500; ++iterations) {
    ComputeSupportGaps(inner, outer, &gaps);
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      if (gaps[k].distance <= 1e-9) inner.SetFinal(inner.facets()[k].id);
    }
    int k = LargestGapFacet(inner, gaps);
    if (k < 0) break;
    const auto f = inner.facets()[k];
    Vec3d x = support(f.normal);
    if (Dot(f.normal, x) - f.offset <= 1e-9) {  // support point on the facet: final
      inner.SetFinal(f.id);
      outer.Cut(f.normal, Dot(f.normal, x));
      continue;
    }
    ASSERT_EQ(inner.Insert(x).outcome, InsertOutcome::kAdded);
    outer.Cut(f.normal, Dot(f.normal, x));
  }
  EXPECT_LT(iterations, 500);
  EXPECT_TRUE(inner.AllFinal());
  EXPECT_NEAR(inner.Volume(), ref.Volume(), 1e-9);
  EXPECT_NEAR(outer.Volume(), ref.Volume(), 1e-9);
  EXPECT_FALSE(outer.HasBoxFacet());
}

}  // namespace
}  // namespace polystance::geometry
