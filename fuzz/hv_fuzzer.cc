// H ↔ V conversion fuzzer (spec/ci.md FUZ-003): the same small point set (V → H, HullOfPoints) or
// halfspace system (H → V, IntersectHalfspaces) converted in double and in exact rationals
// (CGAL::Gmpq). The exact result is checked against its own evidence, the double one against the
// exact one within the tolerances of spec/geometry.md (GEO-001, GEO-003).
// Checks: FUZ-003, GEO-003, GEO-004, GEO-011, GEO-013, GEO-014, GEO-015, GEO-021
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/gmpq_traits.h"
#include "polystance/geometry/hv_conversion.h"

namespace {

using namespace polystance::geometry;
using Q = CGAL::Gmpq;
using Vq = Vec3T<Q>;

void Fail(const char* why) {
  std::fprintf(stderr, "hv_fuzzer invariant broken: %s\n", why);
  std::abort();
}

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double Raw() {
    uint8_t b[8];
    for (auto& x : b) x = Byte();
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
};

// The input domain of a raw double: finite, |x| ≤ 1e6, and 0 or |x| ≥ 1e−6.
bool InRawDomain(double x) { return std::isfinite(x) && std::abs(x) <= 1e6 && (x == 0 || std::abs(x) >= 1e-6); }

Vq Exact(const Vec3d& p) { return {Q(p.x), Q(p.y), Q(p.z)}; }
double D(const Q& x) { return CGAL::to_double(x); }

// Signed distance of p to nᵀx ≤ b for an exact (unnormalized) halfspace, rounded.
double Distance(const Halfspace3<Q>& h, const Vq& p) {
  return D(Dot(h.normal, p) - h.offset) / std::sqrt(D(SquaredNorm(h.normal)));
}

double Diagonal(const std::vector<Vec3d>& pts) {
  Vec3d lo = pts[0], hi = pts[0];
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return std::sqrt(SquaredNorm(hi - lo));
}

// Surface area of a polytope (rounded): Σ_faces |Σ_k (v_k − v_0) × (v_{k+1} − v_0)| / 2.
template <class T>
double SurfaceArea(const Polytope3<T>& p) {
  double area = 0;
  for (const auto& face : p.faces) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const Eigen::Vector3d o = ToEigen(p.vertices[face[0]]);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      n += (ToEigen(p.vertices[face[k]]) - o).cross(ToEigen(p.vertices[face[k + 1]]) - o);
    area += n.norm() / 2;
  }
  return area;
}

// Closed, consistently oriented face structure: faces of ≥ 3 valid vertices, every directed edge
// once and its reverse once (a 2-manifold), every vertex on ≥ 3 faces, V − E + F = 2.
template <class T>
void CheckFaceStructure(const Polytope3<T>& p, const char* what) {
  if (p.faces.size() != p.halfspaces.size() || p.faces.size() < 4 || p.vertices.size() < 4) Fail(what);
  std::map<std::pair<int, int>, int> edges;
  std::vector<int> faces_at(p.vertices.size(), 0);
  for (const auto& face : p.faces) {
    if (face.size() < 3) Fail(what);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      if (a < 0 || a >= static_cast<int>(p.vertices.size()) || a == b) Fail(what);
      if (++edges[{a, b}] != 1) Fail(what);
      ++faces_at[a];
    }
  }
  for (const auto& [e, count] : edges)
    if (edges.count({e.second, e.first}) != 1) Fail(what);
  for (int f : faces_at)
    if (f < 3) Fail(what);
  const long v = static_cast<long>(p.vertices.size()), e = static_cast<long>(edges.size()) / 2,
             f = static_cast<long>(p.faces.size());
  if (v - e + f != 2) Fail(what);
}

