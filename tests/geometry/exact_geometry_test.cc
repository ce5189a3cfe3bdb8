// The geometry templates over double and over CGAL::Gmpq: one typed suite runs the same bodies on
// both; exact-only tests check results that floating point cannot reach (the one TU that includes
// CGAL headers).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/gmpq_traits.h"
#include "polystance/geometry/hv_conversion.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/geometry/support_gap.h"
#include "polystance/testing/geometry_cones.h"

namespace polystance::geometry {
namespace {

using Q = CGAL::Gmpq;

template <class T>
T Frac(long num, long den = 1) {
  return T(static_cast<int>(num)) / T(static_cast<int>(den));
}

// Exact equality for exact T, a tight relative bound for double.
template <class T>
void ExpectValue(const T& got, const T& want) {
  if constexpr (NumberTraits<T>::kExact) {
    EXPECT_TRUE(got == want) << NumberTraits<T>::ToDouble(got) << " vs "
                             << NumberTraits<T>::ToDouble(want);
  } else {
    EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want)));
  }
}

template <class T>
std::vector<Vec3T<T>> Cube() {
  std::vector<Vec3T<T>> out;
  for (int k = 0; k < 8; ++k) out.push_back({T(k & 1), T((k >> 1) & 1), T((k >> 2) & 1)});
  return out;
}

template <class T>
class BothArithmetics : public ::testing::Test {};
using NumberTypes = ::testing::Types<double, Q>;
TYPED_TEST_SUITE(BothArithmetics, NumberTypes);

TYPED_TEST(BothArithmetics, GEO_021_GEO_006_CubeHullVolumeAndFaces) {
  using T = TypeParam;
  std::vector<Vec3T<T>> pts = Cube<T>();
  pts.push_back({Frac<T>(1, 3), Frac<T>(1, 7), Frac<T>(1, 2)});
  pts.push_back({Frac<T>(1, 2), Frac<T>(1, 2), T(1)});  // on the top face
  ConvexHull3<T> hull;
  ASSERT_EQ(hull.Build(pts), HullStatus::kOk);
  ExpectValue(hull.Volume(), T(1));
  EXPECT_EQ(hull.MergedFacets().size(), 6u);
  EXPECT_EQ(hull.ExtremeVertices().size(), 8u);
  // Coplanar extension of the top face: a pentagon, volume 1 + 1/3.
  ASSERT_EQ(hull.Insert({T(2), Frac<T>(1, 2), T(1)}).outcome, InsertOutcome::kAdded);
  ExpectValue(hull.Volume(), Frac<T>(4, 3));
  int pentagons = 0;
  for (const auto& m : hull.MergedFacets()) pentagons += m.vertices.size() == 5;
  EXPECT_EQ(pentagons, 1);
  for (const auto& f : hull.facets()) {
    for (const auto& p : pts) EXPECT_FALSE(T(0) < hull.SignedDistance(f, p) - hull.tolerance());
  }
}

TYPED_TEST(BothArithmetics, GEO_021_GEO_010_CutsOfTheCube) {
  using T = TypeParam;
  OuterPolytope3<T> o({T(0), T(0), T(0)}, {T(1), T(1), T(1)});
  ASSERT_EQ(o.Cut({T(1), T(1), T(1)}, Frac<T>(3, 2)).status, CutStatus::kCut);
  ExpectValue(o.Volume(), Frac<T>(1, 2));
  EXPECT_EQ(o.vertices().size(), 10u);
  ASSERT_EQ(o.Cut({T(1), T(1), T(0)}, T(1)).status, CutStatus::kCut);
  for (const auto& v : o.vertices()) EXPECT_FALSE(T(1) < v.x + v.y);
  EXPECT_EQ(o.Cut({T(1), T(0), T(0)}, T(1)).status, CutStatus::kRedundant);
}

TYPED_TEST(BothArithmetics, GEO_021_GEO_013_OctahedronFromHalfspaces) {
  using T = TypeParam;
  std::vector<Halfspace3<T>> hs;
  for (int k = 0; k < 8; ++k) {
    Halfspace3<T> h;
    h.normal = {T((k & 1) ? 1 : -1), T((k & 2) ? 1 : -1), T((k & 4) ? 1 : -1)};
    h.offset = T(1);
    hs.push_back(h);
  }
  auto r = IntersectHalfspaces(hs, Vec3T<T>{T(-2), T(-2), T(-2)}, Vec3T<T>{T(2), T(2), T(2)});
  ASSERT_EQ(r.status, ConversionStatus::kOk);
  EXPECT_EQ(r.polytope.vertices.size(), 6u);
  EXPECT_EQ(r.irredundant.size(), 8u);
  ExpectValue(PolytopeVolume(r.polytope), Frac<T>(4, 3));
}

