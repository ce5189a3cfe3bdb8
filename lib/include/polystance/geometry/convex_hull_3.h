#pragma once
/// \file Incremental 3D convex hull over any number type (spec GEO-002 … GEO-008): the inner
/// approximation I = conv(points found) of the recursive projection.
///
/// Facets are triangles, counter-clockwise seen from outside, each with a unique id, an outward
/// normal n and offset b (nᵀx ≤ b on the hull) and a caller-settable "final" flag. Insertion
/// removes the facets the new point sees and fills the horizon with a cone of new facets.
/// Tolerance policy for double (GEO-001): τ = relative_tolerance · L, L the diagonal of the
/// bounding box of the vertices accepted so far; a point sees a facet iff n̂ᵀp − b > τ (unit n̂),
/// so a point within τ of a facet's plane is on it. For exact types τ = 0.
/// Coplanar facets are kept as triangles; MergedFacets() exposes the polygonal faces.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "polystance/geometry/number_traits.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/geometry/vec3.h"

namespace polystance::geometry {

enum class HullStatus {
  kNotRun,          ///< Build() was not called
  kOk,              ///< a full-dimensional hull exists
  kDegenerate,      ///< fewer than 4 points, or all within τ of a plane (no 3D hull)
  kInvalidOptions,  ///< HullOptions::Validate failed; nothing was computed
};

enum class InsertOutcome {
  kAdded,             ///< the point was outside (beyond some facet by > τ) and is now a vertex
  kInside,            ///< strictly inside: nᵀp − b < −τ for every facet
  kOnBoundary,        ///< not outside, within τ of some facet plane (includes duplicates)
  kNumericalFailure,  ///< the visible region was not a disc (possible only for double); unchanged
  kNotBuilt,          ///< the hull has no valid state (status() != kOk)
};

/// Where a point lies relative to the hull (with the tolerance τ).
enum class PointLocation {
  kInside,      ///< s_f < −τ for every facet
  kOnBoundary,  ///< max_f s_f ∈ [−τ, τ]
  kOutside,     ///< some s_f > τ
};

std::string ToString(HullStatus status);
std::string ToString(InsertOutcome outcome);
std::string ToString(PointLocation location);

struct HullOptions {
  /// τ = relative_tolerance · L (double only); L = length_scale if > 0, else the diagonal of the
  /// bounding box of the points (Build input, grown by inserted points).
  double relative_tolerance = 1e-10;
  /// A fixed length scale for τ (e.g. the size of the expected polytope); 0 = bounding box.
  double length_scale = 0.0;
  bool Validate(std::string* why) const;
};

template <class T>
class ConvexHull3 {
 public:
  using Point = Vec3T<T>;

  /// New facets need every height > kThinFacetFactor·τ (double only); see GEO-003.
  static constexpr double kThinFacetFactor = 8.0;

  struct Facet {
    std::uint64_t id = 0;              ///< unique, increasing in creation order
    std::array<int, 3> vertices{};     ///< indices into points(), ccw seen from outside
    std::array<int, 3> neighbors{};    ///< index in facets() across edge (v[i], v[(i+1)%3])
    Point normal;                      ///< outward; unit for double, (b−a)×(c−a) for exact T
    T offset{0};                       ///< nᵀx ≤ offset on the hull
    bool final = false;                ///< caller's flag, e.g. "support point lies on it"
  };

  struct InsertResult {
    InsertOutcome outcome = InsertOutcome::kNotBuilt;
    int vertex = -1;          ///< index of the new vertex when added
    int facets_removed = 0;
    int facets_added = 0;
  };

  /// A polygonal face: adjacent coplanar triangles (within τ of the seed triangle's plane).
  struct MergedFacet {
    std::vector<int> vertices;            ///< extreme vertices only, ccw seen from outside
    Point normal;                         ///< the plane of the lowest-id triangle
    T offset{0};
    std::vector<std::uint64_t> triangle_ids;  ///< ascending
  };

  explicit ConvexHull3(const HullOptions& options = {}) : options_(options) {}

  /// Builds the hull of `points` (throws std::invalid_argument naming `points[i]` if non-finite).
  /// The initial simplex is p0 = points[0], p1 farthest from p0, p2 farthest from line p0p1,
  /// p3 farthest from plane p0p1p2 (first index on ties); the rest are inserted in input order.
  HullStatus Build(const std::vector<Point>& points);

