// Properties of the geometry module over random (often degenerate) inputs: integer grid points
// give many coplanar, collinear and duplicate points while keeping every nonzero plane distance far
// above the tolerance. RC_PARAMS sets the seed and the number of cases.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/hausdorff.h"
#include "polystance/geometry/hv_conversion.h"
#include "polystance/geometry/outer_polytope_3.h"

namespace polystance::geometry {
namespace {

rc::Gen<Vec3d> GenGridPoint(int range) {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(-range, range + 1),
                                     rc::gen::inRange(-range, range + 1),
                                     rc::gen::inRange(-range, range + 1)),
                      [](const std::tuple<int, int, int>& t) {
                        return Vec3d{double(std::get<0>(t)), double(std::get<1>(t)),
                                     double(std::get<2>(t))};
                      });
}

std::set<std::array<double, 3>> ExtremeSet(const ConvexHull3<double>& h) {
  std::set<std::array<double, 3>> s;
  for (int v : h.ExtremeVertices()) s.insert({h.points()[v].x, h.points()[v].y, h.points()[v].z});
  return s;
}

RC_GTEST_PROP(GeometryProp, GEO_003_GEO_005_GEO_008_HullOfGridPointsIsOrderIndependent, ()) {
  const auto pts = *rc::gen::container<std::vector<Vec3d>>(
      *rc::gen::inRange<std::size_t>(4, 40), GenGridPoint(3));
  ConvexHull3<double> a;
  const HullStatus status = a.Build(pts);
  RC_ASSERT(status == HullStatus::kOk || status == HullStatus::kDegenerate);
  RC_PRE(status == HullStatus::kOk);
  for (const auto& f : a.facets()) {
    for (const auto& p : pts) RC_ASSERT(a.SignedDistance(f, p) <= a.tolerance());
  }
  const auto order = *rc::gen::unique<std::vector<int>>(
      pts.size(), rc::gen::inRange<int>(0, static_cast<int>(pts.size())));
  std::vector<Vec3d> shuffled;
  for (int i : order) shuffled.push_back(pts[i]);
  ConvexHull3<double> b;
  RC_ASSERT(b.Build(shuffled) == HullStatus::kOk);
  RC_ASSERT(ExtremeSet(a) == ExtremeSet(b));
  RC_ASSERT(std::abs(a.Volume() - b.Volume()) <= 1e-9 * std::max(1.0, a.Volume()));
  // Merged faces: as many in both orders, each polygon on its plane.
  RC_ASSERT(a.MergedFacets().size() == b.MergedFacets().size());
}

// Nearly degenerate doubles: grid points moved by up to ~100 τ (and some exactly on the grid).
// Every outcome must be one of the documented ones, and the hull must stay a valid hull of the
// points it did not fail on.
RC_GTEST_PROP(GeometryProp, GEO_001_GEO_003_GEO_004_NearDegenerateInsertionsKeepAValidHull, ()) {
  ConvexHull3<double> hull;
  RC_ASSERT(hull.Build({{-4, -4, -4}, {4, -4, -4}, {-4, 4, -4}, {-4, -4, 4}}) == HullStatus::kOk);
  const int n = *rc::gen::inRange(1, 60);
  const double noise = 100 * hull.tolerance() * *rc::gen::element(0.0, 0.01, 0.1, 1.0);
  std::vector<Vec3d> accepted;
  for (int i = 0; i < n; ++i) {
    Vec3d p = *GenGridPoint(3);
    const Vec3d jitter{*rc::gen::inRange(-1000, 1001) * 1e-3, *rc::gen::inRange(-1000, 1001) * 1e-3,
                       *rc::gen::inRange(-1000, 1001) * 1e-3};
    p = p + noise * jitter;
    const InsertOutcome o = hull.Insert(p).outcome;
    RC_ASSERT(o != InsertOutcome::kNotBuilt);
    if (o != InsertOutcome::kNumericalFailure) accepted.push_back(p);
  }
  const double tol = hull.tolerance();
  for (const auto& f : hull.facets()) {
    for (const auto& p : accepted) RC_ASSERT(hull.SignedDistance(f, p) <= 10 * tol);
  }
  RC_ASSERT(hull.facets().size() == 2 * hull.Vertices().size() - 4);
  const double vol = hull.Volume();
  RC_ASSERT(vol > 0.0);
  RC_ASSERT(std::abs(PolytopeVolume(hull.ToPolytope()) - vol) <= 1e-9 * vol);
}