// Exact evidence of a polytope's faces: each face's vertices exactly on its plane, every other
// vertex strictly inside, each polygon strictly convex and counter-clockwise seen from outside.
void CheckExactFaces(const Polytope3<Q>& p) {
  CheckFaceStructure(p, "exact face structure inconsistent");
  for (std::size_t k = 0; k < p.faces.size(); ++k) {
    const auto& face = p.faces[k];
    const auto& h = p.halfspaces[k];
    std::vector<char> on(p.vertices.size(), 0);
    for (int v : face) on[v] = 1;
    for (std::size_t v = 0; v < p.vertices.size(); ++v) {
      const Q s = Dot(h.normal, p.vertices[v]) - h.offset;
      if (on[v] ? s != 0 : !(s < 0)) Fail("exact face plane does not support its face alone");
    }
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Vq& a = p.vertices[face[i]];
      const Vq& b = p.vertices[face[(i + 1) % face.size()]];
      const Vq& c = p.vertices[face[(i + 2) % face.size()]];
      if (!(Q(0) < Dot(Cross(b - a, c - b), h.normal))) Fail("exact face not strictly convex ccw");
    }
  }
  if (!(Q(0) < PolytopeVolume(p))) Fail("exact volume not positive");
}

// The float triangulation (GEO-004): neighbour links symmetric, F = 2V − 4.
void CheckTriangulation(const ConvexHull3<double>& hull) {
  const auto& facets = hull.facets();
  for (std::size_t f = 0; f < facets.size(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const int g = facets[f].neighbors[e];
      if (g < 0 || g >= static_cast<int>(facets.size())) Fail("float facet neighbour out of range");
      const int a = facets[f].vertices[e], b = facets[f].vertices[(e + 1) % 3];
      bool back = false;
      for (int k = 0; k < 3; ++k)
        back |= facets[g].vertices[k] == b && facets[g].vertices[(k + 1) % 3] == a && facets[g].neighbors[k] == static_cast<int>(f);
      if (!back) Fail("float facet neighbours not symmetric");
    }
  }
  if (facets.size() != 2 * hull.Vertices().size() - 4) Fail("float triangulation: F != 2V - 4");
}

// Features of an input relative to a length δ (GEO-001: results are exact when every feature
// exceeds the tolerance): distinct points are > δ apart and every point is on or > δ off every
// plane.
bool WellSeparated(const std::vector<Vq>& points, const std::vector<Halfspace3<Q>>& planes, double delta) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (points[i] != points[j] && D(SquaredNorm(points[i] - points[j])) <= delta * delta) return false;
  for (const auto& p : points)
    for (const auto& h : planes) {
      if (Dot(h.normal, p) == h.offset) continue;
      if (std::abs(Distance(h, p)) <= delta) return false;
    }
  return true;
}

constexpr double kK = ConvexHull3<double>::kThinFacetFactor;

// GEO-002 (double): Build may refuse a set whose points span R³ beyond τ only if every point
// farther than τ from the plane p0p1p2 makes a tetrahedron with a face of height ≤ K·τ. p1, p2
// are chosen as Build does (same double expressions); distances and heights are exact, with 0.1 %
// margins for the rounding of Build's own tests.
bool NonSliverTetrahedronExists(const std::vector<Vec3d>& pts, double tau) {
  if (pts.size() < 4) return false;
  std::size_t i1 = 0, i2 = 0;
  double best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (best < SquaredNorm(pts[i] - pts[0])) best = SquaredNorm(pts[i] - pts[0]), i1 = i;
  const Vec3d e1 = pts[i1] - pts[0];
  best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (best < SquaredNorm(Cross(pts[i] - pts[0], e1))) best = SquaredNorm(Cross(pts[i] - pts[0], e1)), i2 = i;
  if (i1 == 0 || i2 == 0) return false;
  const Vq p0 = Exact(pts[0]), p1 = Exact(pts[i1]), p2 = Exact(pts[i2]);
  const Vq n = Cross(p1 - p0, p2 - p0);
  if (n == Vq()) return false;
  auto min_height_sq = [](const Vq& a, const Vq& b, const Vq& c) {
    const Q longest = std::max({SquaredNorm(b - a), SquaredNorm(c - b), SquaredNorm(a - c)});
    return D(SquaredNorm(Cross(b - a, c - a)) / longest);
  };
  const double sliver = 1.001 * kK * tau;
  for (const auto& p : pts) {
    const Vq q = Exact(p);
    const Q s = Dot(n, q - p0);
    if (D(s * s / SquaredNorm(n)) <= 1.001 * 1.001 * tau * tau) continue;
    if (min_height_sq(p0, p1, p2) > sliver * sliver && min_height_sq(p0, p1, q) > sliver * sliver &&
        min_height_sq(p0, p2, q) > sliver * sliver && min_height_sq(p1, p2, q) > sliver * sliver)
      return true;
  }
  return false;
}