  /// Inserts one point (throws std::invalid_argument naming `point` if non-finite).
  InsertResult Insert(const Point& p);

  /// Classifies p without inserting it (kOutside also when the hull is not built). Throws
  /// std::invalid_argument naming `point` if non-finite.
  PointLocation Locate(const Point& p) const;

  /// Insertions that returned kNumericalFailure since the last Build; after Build, the input
  /// points it finally refused (Build re-offers every point not accepted that is outside the hull
  /// until a pass adds none; see GEO-003).
  int numerical_failures() const { return numerical_failures_; }

  HullStatus status() const { return status_; }
  const HullOptions& options() const { return options_; }
  /// The absolute tolerance τ now in force (0 for exact T).
  const T& tolerance() const { return tol_; }

  /// Live facets, in creation (id) order; indices are valid until the next Insert.
  const std::vector<Facet>& facets() const { return facets_; }
  /// Every vertex ever accepted (a vertex can later become interior, see IsHullVertex).
  const std::vector<Point>& points() const { return points_; }
  /// Sequence number of the offered point that vertex v came from: Build's input index, then
  /// n, n+1, … for successive Insert calls.
  std::int64_t source(int v) const { return source_[v]; }
  bool IsHullVertex(int v) const { return incidence_[v] > 0; }
  /// Vertices of the triangulated hull, ascending.
  std::vector<int> Vertices() const;
  /// Vertices that are extreme points (incident to ≥ 3 distinct merged faces), ascending.
  std::vector<int> ExtremeVertices() const;

  /// nᵀp − offset (a distance for double; scaled by |n| for exact T).
  T SignedDistance(const Facet& f, const Point& p) const { return Dot(f.normal, p) - f.offset; }
  /// Index in facets() of the facet with this id, or −1 (binary search: facets are id-sorted).
  int FindFacet(std::uint64_t id) const;
  /// Sets the final flag of a live facet; false when no live facet has this id.
  bool SetFinal(std::uint64_t id, bool final = true);
  bool AllFinal() const;

  /// Volume by the divergence theorem: (1/6) Σ_f (a−o)·((b−o)×(c−o)); exact for exact T.
  T Volume() const;
  std::vector<MergedFacet> MergedFacets() const;
  /// The hull as a polytope with merged faces and extreme vertices only (origin kHull, id = the
  /// id of the seed triangle).
  Polytope3<T> ToPolytope() const;

 private:
  struct HorizonEdge {
    int a, b;           // directed edge of the visible facet (a → b)
    int outside_facet;  // the facet across it that stays
    int outside_edge;   // the index of the edge (b → a) in that facet
  };

  bool MakePlane(const Point& a, const Point& b, const Point& c, Point* n, T* offset) const;
  void AcceptPoint(const Point& p, std::int64_t source);
  void UpdateTolerance();
  void Compact();
  std::vector<int> GroupFacets(int* num_groups) const;