TYPED_TEST(BothArithmetics, GEO_021_GEO_018_SquarePyramidFacets) {
  using T = TypeParam;
  ConeGenerators<T> v;
  v.dim = 3;
  for (int sx : {1, -1})
    for (int sy : {1, -1}) v.rays.push_back({T(sx), T(sy), T(1)});
  v.rays.push_back({T(1), T(0), T(1)});  // on a facet
  auto h = ComputeConeFaces(v);
  ASSERT_EQ(h.summary.status, DdStatus::kOk);
  ASSERT_EQ(h.inequalities.size(), 4u);
  // Each facet is tight on exactly two of the four edges: x − z, −x − z, y − z, −y − z.
  for (const auto& f : h.inequalities) {
    ExpectValue(Abs(f[0]) + Abs(f[1]), Abs(f[2]));
    EXPECT_TRUE(f[2] < T(0));
  }
}

TEST(ExactGeometry, GEO_021_DecidesWhatDoubleCannot) {
  // A point 1e−30 above the top face: exactly outside, on the face for double.
  const Q tiny = Q(1) / Q(1000000000) / Q(1000000000) / Q(1000000000) / Q(1000);
  ConvexHull3<Q> hull;
  ASSERT_EQ(hull.Build(Cube<Q>()), HullStatus::kOk);
  EXPECT_EQ(hull.Insert({Q(1) / Q(2), Q(1) / Q(2), Q(1) + tiny}).outcome, InsertOutcome::kAdded);
  EXPECT_TRUE(hull.Volume() == Q(1) + tiny / Q(3));
  ConvexHull3<double> hd;
  ASSERT_EQ(hd.Build(Cube<double>()), HullStatus::kOk);
  EXPECT_EQ(hd.Insert({0.5, 0.5, 1.0 + 1e-30}).outcome, InsertOutcome::kOnBoundary);
  // A cut 1e−30 inside a face is a real cut.
  OuterPolytope3<Q> o({Q(0), Q(0), Q(0)}, {Q(1), Q(1), Q(1)});
  ASSERT_EQ(o.Cut({Q(1), Q(0), Q(0)}, Q(1) - tiny).status, CutStatus::kCut);
  EXPECT_TRUE(o.Volume() == Q(1) - tiny);
  EXPECT_TRUE(o.HasBoxFacet());
  EXPECT_EQ(o.FindHalfspace(1), -1);  // the +x box face is gone
  // Coplanar but not exactly: 4 points, the fourth 1e−30 off the plane, is a valid exact simplex.
  ConvexHull3<Q> thin;
  EXPECT_EQ(thin.Build({{Q(0), Q(0), Q(0)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)},
                        {Q(1), Q(1), tiny}}),
            HullStatus::kOk);
  EXPECT_TRUE(thin.Volume() == tiny / Q(6));
  EXPECT_EQ(thin.Build({{Q(0), Q(0), Q(0)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)},
                        {Q(1), Q(1), Q(0)}}),
            HullStatus::kDegenerate);
}

// The vertices of {x : n_kᵀx ≤ b_k} by brute force: every triple of planes meeting in one point
// that satisfies all halfspaces, sorted and without repeats.
std::vector<Vec3T<Q>> BruteForceVertices(const std::vector<std::pair<Vec3T<Q>, Q>>& h) {
  std::vector<Vec3T<Q>> out;
  const std::size_t n = h.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vec3T<Q>&a = h[i].first, &b = h[j].first, &c = h[k].first;
        const Q det = Dot(a, Cross(b, c));
        if (det == Q(0)) continue;
        // Cramer: x = (b_i (b × c) + b_j (c × a) + b_k (a × b)) / det.
        const Vec3T<Q> x = (h[i].second * Cross(b, c) + h[j].second * Cross(c, a) + h[k].second * Cross(a, b)) / det;
        bool inside = true;
        for (const auto& [normal, offset] : h) inside = inside && !(offset < Dot(normal, x));
        if (inside) out.push_back(x);
      }
  auto less = [](const Vec3T<Q>& p, const Vec3T<Q>& q) {
    for (int k = 0; k < 3; ++k) {
      if (p[k] < q[k]) return true;
      if (q[k] < p[k]) return false;
    }
    return false;
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end(), [](const Vec3T<Q>& p, const Vec3T<Q>& q) { return p == q; }), out.end());
  return out;
}

