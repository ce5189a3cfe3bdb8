// Point-to-polytope distance by face enumeration, and the Hausdorff distance over vertices.

#include "polystance/geometry/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace polystance::geometry {
namespace {

// Nearest point of the segment [a, b] to p.
Vec3d ClosestOnSegment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double len2 = SquaredNorm(ab);
  if (len2 == 0.0) return a;
  const double t = std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

// A polytope's halfspaces as arrays (the per-point pass over them is then a tight loop), with
// the margin's coefficients: searched faces need s > −1e−9 (|b| + ‖n‖‖p‖); ‖n‖ ≤ (1 + ‖n‖²)/2
// avoids a square root per face, and a face more is only searched in vain.
struct FaceTable {
  std::vector<double> nx, ny, nz, b, abs_b, half_norm;
  std::vector<double> slack;  // per point, reused
  explicit FaceTable(const Polytope3d& poly) {
    const std::size_t n = poly.halfspaces.size();
    for (auto* v : {&nx, &ny, &nz, &b, &abs_b, &half_norm}) v->resize(n);
    slack.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
      const auto& h = poly.halfspaces[f];
      nx[f] = h.normal.x, ny[f] = h.normal.y, nz[f] = h.normal.z, b[f] = h.offset;
      abs_b[f] = std::abs(h.offset);
      half_norm[f] = 0.5 * (1.0 + SquaredNorm(h.normal));
    }
  }
};

double Distance(const Vec3d& p, const Polytope3d& poly, FaceTable& t, Vec3d* closest) {
  // The nearest point q of a convex polytope lies on a facet that p violates: p − q = Σ λ_k n_k
  // (λ ≥ 0) over the facets through q, so Σ λ_k (n_kᵀp − b_k) = |p − q|² > 0. Only those faces
  // are searched — with a rounding margin: a point within rounding of the boundary can violate a
  // neighbouring facet's rounded plane but not the one its nearest point lies on, so faces whose
  // plane p lies on within 1e−9 (relative) are searched too.
  const std::size_t nh = t.b.size();
  bool inside = true;
  for (std::size_t f = 0; f < nh; ++f) {
    t.slack[f] = t.nx[f] * p.x + t.ny[f] * p.y + t.nz[f] * p.z - t.b[f];
    inside &= !(t.slack[f] > 0.0);
  }
  if (inside) {
    if (closest) *closest = p;
    return 0.0;
  }
  const double p_norm = std::sqrt(SquaredNorm(p));
  double best = std::numeric_limits<double>::infinity();
  Vec3d best_point = p;
  for (std::size_t f = 0; f < poly.faces.size(); ++f) {
    const double s = t.slack[f];
    if (!(s > -1e-9 * (t.abs_b[f] + t.half_norm[f] * p_norm))) continue;
    const auto& face = poly.faces[f];
    const auto& h = poly.halfspaces[f];
    const double len = std::sqrt(SquaredNorm(h.normal));
    const Vec3d n = h.normal / len;
    // Project on the face plane; inside the ccw polygon iff left of every edge (seen along n).
    const Vec3d q = p - (s / len) * n;
    bool in_polygon = true;
    for (std::size_t k = 0; k < face.size() && in_polygon; ++k) {
      const Vec3d& a = poly.vertices[face[k]];
      const Vec3d& b = poly.vertices[face[(k + 1) % face.size()]];
      if (Dot(Cross(b - a, q - a), n) < 0.0) in_polygon = false;
    }
    auto consider = [&](const Vec3d& x) {
      const double d = SquaredNorm(p - x);
      if (d < best) best = d, best_point = x;
    };
    if (in_polygon) {
      consider(q);
    } else {
      for (std::size_t k = 0; k < face.size(); ++k) {
        consider(ClosestOnSegment(p, poly.vertices[face[k]], poly.vertices[face[(k + 1) % face.size()]]));
      }
    }
  }
  if (closest) *closest = best_point;
  return std::sqrt(best);
}

}  // namespace

double DistanceToPolytope(const Vec3d& p, const Polytope3d& poly, Vec3d* closest) {
  if (poly.empty() || poly.faces.empty()) throw std::invalid_argument("polytope is empty");
  FaceTable table(poly);
  return Distance(p, poly, table, closest);
}

HausdorffDistance3 Hausdorff(const Polytope3d& a, const Polytope3d& b) {
  if (a.empty()) throw std::invalid_argument("a is empty");
  if (b.empty()) throw std::invalid_argument("b is empty");
  if (a.faces.empty()) throw std::invalid_argument("polytope is empty");
  if (b.faces.empty()) throw std::invalid_argument("polytope is empty");
  FaceTable table_a(a), table_b(b);
  HausdorffDistance3 out;
  for (const auto& v : a.vertices) {
    const double d = Distance(v, b, table_b, nullptr);
    if (d > out.a_to_b) out.a_to_b = d;
    if (d > out.distance) out.distance = d, out.witness = v, out.witness_in_a = true;
  }
  for (const auto& v : b.vertices) {
    const double d = Distance(v, a, table_a, nullptr);
    if (d > out.b_to_a) out.b_to_a = d;
    if (d > out.distance) out.distance = d, out.witness = v, out.witness_in_a = false;
  }
  return out;
}

}  // namespace polystance::geometry