  HullOptions options_;
  HullStatus status_ = HullStatus::kNotRun;
  T tol_{0};
  std::vector<Point> points_;
  std::vector<std::int64_t> source_;
  std::vector<int> incidence_;  // live facets incident to each vertex
  std::vector<Facet> facets_;
  std::uint64_t next_id_ = 0;
  std::int64_t next_source_ = 0;
  int numerical_failures_ = 0;
  Point interior_;  // centroid of the initial simplex: strictly inside forever (the hull grows)
  Point box_min_, box_max_;
  // Workspace reused across Insert calls (no allocation in steady state).
  std::vector<T> dist_;
  std::vector<char> visible_;
  std::vector<HorizonEdge> horizon_;
  std::vector<int> horizon_at_;  // horizon edge starting at each vertex, −1 otherwise
  std::vector<int> cycle_;
  std::vector<Facet> new_facets_;
  std::vector<int> remap_;
};

// ------------------------------------------------------------------------------------------------
// Implementation.

template <class T>
bool ConvexHull3<T>::MakePlane(const Point& a, const Point& b, const Point& c, Point* n,
                               T* offset) const {
  if constexpr (NumberTraits<T>::kExact) {
    const Point cr = Cross(b - a, c - a);
    if (cr == Point()) return false;
    *n = cr;
    *offset = Dot(cr, a);
    return true;
  } else {
    // The normal of a nearly degenerate triangle has an angular error ~u/sin θ (θ its largest
    // angle), which tilts the plane by that times L at the far vertices. So: cross the two
    // shortest edges (from the vertex opposite the longest side), in long double, and reject
    // facets whose smallest height |cr|/(longest side) is ≤ kThinFacetFactor·τ: such a facet's
    // tilt is set by offsets of the order of τ, which the tolerance ignores elsewhere.
    using L = long double;
    const L ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z, cx = c.x, cy = c.y,
            cz = c.z;
    const L ab = (bx - ax) * (bx - ax) + (by - ay) * (by - ay) + (bz - az) * (bz - az);
    const L bc = (cx - bx) * (cx - bx) + (cy - by) * (cy - by) + (cz - bz) * (cz - bz);
    const L ca = (ax - cx) * (ax - cx) + (ay - cy) * (ay - cy) + (az - cz) * (az - cz);
    // Origin o and edges (u, w) with u × w = (b − a) × (c − a) (cyclic order kept).
    L ox = ax, oy = ay, oz = az, ux = bx, uy = by, uz = bz, wx = cx, wy = cy, wz = cz;
    if (ab >= bc && ab >= ca) {  // opposite c: (a − c) × (b − c)
      ox = cx, oy = cy, oz = cz, ux = ax, uy = ay, uz = az, wx = bx, wy = by, wz = bz;
    } else if (ca >= bc) {  // opposite b: (c − b) × (a − b)
      ox = bx, oy = by, oz = bz, ux = cx, uy = cy, uz = cz, wx = ax, wy = ay, wz = az;
    }
    ux -= ox, uy -= oy, uz -= oz, wx -= ox, wy -= oy, wz -= oz;
    const L nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const L len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const L base = std::sqrt(std::max({ab, bc, ca}));
    if (!(len > 0) || len <= static_cast<L>(kThinFacetFactor * tol_) * base) return false;
    const L ux1 = nx / len, uy1 = ny / len, uz1 = nz / len;
    // The centroid makes the offset symmetric in the three vertices.
    const L off = (ux1 * (ax + bx + cx) + uy1 * (ay + by + cy) + uz1 * (az + bz + cz)) / 3;
    *n = Point(static_cast<double>(ux1), static_cast<double>(uy1), static_cast<double>(uz1));
    *offset = static_cast<double>(off);
    return true;
  }
}

template <class T>
void ConvexHull3<T>::UpdateTolerance() {
  if constexpr (NumberTraits<T>::kExact) {
    tol_ = T(0);
  } else {
    Point d = box_max_ - box_min_;
    const double length = options_.length_scale > 0.0 ? options_.length_scale
                                                       : std::sqrt(SquaredNorm(d));
    tol_ = NumberTraits<T>::Tolerance(options_.relative_tolerance, length);
  }
}

template <class T>
void ConvexHull3<T>::AcceptPoint(const Point& p, std::int64_t source) {
  for (int k = 0; k < 3; ++k) {
    if (p[k] < box_min_[k]) box_min_[k] = p[k];
    if (box_max_[k] < p[k]) box_max_[k] = p[k];
  }
  points_.push_back(p);
  source_.push_back(source);
  incidence_.push_back(0);
  horizon_at_.push_back(-1);
}

template <class T>
HullStatus ConvexHull3<T>::Build(const std::vector<Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!AllFinite(points[i])) {
      throw std::invalid_argument("points[" + std::to_string(i) + "] is not finite");
    }
  }
  points_.clear();
  source_.clear();
  incidence_.clear();
  horizon_at_.clear();
  facets_.clear();
  next_id_ = 0;
  numerical_failures_ = 0;
  next_source_ = static_cast<std::int64_t>(points.size());
  std::string why;
  if (!options_.Validate(&why)) return status_ = HullStatus::kInvalidOptions;
  status_ = HullStatus::kDegenerate;
  if (points.size() < 4) return status_;

  // Tolerance from the bounding box of the whole input.
  box_min_ = box_max_ = points[0];
  for (const Point& p : points) {
    for (int k = 0; k < 3; ++k) {
      if (p[k] < box_min_[k]) box_min_[k] = p[k];
      if (box_max_[k] < p[k]) box_max_[k] = p[k];
    }
  }
  UpdateTolerance();
  const Point& p0 = points[0];
  std::size_t i1 = 0, i2 = 0, i3 = 0;
  T best(0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    T d = SquaredNorm(points[i] - p0);
    if (best < d) best = d, i1 = i;
  }
  if (i1 == 0 || !(tol_ * tol_ < best)) return status_;
  const Point e1 = points[i1] - p0;
  const T e1_sq = best;
  best = T(0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    T d = SquaredNorm(Cross(points[i] - p0, e1));  // = dist(line)² · |e1|²
    if (best < d) best = d, i2 = i;
  }
  if (i2 == 0 || !(tol_ * tol_ * e1_sq < best)) return status_;
  const Point nrm = Cross(e1, points[i2] - p0);
  const T nrm_sq = best;
  best = T(0);
  T signed_best(0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    T s = Dot(nrm, points[i] - p0);  // = dist(plane) · |nrm|
    T d = s * s;
    if (best < d) best = d, i3 = i, signed_best = s;
  }
  if (i3 == 0 || !(tol_ * tol_ * nrm_sq < best)) return status_;

  // Tetrahedron (a, b, c, d) with d below the ccw plane of (a, b, c).
  const std::array<std::array<int, 3>, 4> tri = {{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}}};
  auto simplex = [&](std::size_t k, const T& s) {
    std::array<std::size_t, 4> id = {0, i1, i2, k};
    if (T(0) < s) std::swap(id[1], id[2]);
    return id;
  };
  auto no_sliver = [&](const std::array<std::size_t, 4>& id) {
    Point n;
    T off;
    for (const auto& t : tri)
      if (!MakePlane(points[id[t[0]]], points[id[t[1]]], points[id[t[2]]], &n, &off)) return false;
    return true;
  };
  std::array<std::size_t, 4> idx = simplex(i3, signed_best);
  if (!no_sliver(idx)) {
    // Double only (exact planes exist for any non-coplanar four): the farthest point makes a face
    // with a height ≤ K·τ (it is near the line of two base points); take the farthest point from
    // the plane, beyond τ, whose tetrahedron has none (GEO-002).
    std::vector<std::pair<T, std::size_t>> candidates;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const T sv = Dot(nrm, points[i] - p0);
      if (tol_ * tol_ * nrm_sq < sv * sv) candidates.push_back({sv, i});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return b.first * b.first < a.first * a.first; });
    bool found = false;
    for (const auto& [sv, i] : candidates) {
      idx = simplex(i, sv);
      if ((found = no_sliver(idx))) break;
    }
    if (!found) return status_;
  }
  // The box (hence τ) stays that of the whole input; later insertions can only grow it.
  for (std::size_t i : idx) AcceptPoint(points[i], static_cast<std::int64_t>(i));
  for (const auto& t : tri) {
    Facet f;
    f.id = next_id_++;
    f.vertices = t;
    if (!MakePlane(points_[t[0]], points_[t[1]], points_[t[2]], &f.normal, &f.offset)) {
      // Cannot happen after the checks above, but never leave a half-built hull.
      facets_.clear();
      return status_ = HullStatus::kDegenerate;
    }
    facets_.push_back(f);
    for (int v : t) ++incidence_[v];
  }
  for (std::size_t f = 0; f < 4; ++f) {
    for (int e = 0; e < 3; ++e) {
      int a = facets_[f].vertices[e], b = facets_[f].vertices[(e + 1) % 3];
      for (std::size_t g = 0; g < 4; ++g) {
        for (int k = 0; k < 3; ++k) {
          if (facets_[g].vertices[k] == b && facets_[g].vertices[(k + 1) % 3] == a) {
            facets_[f].neighbors[e] = static_cast<int>(g);
          }
        }
      }
    }
  }
  interior_ = (points_[0] + points_[1] + points_[2] + points_[3]) / T(4);
  status_ = HullStatus::kOk;
  std::vector<std::size_t> pending;  // offered, not accepted: inside, on the boundary or refused
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == idx[0] || i == idx[1] || i == idx[2] || i == idx[3]) continue;
    next_source_ = static_cast<std::int64_t>(i);
    if (Insert(points[i]).outcome != InsertOutcome::kAdded) pending.push_back(i);
  }
  // Re-offer, in input order, every point not accepted (Insert adds it only if it is now beyond
  // some facet by > τ), until a pass adds none. A point refused for lack of a consistent cone usually fits once
  // the hull has grown. And a point found within τ of the planes of an earlier hull can lie far
  // beyond it: near an edge whose two facets meet at a small angle θ (a hull thin as a few τ) the
  // region within τ of both planes reaches ≈ τ/θ past the edge, and a facet created later across
  // that edge leaves the point outside (regression: fuzz/corpus/hv/regression_thin_hull_edge.bin).
  // A pass that continues has added a vertex, so there are at most n passes; numerical_failures()
  // counts the points the last pass refused. Exact T needs it only after a refusal (none is
  // expected): a point inside or on an exact hull stays so as the hull grows.
  for (bool added = !NumberTraits<T>::kExact || numerical_failures_ > 0; added;) {
    added = false;
    numerical_failures_ = 0;
    std::size_t kept = 0;
    for (std::size_t i : pending) {
      // Insert's own scan classifies the point first: inside or on the boundary changes nothing.
      next_source_ = static_cast<std::int64_t>(i);
      if (Insert(points[i]).outcome == InsertOutcome::kAdded) {
        added = true;
        continue;
      }
      pending[kept++] = i;
    }
    pending.resize(kept);
  }
  next_source_ = static_cast<std::int64_t>(points.size());
  return status_;
}

