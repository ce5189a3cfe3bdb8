// Point-to-polytope distance by face enumeration, and the Hausdorff distance over vertices.

#include "polystance/geometry/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

}  // namespace

double DistanceToPolytope(const Vec3d& p, const Polytope3d& poly, Vec3d* closest) {
  if (poly.empty() || poly.faces.empty()) throw std::invalid_argument("polytope is empty");
  // The nearest point q of a convex polytope lies on a facet that p violates: p − q = Σ λ_k n_k
  // (λ ≥ 0) over the facets through q, so Σ λ_k (n_kᵀp − b_k) = |p − q|² > 0. Only those faces
  // are searched — with a rounding margin: a point within rounding of the boundary can violate a
  // neighbouring facet's rounded plane but not the one its nearest point lies on, so faces whose
  // plane p lies on within 1e−9 (relative) are searched too.
  bool inside = true;
  for (const auto& h : poly.halfspaces) {
    if (Dot(h.normal, p) - h.offset > 0.0) inside = false;
  }
  if (inside) {
    if (closest) *closest = p;
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  Vec3d best_point = p;
  for (std::size_t f = 0; f < poly.faces.size(); ++f) {
    const auto& face = poly.faces[f];
    const auto& h = poly.halfspaces[f];
    const double len = std::sqrt(SquaredNorm(h.normal));
    const double margin = 1e-9 * (std::abs(h.offset) + len * std::sqrt(SquaredNorm(p)));
    if (!(Dot(h.normal, p) - h.offset > -margin)) continue;
    const Vec3d n = h.normal / len;
    // Project on the face plane; inside the ccw polygon iff left of every edge (seen along n).
    const Vec3d q = p - (Dot(n, p) - h.offset / len) * n;
    bool in_polygon = true;
    for (std::size_t k = 0; k < face.size() && in_polygon; ++k) {
      const Vec3d& a = poly.vertices[face[k]];
      const Vec3d& b = poly.vertices[face[(k + 1) % face.size()]];
      if (Dot(Cross(b - a, q - a), n) < 0.0) in_polygon = false;
    }
    auto consider = [&](const Vec3d& x) {
      const double d = std::sqrt(SquaredNorm(p - x));
      if (d < best) best = d, best_point = x;
    };
    if (in_polygon) {
      consider(q);
    } else {
      for (std::size_t k = 0; k < face.size(); ++k) {
        consider(ClosestOnSegment(p, poly.vertices[face[k]],
                                  poly.vertices[face[(k + 1) % face.size()]]));
      }
    }
  }
  if (closest) *closest = best_point;
  return best;
}

HausdorffDistance3 Hausdorff(const Polytope3d& a, const Polytope3d& b) {
  if (a.empty()) throw std::invalid_argument("a is empty");
  if (b.empty()) throw std::invalid_argument("b is empty");
  HausdorffDistance3 out;
  for (const auto& v : a.vertices) {
    const double d = DistanceToPolytope(v, b);
    if (d > out.a_to_b) out.a_to_b = d;
    if (d > out.distance) out.distance = d, out.witness = v, out.witness_in_a = true;
  }
  for (const auto& v : b.vertices) {
    const double d = DistanceToPolytope(v, a);
    if (d > out.b_to_a) out.b_to_a = d;
    if (d > out.distance) out.distance = d, out.witness = v, out.witness_in_a = false;
  }
  return out;
}

}  // namespace polystance::geometry