// V → H. Points: 1…14.
void PointsCase(const std::vector<Vec3d>& pts) {
  const double length = Diagonal(pts);
  const double tau = HullOptions{}.relative_tolerance * length;
  std::vector<Vq> exact_pts;
  for (const auto& p : pts) exact_pts.push_back(Exact(p));

  const PointsHull3<Q> exact = HullOfPoints(exact_pts);
  const PointsHull3<double> fl = HullOfPoints(pts);
  ConvexHull3<double> hull;  // the same build (GEO-005), for the triangle-level guarantees
  const HullStatus hull_status = hull.Build(pts);

  // Exact evidence.
  if (exact.status == ConversionStatus::kDegenerate) {
    // Fewer than 4 points, or all on one plane exactly.
    if (pts.size() >= 4) {
      std::size_t i1 = 0, i2 = 0;
      for (std::size_t i = 1; i < pts.size() && !i1; ++i) i1 = exact_pts[i] != exact_pts[0] ? i : 0;
      Vq n;
      for (std::size_t i = 1; i < pts.size() && i1 && !i2; ++i) {
        n = Cross(exact_pts[i1] - exact_pts[0], exact_pts[i] - exact_pts[0]);
        i2 = n != Vq() ? i : 0;
      }
      for (std::size_t i = 0; i < pts.size() && i2; ++i)
        if (Dot(n, exact_pts[i] - exact_pts[0]) != 0) Fail("exact degenerate but the points span R3");
    }
    if (fl.status != ConversionStatus::kDegenerate) Fail("exact degenerate, double not");
    return;
  }
  if (exact.status != ConversionStatus::kOk || exact.refused_points != 0) Fail("exact hull status");
  const Polytope3<Q>& e = exact.polytope;
  CheckExactFaces(e);
  for (const auto& v : e.vertices)
    if (std::find(exact_pts.begin(), exact_pts.end(), v) == exact_pts.end()) Fail("exact hull vertex not an input point");
  for (const auto& p : exact_pts)
    for (const auto& h : e.halfspaces)
      if (Q(0) < Dot(h.normal, p) - h.offset) Fail("input point outside the exact hull");
  ConvexHull3<Q> exact_hull;
  exact_hull.Build(exact_pts);
  if (exact_hull.Volume() != PolytopeVolume(e)) Fail("exact volume: triangles and merged faces differ");
  const double area = SurfaceArea(e);
  const double volume = D(PolytopeVolume(e));
  const double rounding = 1e-12 * length * length * length;

  // Double against exact.
  if (fl.status == ConversionStatus::kDegenerate) {
    // GEO-002: all points within τ of a plane (a slab of width 2τ: V ≤ τ·A), or only sliver
    // tetrahedra beyond τ.
    if (volume > 1.01 * tau * area + rounding && NonSliverTetrahedronExists(pts, tau))
      Fail("double degenerate, exact hull neither flat within tau nor made of slivers");
    return;
  }
  if (fl.status != ConversionStatus::kOk || hull_status != HullStatus::kOk) Fail("double hull status");
  const Polytope3d& f = fl.polytope;
  const Polytope3d g = hull.ToPolytope();
  if (g.vertices.size() != f.vertices.size() || g.faces != f.faces || hull.numerical_failures() != fl.refused_points)
    Fail("HullOfPoints differs from ConvexHull3::Build on the same input");
  CheckTriangulation(hull);
  for (const auto& v : f.vertices)
    if (std::find(pts.begin(), pts.end(), v) == pts.end()) Fail("double hull vertex not an input point");
  // GEO-003: every point not refused is within K·τ of every final facet.
  const double slack = kK * hull.tolerance() + 1e-15 * length;
  int beyond = 0;
  for (const auto& p : pts) {
    bool out = false;
    for (const auto& t : hull.facets()) out |= hull.SignedDistance(t, p) > slack;
    beyond += out;
  }
  if (beyond > fl.refused_points) Fail("an input point beyond a double facet by more than K tau");
  if (fl.refused_points > 0) return;
  // Each double vertex is on some double facet that every point is within Kτ beyond, so it is
  // within Kτ of the exact boundary.
  for (const auto& v : f.vertices) {
    double best = -1e300;
    for (const auto& h : e.halfspaces) best = std::max(best, Distance(h, Exact(v)));
    if (best < -slack) Fail("a double vertex deep inside the exact hull");
  }
  // conv(double vertices) ⊆ exact hull ⊆ its Kτ-relaxation.
  const double fvol = PolytopeVolume(f);
  if (fvol > volume + rounding || volume - fvol > slack * area + rounding) Fail("double and exact volumes differ");
  // Well-separated input (features > 1e6 τ): the same extreme points and faces.
  if (WellSeparated(exact_pts, e.halfspaces, 1e6 * tau)) {
    if (f.vertices.size() != e.vertices.size() || f.faces.size() != e.faces.size())
      Fail("well-separated input: double and exact hulls differ");
    for (const auto& v : e.vertices)
      if (std::find(f.vertices.begin(), f.vertices.end(), Vec3d{D(v.x), D(v.y), D(v.z)}) == f.vertices.end())
        Fail("well-separated input: an exact vertex missing from the double hull");
  }
}