template <class T>
typename ConvexHull3<T>::InsertResult ConvexHull3<T>::Insert(const Point& p) {
  if (!AllFinite(p)) throw std::invalid_argument("point is not finite");
  InsertResult result;
  if (status_ != HullStatus::kOk) return result;
  const std::int64_t source = next_source_++;
  const int nf = static_cast<int>(facets_.size());
  dist_.resize(nf);
  visible_.assign(nf, 0);
  int num_visible = 0;
  bool on = false;
  for (int f = 0; f < nf; ++f) {
    dist_[f] = SignedDistance(facets_[f], p);
    if (tol_ < dist_[f]) {
      visible_[f] = 1;
      ++num_visible;
    } else if (!(dist_[f] < -tol_)) {
      on = true;
    }
  }
  if (num_visible == 0) {
    result.outcome = on ? InsertOutcome::kOnBoundary : InsertOutcome::kInside;
    return result;
  }
  if constexpr (!NumberTraits<T>::kExact) {
    // Within kThinFacetFactor·τ of a vertex of a visible facet: a near-duplicate, on the boundary
    // for this tolerance (its cone would consist of slivers with unreliable normals).
    const double near = kThinFacetFactor * tol_;
    for (int f = 0; f < nf; ++f) {
      if (!visible_[f]) continue;
      for (int v : facets_[f].vertices) {
        if (SquaredNorm(points_[v] - p) <= near * near) {
          result.outcome = InsertOutcome::kOnBoundary;
          return result;
        }
      }
    }
  }
  // Grow the visible set until the cone of new facets is locally convex. A facet g across a
  // horizon edge (a, b) with p within τ of its plane (coplanar, so not visible) must join the
  // visible set when the new facet (a, b, p) would fold over it — g's apex above (a, b, p) by
  // more than τ, or (a, b, p) too thin to have a plane (p on the line ab). In exact arithmetic
  // neither happens; with rounding, skipping this turns the hull inside out.
  result.outcome = InsertOutcome::kNumericalFailure;
  for (int round = 0;; ++round) {
    if (round > nf) {
      ++numerical_failures_;
      return result;
    }
    // Horizon: edges of visible facets whose neighbour stays.
    horizon_.clear();
    for (int f = 0; f < nf; ++f) {
      if (!visible_[f]) continue;
      for (int e = 0; e < 3; ++e) {
        int g = facets_[f].neighbors[e];
        if (visible_[g]) continue;
        HorizonEdge h{facets_[f].vertices[e], facets_[f].vertices[(e + 1) % 3], g, -1};
        for (int k = 0; k < 3; ++k) {
          if (facets_[g].neighbors[k] == f && facets_[g].vertices[k] == h.b) h.outside_edge = k;
        }
        horizon_.push_back(h);
      }
    }
    // The horizon must be one simple cycle (the visible region a disc); else leave all unchanged.
    bool simple = !horizon_.empty();
    for (std::size_t k = 0; k < horizon_.size() && simple; ++k) {
      if (horizon_[k].outside_edge < 0 || horizon_at_[horizon_[k].a] != -1) simple = false;
      horizon_at_[horizon_[k].a] = static_cast<int>(k);
    }
    cycle_.clear();
    if (simple) {
      int k = 0;
      do {
        cycle_.push_back(k);
        int next = horizon_at_[horizon_[k].b];
        if (next < 0) {
          simple = false;
          break;
        }
        k = next;
      } while (k != 0 && cycle_.size() <= horizon_.size());
      if (cycle_.size() != horizon_.size()) simple = false;
    }
    for (const HorizonEdge& h : horizon_) horizon_at_[h.a] = -1;
    if (!simple) {
      ++numerical_failures_;
      return result;
    }
    // Planes of the cone of new facets (a, b, p), computed before anything is modified.
    new_facets_.resize(cycle_.size());
    bool grew = false;
    for (std::size_t k = 0; k < cycle_.size(); ++k) {
      const HorizonEdge& h = horizon_[cycle_[k]];
      Facet& f = new_facets_[k];
      const Facet& g = facets_[h.outside_facet];
      const Point& a = points_[h.a];
      const Point& c = points_[g.vertices[(h.outside_edge + 2) % 3]];
      const bool made = MakePlane(a, points_[h.b], p, &f.normal, &f.offset);
      // Also: the new facet must have the interior point strictly below it (a flipped facet
      // has it above).
      bool folds = !made || tol_ < SignedDistance(f, c) || !(SignedDistance(f, interior_) < -tol_);
      if (!folds && !(dist_[h.outside_facet] < -tol_)) {
        // p coplanar with g: the new facet continues g across ab only if c and p lie on opposite
        // sides of ab. W_x = |u|²(x−a) − ((x−a)·u) u is x−a made orthogonal to u = b − a.
        const Point u = points_[h.b] - a;
        const T uu = SquaredNorm(u);
        const Point wc = uu * (c - a) - Dot(c - a, u) * u;
        const Point wp = uu * (p - a) - Dot(p - a, u) * u;
        folds = T(0) < Dot(wc, wp);
        if constexpr (!NumberTraits<T>::kExact) {
          // The new facet continues g's plane: give it g's plane. A triangle's own plane through
          // points that are coplanar only within τ is tilted by ~τ/height, and such tilts add up
          // along a near-planar face until earlier points lie beyond it by many τ (regression:
          // fuzz/corpus/hv/regression_coplanar_tilt.bin). One plane per coplanar region keeps
          // every vertex of the region within τ of it.
          if (!folds) f.normal = g.normal, f.offset = g.offset;
        }
      }
      if (!folds) continue;
      if (dist_[h.outside_facet] < -tol_) {  // g is clearly not visible: no consistent repair
        if constexpr (!NumberTraits<T>::kExact) {
          // p within kThinFacetFactor·τ of the hull edge ab: on the boundary for this tolerance.
          const Point u = points_[h.b] - a;
          const double t = std::clamp(Dot(p - a, u) / SquaredNorm(u), 0.0, 1.0);
          if (std::sqrt(SquaredNorm(p - (a + t * u))) <= kThinFacetFactor * tol_) {
            result.outcome = InsertOutcome::kOnBoundary;
            return result;
          }
        }
        ++numerical_failures_;
        return result;
      }
      if (!visible_[h.outside_facet]) {
        visible_[h.outside_facet] = 1;
        ++num_visible;
      }
      grew = true;
    }
    // Convexity across the cone's own edges (b_k, p): the far vertex of each neighbour must be
    // below the plane. A reflex edge means the horizon vertex b_k should not be on the horizon:
    // one of the two facets beyond it must be visible too (the one p is closer to seeing).
    const int hn = static_cast<int>(cycle_.size());
    for (int k = 0; k < hn && !grew; ++k) {
      const int k1 = (k + 1) % hn;
      const HorizonEdge& h0 = horizon_[cycle_[k]];
      const HorizonEdge& h1 = horizon_[cycle_[k1]];
      if (!(tol_ < SignedDistance(new_facets_[k], points_[h1.b])) &&
          !(tol_ < SignedDistance(new_facets_[k1], points_[h0.a]))) {
        continue;
      }
      const int g = dist_[h0.outside_facet] < dist_[h1.outside_facet] ? h1.outside_facet
                                                                       : h0.outside_facet;
      if (dist_[g] < -tol_ || visible_[g]) {
        ++numerical_failures_;
        return result;
      }
      visible_[g] = 1;
      ++num_visible;
      grew = true;
    }
    if (!grew) break;
  }
  // Commit.
  AcceptPoint(p, source);
  const int pv = static_cast<int>(points_.size()) - 1;
  const int hn = static_cast<int>(cycle_.size());
  for (int f = 0; f < nf; ++f) {
    if (!visible_[f]) continue;
    for (int v : facets_[f].vertices) --incidence_[v];
  }
  for (int k = 0; k < hn; ++k) {
    const HorizonEdge& h = horizon_[cycle_[k]];
    Facet& f = new_facets_[k];
    f.id = next_id_++;
    f.vertices = {h.a, h.b, pv};
    f.neighbors = {h.outside_facet, nf + (k + 1) % hn, nf + (k + hn - 1) % hn};
    f.final = false;
    facets_[h.outside_facet].neighbors[h.outside_edge] = nf + k;
    ++incidence_[h.a];
    ++incidence_[h.b];
    ++incidence_[pv];
    facets_.push_back(f);
  }
  visible_.resize(facets_.size(), 0);
  Compact();
  UpdateTolerance();
  result.outcome = InsertOutcome::kAdded;
  result.vertex = pv;
  result.facets_removed = num_visible;
  result.facets_added = hn;
  return result;
}