TEST(ExactGeometry, GEO_023_FilteredCutSignsAreExactOnDegenerateCuts) {
  // Cuts through existing vertices (slack exactly 0), 10⁻³⁰ beyond or short of them (the double
  // filter cannot tell), and generic ones: the result must be the exact polytope of all
  // halfspaces, vertex for vertex.
  const Q tiny = Q(1) / Q(1000000000) / Q(1000000000) / Q(1000000000) / Q(1000);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> small(-3, 3);
  int compared = 0, emptied = 0;
  for (int trial = 0; trial < 12; ++trial) {
    OuterPolytope3<Q> o({Q(0), Q(0), Q(0)}, {Q(1), Q(1), Q(1)});
    std::vector<std::pair<Vec3T<Q>, Q>> halfspaces;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3T<Q> lo, hi;
      lo[axis] = Q(-1);
      hi[axis] = Q(1);
      halfspaces.push_back({lo, Q(0)});
      halfspaces.push_back({hi, Q(1)});
    }
    int degenerate = 0;
    for (int cut = 0; cut < 10 && !o.empty(); ++cut) {
      Vec3T<Q> n{Q(small(rng)), Q(small(rng)), Q(small(rng))};
      if (n == Vec3T<Q>()) n[0] = Q(1);
      const auto& vs = o.vertices();
      const Vec3T<Q>& v = vs[static_cast<std::size_t>(rng() % vs.size())];
      Vec3T<Q> center;
      for (const auto& w : vs) center = center + w;
      center = center / Q(static_cast<int>(vs.size()));
      if (Dot(n, center) == Dot(n, v)) continue;
      if (Dot(n, v) < Dot(n, center)) n = Q(-1) * n;  // the centroid stays inside
      Q offset = Dot(n, v);  // through v
      const int kind = cut % 4;
      if (kind == 1) offset = offset + tiny;
      if (kind == 2) offset = offset - tiny;
      if (kind == 3) offset = offset - Q(1, 7);
      degenerate += kind < 3 ? 1 : 0;
      o.Cut(n, offset);
      halfspaces.push_back({n, offset});
    }
    const std::vector<Vec3T<Q>> want = BruteForceVertices(halfspaces);
    if (o.empty()) {
      // Empty or flat (GEO-009): then the exact set has no four affinely independent vertices.
      bool solid = false;
      for (std::size_t a = 1; a < want.size() && !solid; ++a)
        for (std::size_t b = a + 1; b < want.size() && !solid; ++b)
          for (std::size_t c = b + 1; c < want.size() && !solid; ++c)
            solid = Dot(want[a] - want[0], Cross(want[b] - want[0], want[c] - want[0])) != Q(0);
      EXPECT_FALSE(solid) << "trial " << trial << ": emptied a solid polytope";
      ++emptied;
      continue;
    }
    ++compared;
    std::vector<Vec3T<Q>> got = o.vertices();
    std::sort(got.begin(), got.end(), [](const Vec3T<Q>& p, const Vec3T<Q>& q) {
      for (int k = 0; k < 3; ++k) {
        if (p[k] < q[k]) return true;
        if (q[k] < p[k]) return false;
      }
      return false;
    });
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_TRUE(got[k] == want[k]) << "trial " << trial << " vertex " << k;
    EXPECT_GT(degenerate, 0);
  }
  EXPECT_GE(compared, 6) << emptied << " trials ended flat";
}

TEST(ExactGeometry, GEO_021_GEO_012_ExactSupportGap) {
  ConvexHull3<Q> inner;
  ASSERT_EQ(inner.Build({{Q(0), Q(0), Q(0)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)},
                         {Q(0), Q(0), Q(1)}}),
            HullStatus::kOk);
  OuterPolytope3<Q> outer({Q(0), Q(0), Q(0)}, {Q(1), Q(1), Q(1)});
  std::vector<SupportGap<Q>> gaps;
  ComputeSupportGaps(inner, outer, &gaps);
  const int k = LargestGapFacet(inner, gaps);
  ASSERT_GE(k, 0);
  // Unnormalized normal (1,1,1) (a cross product), offset 1: slack at (1,1,1) is exactly 2.
  EXPECT_TRUE(gaps[k].slack == Q(2));
  EXPECT_NEAR(gaps[k].distance, 2.0 / std::sqrt(3.0), 1e-15);
  int zero = 0;
  for (const auto& g : gaps) zero += g.slack == Q(0);
  EXPECT_EQ(zero, 3);
}