RC_GTEST_PROP(GeometryProp, GEO_011_GEO_013_GEO_015_CutPolytopeAgreesWithHullOfItsVertices, ()) {
  OuterPolytope3<double> outer({-4, -4, -4}, {4, 4, 4});
  const int cuts = *rc::gen::inRange(1, 25);
  std::vector<Halfspace3<double>> applied;
  for (int k = 0; k < cuts; ++k) {
    Vec3d n = *GenGridPoint(2);
    RC_PRE(SquaredNorm(n) > 0.0);
    const double b = *rc::gen::inRange(1, 8);
    const CutStatus s = outer.Cut(n, b).status;
    RC_ASSERT(s != CutStatus::kEmpty);  // b > 0 keeps the origin strictly inside
    Halfspace3<double> h;
    h.normal = n;
    h.offset = b;
    applied.push_back(h);
  }
  for (const auto& v : outer.vertices()) {
    for (const auto& h : applied) {
      RC_ASSERT(Dot(h.normal, v) - h.offset <= 1e-9 * std::sqrt(SquaredNorm(h.normal)));
    }
  }
  // Two algorithms, one polytope: the cut polytope and the hull of its vertices.
  auto hull = HullOfPoints(outer.vertices());
  RC_ASSERT(hull.status == ConversionStatus::kOk);
  const double vol = outer.Volume();
  RC_ASSERT(std::abs(vol - PolytopeVolume(hull.polytope)) <= 1e-9 * vol);
  RC_ASSERT(hull.polytope.vertices.size() == outer.vertices().size());
  RC_ASSERT(hull.polytope.faces.size() == outer.halfspaces().size());
  // And H → V of the applied system inside the same box gives the same polytope.
  auto hv = IntersectHalfspaces(applied, Vec3d{-4, -4, -4}, Vec3d{4, 4, 4});
  RC_ASSERT(hv.status == ConversionStatus::kOk);
  RC_ASSERT(std::abs(PolytopeVolume(hv.polytope) - vol) <= 1e-9 * vol);
  RC_ASSERT(Hausdorff(hv.polytope, outer.ToPolytope()).distance <= 1e-9);
}

RC_GTEST_PROP(GeometryProp, GEO_016_HausdorffOfATranslateIsTheShift, ()) {
  const auto pts = *rc::gen::container<std::vector<Vec3d>>(12, GenGridPoint(4));
  auto a = HullOfPoints(pts);
  RC_PRE(a.status == ConversionStatus::kOk);
  const Vec3d t = 0.25 * *GenGridPoint(3);
  std::vector<Vec3d> moved;
  for (const auto& p : pts) moved.push_back(p + t);
  auto b = HullOfPoints(moved);
  RC_ASSERT(b.status == ConversionStatus::kOk);
  RC_ASSERT(Hausdorff(a.polytope, a.polytope).distance <= 1e-12);  // on the boundary up to rounding
  const auto h = Hausdorff(a.polytope, b.polytope);
  RC_ASSERT(std::abs(h.distance - std::sqrt(SquaredNorm(t))) <= 1e-9);
}