template <class T>
PointLocation ConvexHull3<T>::Locate(const Point& p) const {
  if (!AllFinite(p)) throw std::invalid_argument("point is not finite");
  if (status_ != HullStatus::kOk) return PointLocation::kOutside;
  bool on = false;
  for (const Facet& f : facets_) {
    const T s = SignedDistance(f, p);
    if (tol_ < s) return PointLocation::kOutside;
    if (!(s < -tol_)) on = true;
  }
  return on ? PointLocation::kOnBoundary : PointLocation::kInside;
}

template <class T>
void ConvexHull3<T>::Compact() {
  remap_.assign(facets_.size(), -1);
  int live = 0;
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    if (!visible_[f]) remap_[f] = live++;
  }
  int w = 0;
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    if (visible_[f]) continue;
    if (w != static_cast<int>(f)) facets_[w] = facets_[f];
    for (int& n : facets_[w].neighbors) n = remap_[n];
    ++w;
  }
  facets_.resize(w);
}

template <class T>
int ConvexHull3<T>::FindFacet(std::uint64_t id) const {
  auto it = std::lower_bound(facets_.begin(), facets_.end(), id,
                             [](const Facet& f, std::uint64_t v) { return f.id < v; });
  if (it == facets_.end() || it->id != id) return -1;
  return static_cast<int>(it - facets_.begin());
}