Vec3d BoxCorner(double half, int sign) { return {sign * half, sign * half, sign * half}; }

// The exact plane of box face `face` (0..5 = −x, +x, −y, +y, −z, +z) of [−half, half]³.
Halfspace3<Q> BoxPlane(int face, double half) {
  Halfspace3<Q> h;
  h.normal[face / 2] = face % 2 ? Q(1) : Q(-1);
  h.offset = Q(half);
  return h;
}

bool SamePlane(const Halfspace3<Q>& a, const Halfspace3<Q>& b) {
  const Q dot = Dot(a.normal, b.normal);
  return Cross(a.normal, b.normal) == Vq() && Q(0) < dot && a.offset * SquaredNorm(b.normal) == b.offset * dot;
}

// Whether ≥ 3 non-collinear points of `pts` lie exactly on the plane of h.
bool CarriesFace(const Halfspace3<Q>& h, const std::vector<Vq>& pts) {
  std::vector<Vq> on;
  for (const auto& p : pts)
    if (Dot(h.normal, p) == h.offset) on.push_back(p);
  for (std::size_t i = 2; i < on.size(); ++i)
    for (std::size_t j = 1; j < i; ++j)
      if (Cross(on[j] - on[0], on[i] - on[0]) != Vq()) return true;
  return false;
}

// Exact evidence that {x ∈ box : system} has no interior: the feasible intersections of three
// planes (the vertices of a full-dimensional polytope would be among them) span < 3 dimensions.
void CheckExactEmpty(const std::vector<Halfspace3<Q>>& planes) {
  std::vector<Vq> feasible;
  const std::size_t n = planes.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vq &a = planes[i].normal, &b = planes[j].normal, &c = planes[k].normal;
        const Vq bc = Cross(b, c), ca = Cross(c, a), ab = Cross(a, b);
        const Q det = Dot(a, bc);
        if (det == 0) continue;
        const Vq x = (planes[i].offset * bc + planes[j].offset * ca + planes[k].offset * ab) / det;
        bool inside = true;
        for (const auto& h : planes) inside = inside && !(h.offset < Dot(h.normal, x));
        if (inside) feasible.push_back(x);
      }
  // Affine dimension: p1 ≠ p0, p2 off the line p0p1, then no point may leave the plane p0p1p2.
  std::size_t i1 = 0, i2 = 0;
  for (std::size_t i = 1; i < feasible.size() && !i1; ++i) i1 = feasible[i] != feasible[0] ? i : 0;
  Vq normal;
  for (std::size_t i = 1; i < feasible.size() && i1 && !i2; ++i) {
    normal = Cross(feasible[i1] - feasible[0], feasible[i] - feasible[0]);
    i2 = normal != Vq() ? i : 0;
  }
  for (std::size_t i = 1; i < feasible.size() && i2; ++i)
    if (Dot(normal, feasible[i] - feasible[0]) != 0) Fail("exact empty but the system has interior");
}