// Exact rank by Gaussian elimination.
int ExactRank(std::vector<std::vector<Q>> m) {
  int rank = 0;
  const int cols = m.empty() ? 0 : static_cast<int>(m[0].size());
  for (int c = 0; c < cols && rank < static_cast<int>(m.size()); ++c) {
    int piv = -1;
    for (int r = rank; r < static_cast<int>(m.size()); ++r) {
      if (m[r][c] != Q(0)) {
        piv = r;
        break;
      }
    }
    if (piv < 0) continue;
    std::swap(m[piv], m[rank]);
    for (int r = rank + 1; r < static_cast<int>(m.size()); ++r) {
      Q f = m[r][c] / m[rank][c];
      for (int k = c; k < cols; ++k) m[r][k] = m[r][k] - f * m[rank][k];
    }
    ++rank;
  }
  return rank;
}

TEST(ExactGeometry, GEO_021_GEO_018_ExactWrenchConeFacets) {
  // Three contacts, 4-sided pyramids f = n ± μ t with μ = 1/2, rational positions.
  struct Contact {
    Vec3T<Q> r, n, t1, t2;
  };
  const Q half = Q(1) / Q(2);
  std::vector<Contact> contacts = {
      {{Q(3) / Q(10), -Q(1) / Q(5), Q(0)}, {Q(0), Q(0), Q(1)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}},
      {{-Q(2) / Q(5), -Q(1) / Q(10), Q(1) / Q(20)}, {Q(0), Q(0), Q(1)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}},
      {{Q(1) / Q(10), half, Q(3) / Q(10)}, {Q(0), -Q(3) / Q(5), Q(4) / Q(5)}, {Q(1), Q(0), Q(0)},
       {Q(0), Q(4) / Q(5), Q(3) / Q(5)}}};
  ConeGenerators<Q> vq;
  ConeGenerators<double> vd;
  vq.dim = vd.dim = 6;
  for (const auto& c : contacts) {
    for (int s = 0; s < 4; ++s) {
      const Vec3T<Q>& t = s < 2 ? c.t1 : c.t2;
      Vec3T<Q> f = c.n + (s % 2 == 0 ? half : -half) * t;
      Vec3T<Q> tau = Cross(c.r, f);
      vq.rays.push_back({f.x, f.y, f.z, tau.x, tau.y, tau.z});
      std::vector<double> d;
      for (const Q& x : vq.rays.back()) d.push_back(CGAL::to_double(x));
      vd.rays.push_back(d);
    }
  }
  auto hq = ComputeConeFaces(vq);
  ASSERT_EQ(hq.summary.status, DdStatus::kOk);
  EXPECT_TRUE(hq.equalities.empty());
  for (const auto& h : hq.inequalities) {
    std::vector<std::vector<Q>> tight;
    for (const auto& g : vq.rays) {
      Q s(0);
      for (int k = 0; k < 6; ++k) s = s + h[k] * g[k];
      EXPECT_FALSE(Q(0) < s);
      if (s == Q(0)) tight.push_back(g);
    }
    EXPECT_EQ(ExactRank(tight), 5);
  }
  // Floating and exact agree facet by facet (after scaling both to unit ∞-norm).
  auto hd = ComputeConeFaces(vd);
  ASSERT_EQ(hd.inequalities.size(), hq.inequalities.size());
  // Each exact facet has a floating twin within 1e−9 (both scaled to unit ∞-norm), one to one.
  auto unit = [](std::vector<double> v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    for (double& x : v) x /= m;
    return v;
  };
  std::vector<char> used(hd.inequalities.size(), 0);
  for (const auto& h : hq.inequalities) {
    std::vector<double> d;
    for (const Q& x : h) d.push_back(CGAL::to_double(x));
    d = unit(d);
    int match = -1;
    for (std::size_t j = 0; j < hd.inequalities.size(); ++j) {
      std::vector<double> e = unit(hd.inequalities[j]);
      double err = 0;
      for (int k = 0; k < 6; ++k) err = std::max(err, std::abs(d[k] - e[k]));
      if (err < 1e-9 && !used[j]) match = static_cast<int>(j);
    }
    ASSERT_GE(match, 0);
    used[match] = 1;
  }
  // And back: H → V recovers the 12 generators exactly (up to positive scaling).
  auto back = ComputeConeGenerators(hq);
  ASSERT_EQ(back.rays.size(), vq.rays.size());
}

}  // namespace
}  // namespace polystance::geometry