template <class T>
bool ConvexHull3<T>::SetFinal(std::uint64_t id, bool final) {
  int f = FindFacet(id);
  if (f < 0) return false;
  facets_[f].final = final;
  return true;
}

template <class T>
bool ConvexHull3<T>::AllFinal() const {
  return std::all_of(facets_.begin(), facets_.end(), [](const Facet& f) { return f.final; });
}

template <class T>
std::vector<int> ConvexHull3<T>::Vertices() const {
  std::vector<int> out;
  for (std::size_t v = 0; v < points_.size(); ++v) {
    if (incidence_[v] > 0) out.push_back(static_cast<int>(v));
  }
  return out;
}

template <class T>
T ConvexHull3<T>::Volume() const {
  T six_volume(0);
  if (facets_.empty()) return six_volume;
  const Point& o = points_[facets_[0].vertices[0]];
  for (const Facet& f : facets_) {
    six_volume = six_volume + Dot(points_[f.vertices[0]] - o,
                                  Cross(points_[f.vertices[1]] - o, points_[f.vertices[2]] - o));
  }
  return six_volume / T(6);
}

template <class T>
std::vector<int> ConvexHull3<T>::GroupFacets(int* num_groups) const {
  // Grow each group from its lowest-id unassigned triangle through neighbours whose vertices lie
  // within τ of the seed plane (|n̂ᵀv − b| ≤ τ; exactly 0 for exact T). Testing against the seed,
  // not the last neighbour, keeps slightly bent chains of triangles from merging.
  std::vector<int> group(facets_.size(), -1);
  std::vector<int> stack;
  int g = 0;
  for (std::size_t s = 0; s < facets_.size(); ++s) {
    if (group[s] >= 0) continue;
    group[s] = g;
    stack.assign(1, static_cast<int>(s));
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      for (int n : facets_[f].neighbors) {
        if (group[n] >= 0) continue;
        bool coplanar = true;
        for (int v : facets_[n].vertices) {
          if (tol_ < Abs(SignedDistance(facets_[s], points_[v]))) coplanar = false;
        }
        if (coplanar) {
          group[n] = g;
          stack.push_back(n);
        }
      }
    }
    ++g;
  }
  *num_groups = g;
  return group;
}