// H → V. Up to 10 halfspaces in the box [−half, half]³.
void HalfspacesCase(const std::vector<Halfspace3<double>>& hs, double half) {
  const double length = 2 * half * std::sqrt(3.0);
  const double tau = OuterOptions{}.relative_tolerance * length;
  const double slack = kK * tau;
  const double rounding = 1e-12 * length * length * length;
  std::vector<Halfspace3<Q>> exact_hs, planes;
  for (const auto& h : hs) {
    Halfspace3<Q> q;
    q.normal = Exact(h.normal);
    q.offset = Q(h.offset);
    exact_hs.push_back(q);
  }
  for (int face = 0; face < 6; ++face) planes.push_back(BoxPlane(face, half));
  planes.insert(planes.end(), exact_hs.begin(), exact_hs.end());

  const auto exact = IntersectHalfspaces(exact_hs, Exact(BoxCorner(half, -1)), Exact(BoxCorner(half, 1)));
  const auto fl = IntersectHalfspaces(hs, BoxCorner(half, -1), BoxCorner(half, 1));
  if (fl.status == ConversionStatus::kOk) CheckFaceStructure(fl.polytope, "double face structure inconsistent");

  if (exact.status == ConversionStatus::kEmpty) {
    CheckExactEmpty(planes);
    if (fl.status == ConversionStatus::kOk) {
      const double fvol = PolytopeVolume(fl.polytope);
      if (fvol > slack * SurfaceArea(fl.polytope) + rounding) Fail("exact empty, double polytope not flat within K tau");
    } else if (fl.status != ConversionStatus::kEmpty) {
      Fail("double status");
    }
    return;
  }
  if (exact.status != ConversionStatus::kOk) Fail("exact status");
  const Polytope3<Q>& e = exact.polytope;
  CheckExactFaces(e);
  // Every vertex inside every input and box halfspace; every face plane an input or box plane, so
  // the polytope is exactly {x ∈ box : system}.
  for (const auto& v : e.vertices)
    for (const auto& h : planes)
      if (h.offset < Dot(h.normal, v)) Fail("exact vertex outside a halfspace");
  bool touches = false;
  std::vector<int> listed;
  for (const auto& h : e.halfspaces) {
    if (h.origin == HalfspaceOrigin::kBox) {
      touches = true;
      if (h.box_face < 0 || h.box_face > 5 || !SamePlane(h, BoxPlane(h.box_face, half))) Fail("exact box face plane");
    } else {
      if (h.origin != HalfspaceOrigin::kCut || h.tag < 0 || h.tag >= static_cast<std::int64_t>(hs.size()) ||
          !SamePlane(h, exact_hs[h.tag]))
        Fail("exact face plane is not its input halfspace");
      listed.push_back(static_cast<int>(h.tag));
    }
  }
  std::sort(listed.begin(), listed.end());
  if (listed != exact.irredundant || touches != exact.touches_box) Fail("exact irredundant list or touches_box");
  if (std::adjacent_find(listed.begin(), listed.end()) != listed.end()) Fail("an input listed twice");
  // GEO-014: an input not listed carries no 2D face, unless an earlier copy (or a box face) does.
  for (std::size_t i = 0; i < hs.size(); ++i) {
    if (std::binary_search(listed.begin(), listed.end(), static_cast<int>(i)) || !CarriesFace(exact_hs[i], e.vertices)) continue;
    bool copy = false;
    for (const auto& h : e.halfspaces)
      copy |= SamePlane(h, exact_hs[i]) && (h.origin == HalfspaceOrigin::kBox || h.tag < static_cast<std::int64_t>(i));
    if (!copy) Fail("a facet-defining input is missing from the irredundant list");
  }
  const double area = SurfaceArea(e);
  const double volume = D(PolytopeVolume(e));

  // Double against exact.
  if (fl.status == ConversionStatus::kEmpty) {
    if (volume > slack * area + rounding) Fail("double empty, exact polytope not flat within K tau");
    return;
  }
  if (fl.status != ConversionStatus::kOk) Fail("double status");
  const Polytope3d& f = fl.polytope;
  for (const auto& v : f.vertices)
    for (const auto& h : e.halfspaces)
      if (Distance(h, Exact(v)) > slack) Fail("a double vertex outside the exact polytope by more than K tau");
  const double fvol = PolytopeVolume(f);
  if (std::abs(fvol - volume) > slack * (area + SurfaceArea(f)) + rounding) Fail("double and exact volumes differ");
  if (WellSeparated(e.vertices, planes, 1e6 * tau)) {
    if (f.vertices.size() != e.vertices.size() || f.faces.size() != e.faces.size() || fl.irredundant != exact.irredundant ||
        fl.touches_box != exact.touches_box)
      Fail("well-separated input: double and exact polytopes differ");
    for (const auto& v : e.vertices) {
      double best = 1e300;
      for (const auto& w : f.vertices) best = std::min(best, std::sqrt(D(SquaredNorm(Exact(w) - v))));
      if (best > slack) Fail("well-separated input: an exact vertex far from every double vertex");
    }
  }
}

}  // namespace

