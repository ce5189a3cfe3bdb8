#pragma once
/// \file A bounded convex polytope in R³ held both ways: vertices + polygonal faces and the
/// halfspaces nᵀx ≤ b supporting those faces (spec GEO-011). The common output of the hull, the
/// outer cut polytope and the H↔V conversions; the input of the mesh writers and of Hausdorff.

#include <cstdint>
#include <string>
#include <vector>

#include "polystance/geometry/vec3.h"

namespace polystance::geometry {

/// Where a halfspace came from: the initial (CoM) box, a cut by the caller, a hull facet, or an
/// input list (H→V conversion).
enum class HalfspaceOrigin { kBox, kCut, kHull, kInput };

/// The snake_case name of an origin ("box", "cut", "hull", "input").
std::string ToString(HalfspaceOrigin origin);

/// nᵀx ≤ offset. For double the normal is a unit vector; for exact types it is any positive
/// multiple (normalizing would need a square root), and offset is scaled alike.
template <class T>
struct Halfspace3 {
  Vec3T<T> normal;
  T offset{0};
  std::uint64_t id = 0;                 ///< unique within the object that made it
  HalfspaceOrigin origin = HalfspaceOrigin::kInput;
  int box_face = -1;                    ///< 0..5 = −x,+x,−y,+y,−z,+z for box halfspaces, else −1
  std::int64_t tag = 0;                 ///< caller's label (cut tag, input index)
};

template <class T>
struct Polytope3 {
  std::vector<Vec3T<T>> vertices;
  std::vector<std::vector<int>> faces;  ///< vertex indices, counter-clockwise seen from outside
  std::vector<Halfspace3<T>> halfspaces;  ///< halfspaces[k] supports faces[k]

  bool empty() const { return vertices.empty(); }
};

using Polytope3d = Polytope3<double>;

/// The same polytope with every number rounded to the nearest double (normals re-normalized).
template <class T>
Polytope3d ToDoublePolytope(const Polytope3<T>& p);

/// Signed volume by the divergence theorem: V = (1/6) Σ_faces Σ_fan (a−o)·((b−o)×(c−o)), with
/// o = vertices[0] to limit cancellation. Exact for exact T.
template <class T>
T PolytopeVolume(const Polytope3<T>& p);

// ---------------------------------------------------------------------------------------------

template <class T>
Polytope3d ToDoublePolytope(const Polytope3<T>& p) {
  Polytope3d out;
  out.vertices.reserve(p.vertices.size());
  for (const auto& v : p.vertices) out.vertices.push_back({NumberTraits<T>::ToDouble(v.x),
                                                           NumberTraits<T>::ToDouble(v.y),
                                                           NumberTraits<T>::ToDouble(v.z)});
  out.faces = p.faces;
  out.halfspaces.reserve(p.halfspaces.size());
  for (const auto& h : p.halfspaces) {
    Halfspace3<double> d;
    Eigen::Vector3d n = ToEigen(h.normal);
    double scale = n.norm();
    if (scale == 0.0) scale = 1.0;
    d.normal = {n.x() / scale, n.y() / scale, n.z() / scale};
    d.offset = NumberTraits<T>::ToDouble(h.offset) / scale;
    d.id = h.id;
    d.origin = h.origin;
    d.box_face = h.box_face;
    d.tag = h.tag;
    out.halfspaces.push_back(d);
  }
  return out;
}

template <class T>
T PolytopeVolume(const Polytope3<T>& p) {
  T six_volume(0);
  if (p.vertices.empty()) return six_volume;
  const Vec3T<T>& o = p.vertices[0];
  for (const auto& face : p.faces) {
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      six_volume = six_volume + Dot(p.vertices[face[0]] - o,
                                    Cross(p.vertices[face[k]] - o, p.vertices[face[k + 1]] - o));
    }
  }
  return six_volume / T(6);
}

}  // namespace polystance::geometry