template <class T>
std::vector<int> ConvexHull3<T>::ExtremeVertices() const {
  int num_groups = 0;
  std::vector<int> group = GroupFacets(&num_groups);
  std::vector<std::vector<int>> groups_at(points_.size());
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    for (int v : facets_[f].vertices) {
      auto& s = groups_at[v];
      if (std::find(s.begin(), s.end(), group[f]) == s.end()) s.push_back(group[f]);
    }
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < points_.size(); ++v) {
    if (groups_at[v].size() >= 3) out.push_back(static_cast<int>(v));
  }
  return out;
}

template <class T>
std::vector<typename ConvexHull3<T>::MergedFacet> ConvexHull3<T>::MergedFacets() const {
  std::vector<MergedFacet> out;
  if (status_ != HullStatus::kOk) return out;
  int num_groups = 0;
  std::vector<int> group = GroupFacets(&num_groups);
  std::vector<std::vector<int>> groups_at(points_.size());
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    for (int v : facets_[f].vertices) {
      auto& s = groups_at[v];
      if (std::find(s.begin(), s.end(), group[f]) == s.end()) s.push_back(group[f]);
    }
  }
  out.resize(num_groups);
  std::vector<int> first(num_groups, -1);
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    MergedFacet& m = out[group[f]];
    if (first[group[f]] < 0) {
      first[group[f]] = static_cast<int>(f);
      m.normal = facets_[f].normal;
      m.offset = facets_[f].offset;
    }
    m.triangle_ids.push_back(facets_[f].id);
  }
  // Boundary of each group: its triangles' edges whose neighbour is in another group, chained.
  std::unordered_map<int, int> next;
  for (int g = 0; g < num_groups; ++g) {
    next.clear();
    int start = -1;
    for (std::size_t f = 0; f < facets_.size(); ++f) {
      if (group[f] != g) continue;
      for (int e = 0; e < 3; ++e) {
        if (group[facets_[f].neighbors[e]] == g) continue;
        int a = facets_[f].vertices[e], b = facets_[f].vertices[(e + 1) % 3];
        next[a] = b;
        if (start < 0) start = a;
      }
    }
    std::vector<int>& poly = out[g].vertices;
    int v = start;
    for (std::size_t guard = 0; guard <= next.size(); ++guard) {
      if (groups_at[v].size() >= 3) poly.push_back(v);  // drop vertices inside an edge
      auto it = next.find(v);
      if (it == next.end()) break;
      v = it->second;
      if (v == start) break;
    }
  }
  return out;
}

template <class T>
Polytope3<T> ConvexHull3<T>::ToPolytope() const {
  Polytope3<T> out;
  if (status_ != HullStatus::kOk) return out;
  std::vector<MergedFacet> merged = MergedFacets();
  std::vector<int> extreme = ExtremeVertices();
  std::vector<int> index(points_.size(), -1);
  for (int v : extreme) {
    index[v] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(points_[v]);
  }
  for (const MergedFacet& m : merged) {
    std::vector<int> face;
    for (int v : m.vertices) face.push_back(index[v]);
    out.faces.push_back(std::move(face));
    Halfspace3<T> h;
    h.normal = m.normal;
    h.offset = m.offset;
    h.id = m.triangle_ids.front();
    h.origin = HalfspaceOrigin::kHull;
    out.halfspaces.push_back(h);
  }
  return out;
}

extern template class ConvexHull3<double>;

}  // namespace polystance::geometry