// Layout: byte 0 = mode (bit 0: halfspaces, bit 1: raw doubles, bits 2…7: fine perturbation p),
// byte 1 = count, byte 2 = scale 2^(b % 41 − 20) (grid) or box half-size (halfspaces), then the
// numbers: grid = int8/16 · scale (+ int8 · 2^−(8+p) · scale when p > 0), raw = 8 bytes each.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3 || size > 1024) return 0;
  Reader in(data, size);
  const uint8_t mode = in.Byte();
  const uint8_t count = in.Byte();
  const uint8_t scale_byte = in.Byte();
  const bool halfspaces = mode & 1, raw = mode & 2;
  const int fine = mode >> 2;
  const double scale = std::ldexp(1.0, scale_byte % 41 - 20);
  auto number = [&]() {
    if (raw) return in.Raw();
    double x = static_cast<int8_t>(in.Byte()) / 16.0 * scale;
    if (fine > 0) x += static_cast<int8_t>(in.Byte()) * std::ldexp(scale, -(8 + fine));
    return x;
  };
  if (!halfspaces) {
    std::vector<Vec3d> pts(1 + count % 14);
    for (auto& p : pts) p = {number(), number(), number()};
    for (const auto& p : pts)
      for (int k = 0; k < 3; ++k)
        if (raw && !InRawDomain(p[k])) return 0;
    // τ = 1e−10·L must dominate the rounding of coordinates (u·max|x|): max|x| ≤ 1e4·L.
    double magnitude = 0;
    for (const auto& p : pts) magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    const double length = Diagonal(pts);
    if (length > 0 && magnitude > 1e4 * length) return 0;
    PointsCase(pts);
    return 0;
  }
  const double half = raw ? std::ldexp(1.0, scale_byte % 21 - 10) : scale * (1 + scale_byte % 8) / 2;
  std::vector<Halfspace3<double>> hs(count % 11);
  for (auto& h : hs) {
    h.normal = raw ? Vec3d{number(), number(), number()}
                   : Vec3d{double(in.Byte() % 9) - 4, double(in.Byte() % 9) - 4, double(in.Byte() % 9) - 4};
    h.offset = number();
    if (h.normal == Vec3d() || (raw && !InRawDomain(h.offset))) return 0;
    for (int k = 0; k < 3; ++k)
      if (raw && !InRawDomain(h.normal[k])) return 0;
  }
  HalfspacesCase(hs, half);
  return 0;
}