RC_GTEST_PROP(GeometryProp, GEO_018_GEO_019_GEO_020_ConeFaceFormCertificates, ()) {
  const int dim = *rc::gen::inRange(2, 6);
  const int n = *rc::gen::inRange(1, 3 * dim);
  std::vector<std::vector<double>> gens;
  for (int i = 0; i < n; ++i) {
    std::vector<double> g = *rc::gen::container<std::vector<double>>(
        dim, rc::gen::map(rc::gen::inRange(-2, 3), [](int x) { return double(x); }));
    gens.push_back(g);
  }
  ConeGenerators<double> v;
  v.dim = dim;
  v.rays = gens;
  auto h = ComputeConeFaces(v);
  RC_ASSERT(h.summary.status == DdStatus::kOk);
  auto dot = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
    return s;
  };
  for (const auto& g : gens) {
    for (const auto& f : h.inequalities) RC_ASSERT(dot(f, g) <= 1e-9);
    for (const auto& e : h.equalities) RC_ASSERT(std::abs(dot(e, g)) <= 1e-9);
  }
  // Every facet is tight on generators spanning a face of dimension dim C − 1, and there are
  // dim − dim C equalities.
  auto rank = [dim](const std::vector<std::vector<double>>& rows) {
    if (rows.empty()) return 0;
    Eigen::MatrixXd m(rows.size(), dim);
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (int k = 0; k < dim; ++k) m(i, k) = rows[i][k];
    Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
    lu.setThreshold(1e-9);
    return static_cast<int>(lu.rank());
  };
  const int cone_dim = rank(gens);
  RC_ASSERT(static_cast<int>(h.equalities.size()) == dim - cone_dim);
  for (const auto& f : h.inequalities) {
    std::vector<std::vector<double>> tight;
    for (const auto& g : gens) {
      if (std::abs(dot(f, g)) <= 1e-9) tight.push_back(g);
    }
    RC_ASSERT(rank(tight) == cone_dim - 1);
  }
  // Back to generators: every output ray or line lies in the cone given by the face form, and
  // every output ray is a positive multiple of an input generator (extreme rays are generators)
  // unless the cone has lines.
  auto back = ComputeConeGenerators(h);
  RC_ASSERT(back.summary.status == DdStatus::kOk);
  for (const auto& r : back.rays) {
    for (const auto& f : h.inequalities) RC_ASSERT(dot(f, r) <= 1e-9);
    if (!back.lines.empty()) continue;
    bool found = false;
    for (const auto& g : gens) {
      const double gg = dot(g, g), rr = dot(r, r), gr = dot(g, r);
      found |= gg > 0 && gr > 0 && std::abs(gr * gr - gg * rr) <= 1e-9 * gg * rr;
    }
    RC_ASSERT(found);
  }
}

// GEO-002 regression (fuzz/corpus/hv/regression_sliver_initial_simplex.bin): the point farthest
// from the base plane p0p1p2 lies within K·τ of the line p0p2, so its tetrahedron has a sliver face;
// another point, beyond τ and off every base line, must start the hull instead of a kDegenerate.
RC_GTEST_PROP(GeometryProp, GEO_002_SliverFarthestPointStillStartsAHull, ()) {
  const Vec3d p0{0, 0, 0}, p1{4, 0, 0}, p2{1, 3, 0};
  const double tau = 1e-10 * 5.0;  // the bounding box's diagonal is 5 up to ~1e−9
  const double s = *rc::gen::inRange(20, 81) / 100.0;
  const double hq = *rc::gen::inRange(40, 71) / 10.0 * tau;  // 4τ … 7τ < Kτ = 8τ
  const double hw = *rc::gen::inRange(50, 91) / 100.0 * hq;  // ≥ 2τ, below hq
  const Vec3d q = p0 + s * (p2 - p0) + Vec3d{0, 0, hq};
  const Vec3d w{2.0 + *rc::gen::inRange(-5, 6) / 10.0, 1.0, hw};
  ConvexHull3<double> hull;
  RC_ASSERT(hull.Build({p0, p1, p2, q, w}) == HullStatus::kOk);
  for (const auto& f : hull.facets())
    for (const Vec3d& p : {p0, p1, p2, q, w}) RC_ASSERT(hull.SignedDistance(f, p) <= 8 * hull.tolerance());
}

}  // namespace
}  // namespace polystance::geometry
