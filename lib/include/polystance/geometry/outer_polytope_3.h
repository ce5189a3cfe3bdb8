#pragma once
/// \file A bounded convex polytope refined by halfspace cuts (spec GEO-009 … GEO-011): the outer
/// approximation O = box ∩ {nᵀx ≤ b} of the recursive projection.
///
/// Held as vertices, each with the sorted ids of the facets through it, and the facet halfspaces.
/// A cut nᵀx ≤ b removes the vertices beyond it and creates one vertex on each edge joining a kept
/// vertex to a removed one. In 3D two vertices are joined by an edge iff they share ≥ 2 facets
/// (two facets of a convex polytope meet in a face: an edge or a vertex), so edges need not be
/// stored. Tolerance for double: τ = relative_tolerance · L, L the diagonal of the initial box;
/// a vertex with |s| ≤ τ is on the cut plane (kept, and the new facet goes through it).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "polystance/geometry/number_traits.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/geometry/vec3.h"

namespace polystance::geometry {

enum class CutStatus {
  kCut,             ///< some vertex was beyond by > τ: the polytope shrank, the halfspace is a facet
  kRedundant,       ///< no vertex beyond by > τ: nothing changed, the halfspace was not added
  kEmpty,           ///< no vertex strictly inside (< −τ): the rest is empty or flat; now empty
  kNumericalFailure,  ///< double only: the cut nearly coincides with a facet over a region; the
                      ///< polytope is unchanged (still an outer bound), the halfspace not added
  kInvalidOptions,  ///< OuterOptions::Validate failed; nothing is done
};

std::string ToString(CutStatus status);

struct OuterOptions {
  /// τ = relative_tolerance · L (double only); L = length_scale if > 0, else the diagonal of the
  /// initial box.
  double relative_tolerance = 1e-10;
  /// A fixed length scale for τ, for a box much larger than the polytope it will hold; 0 = box.
  double length_scale = 0.0;
  bool Validate(std::string* why) const;
};

struct CutResult {
  CutStatus status = CutStatus::kInvalidOptions;
  std::uint64_t id = 0;  ///< id of the new halfspace (kCut only)
  int vertices_removed = 0;
  int vertices_added = 0;
};

template <class T>
class OuterPolytope3 {
 public:
  using Point = Vec3T<T>;

  /// The box [box_min, box_max]; its six halfspaces have ids 0..5, origin kBox and box_face
  /// 0..5 (−x, +x, −y, +y, −z, +z). Throws std::invalid_argument naming `box_min`/`box_max` if
  /// not finite or if box_min ≥ box_max in some coordinate.
  OuterPolytope3(const Point& box_min, const Point& box_max, const OuterOptions& options = {});

  /// Intersects with nᵀx ≤ offset (double: normalized first). Throws std::invalid_argument naming
  /// `normal` (zero or non-finite) or `offset` (non-finite).
  CutResult Cut(const Point& normal, const T& offset, std::int64_t tag = 0);

  bool empty() const { return vertices_.empty(); }
  const T& tolerance() const { return tol_; }
  const std::vector<Point>& vertices() const { return vertices_; }
  /// incidences()[v]: ascending ids of the facets through vertex v.
  const std::vector<std::vector<std::uint64_t>>& incidences() const { return incidence_; }
  /// Current facets (≥ 3 vertices on them), in id order. A halfspace made redundant by later cuts
  /// is dropped.
  const std::vector<Halfspace3<T>>& halfspaces() const { return halfspaces_; }
  /// Index in halfspaces() of the facet with this id, or −1.
  int FindHalfspace(std::uint64_t id) const;
  /// Whether some facet still comes from the initial box.
  bool HasBoxFacet() const;

  /// max over vertices of nᵀv − offset (the support gap of a plane); −∞ is not representable, so
  /// an empty polytope gives 0 with *argmax = −1.
  T MaxSlack(const Point& normal, const T& offset, int* argmax = nullptr) const;

  /// PolytopeVolume(ToPolytope()), without building the polytope.
  T Volume() const;
  /// Faces ordered counter-clockwise from outside, one per facet, aligned with halfspaces().
  Polytope3<T> ToPolytope() const;
  /// Back to the box [box_min, box_max] with the same options, as a new object would be (ids from
  /// 0 again), but keeping the storage of earlier cuts: rebuilding by cuts then allocates little.
  /// Throws as the constructor.
  void Reset(const Point& box_min, const Point& box_max);

 private:
  static std::uint64_t MaskOf(std::uint64_t id) { return std::uint64_t{1} << (id & 63u); }
  static std::uint64_t MaskOf(const std::vector<std::uint64_t>& inc) {
    std::uint64_t m = 0;
    for (std::uint64_t f : inc) m |= MaskOf(f);
    return m;
  }
  static int SharedCount(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b);

  OuterOptions options_;
  bool valid_options_ = true;
  T tol_{0};
  std::vector<Point> vertices_;
  std::vector<std::vector<std::uint64_t>> incidence_;
  std::vector<std::uint64_t> mask_;  // per vertex, bit (id mod 64) of each facet through it
  std::vector<Halfspace3<T>> halfspaces_;
  std::vector<int> index_of_id_;  // id → index in halfspaces_ or −1: FindHalfspace in O(1)
  std::uint64_t next_id_ = 0;
  void IndexHalfspaces();
  // Calls visit(face) for each facet in halfspaces() order, its vertex indices chained and
  // oriented as in ToPolytope (the vector is reused between calls).
  template <class Visit>
  void ForEachFace(Visit&& visit) const;
  // Workspace reused across cuts.
  std::vector<T> slack_;
  std::vector<signed char> side_;  // per vertex: sign of its slack beyond τ (−1 inside, 0 on, 1 out)
  // Exact types (GEO-022): the vertices' double images, whether they are usable by the filter
  // (every coordinate 0 exactly or of magnitude in [1e−150, 1e150]), and which slacks are formed.
  std::vector<std::array<double, 3>> approx_;
  std::vector<char> approx_ok_, known_;
  // |x − x̃| ≤ 2⁻⁵²|x̃| with x̃ the double image (mpq_get_d truncates), x̃ = 0 only for x = 0, and
  // no under- or overflow in the filter's products.
  static bool Filterable(const T& x, double image) {
    const double a = std::abs(image);
    if (a == 0.0) return x == T(0);
    return a >= 1e-150 && a <= 1e150;
  }
  void PushApprox(const Point& p) {
    std::array<double, 3> a{};
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      a[static_cast<std::size_t>(k)] = NumberTraits<T>::ToDouble(p[k]);
      ok = ok && Filterable(p[k], a[static_cast<std::size_t>(k)]);
    }
    approx_.push_back(a);
    approx_ok_.push_back(ok ? 1 : 0);
  }
  // sign(nᵀv − b) from the double images (plane = ñ, b̃): with every input within 2⁻⁵² relative
  // of its image, each product ñ_i ṽ_i is within (2·2⁻⁵² + 2⁻¹⁰⁴)|ñ_i ṽ_i| of n_i v_i, b̃ within
  // 2⁻⁵²|b̃| of b, and the double evaluation of the 4-term sum adds ≤ γ₄(Σ|ñ_i ṽ_i| + |b̃|),
  // γ₄ < 4.5·2⁻⁵³: the total is below 1e−15·(Σ|ñ_i ṽ_i| + |b̃|) (the magnitudes computed within
  // 1 + 1e−15). Returns 2 when the estimate is within twice that bound.
  static int FilteredSign(const std::array<double, 4>& plane, const std::array<double, 3>& v) {
    double s = -plane[3], magnitude = std::abs(plane[3]);
    for (std::size_t k = 0; k < 3; ++k) {
      const double t = plane[k] * v[k];
      s += t;
      magnitude += std::abs(t);
    }
    const double bound = 2e-15 * magnitude + 1e-290;
    if (s > bound) return 1;
    if (s < -bound) return -1;
    return 2;
  }
  std::vector<Point> new_vertices_;
  std::vector<std::vector<std::uint64_t>> new_incidence_;
  std::vector<int> count_;
  std::vector<std::size_t> beyond_;          // removed vertices of the current cut
  std::vector<int> vertex_count_;            // id → number of vertices on that facet
  std::vector<std::uint64_t> touched_, dropped_;
  std::vector<std::uint32_t> stamp_;  // id → stamp_now_ when a facet of a removed vertex
  std::uint32_t stamp_now_ = 0;
  // Incidence lists no vertex uses now, kept for their storage (Reset and shrinking cuts give them
  // back, growing cuts take them).
  std::vector<std::vector<std::uint64_t>> spare_;
  std::vector<std::uint64_t> TakeSpare() {
    if (spare_.empty()) return {};
    std::vector<std::uint64_t> list = std::move(spare_.back());
    spare_.pop_back();
    list.clear();
    return list;
  }
};

// ------------------------------------------------------------------------------------------------
// Implementation.

template <class T>
OuterPolytope3<T>::OuterPolytope3(const Point& box_min, const Point& box_max,
                                  const OuterOptions& options)
    : options_(options) {
  if (!AllFinite(box_min)) throw std::invalid_argument("box_min is not finite");
  if (!AllFinite(box_max)) throw std::invalid_argument("box_max is not finite");
  for (int k = 0; k < 3; ++k) {
    if (!(box_min[k] < box_max[k])) {
      throw std::invalid_argument("box_min must be < box_max in every coordinate");
    }
  }
  std::string why;
  valid_options_ = options_.Validate(&why);
  if constexpr (NumberTraits<T>::kExact) {
    tol_ = T(0);
  } else {
    const double length = options_.length_scale > 0.0 ? options_.length_scale
                                                       : std::sqrt(SquaredNorm(box_max - box_min));
    tol_ = NumberTraits<T>::Tolerance(options_.relative_tolerance, length);
  }
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const bool upper = face % 2 == 1;
    Halfspace3<T> h;
    h.normal[axis] = upper ? T(1) : T(-1);
    h.offset = upper ? box_max[axis] : T(-box_min[axis]);
    h.id = next_id_++;
    h.origin = HalfspaceOrigin::kBox;
    h.box_face = face;
    h.tag = face;
    halfspaces_.push_back(h);
  }
  IndexHalfspaces();
  for (int k = 0; k < 8; ++k) {
    Point v;
    std::vector<std::uint64_t> inc;
    for (int axis = 0; axis < 3; ++axis) {
      const bool upper = (k >> axis) & 1;
      v[axis] = upper ? box_max[axis] : box_min[axis];
      inc.push_back(static_cast<std::uint64_t>(2 * axis + (upper ? 1 : 0)));
    }
    vertices_.push_back(v);
    if constexpr (NumberTraits<T>::kExact) PushApprox(v);
    incidence_.push_back(inc);  // ascending: axis-major ids
  }
  vertex_count_.assign(6, 4);
  for (const auto& inc : incidence_) mask_.push_back(MaskOf(inc));
}

template <class T>
int OuterPolytope3<T>::SharedCount(const std::vector<std::uint64_t>& a,
                                   const std::vector<std::uint64_t>& b) {
  int n = 0;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] < b[j]) {
      ++i;
    } else if (b[j] < a[i]) {
      ++j;
    } else {
      ++n, ++i, ++j;
    }
  }
  return n;
}

template <class T>
CutResult OuterPolytope3<T>::Cut(const Point& normal_in, const T& offset_in, std::int64_t tag) {
  if (!AllFinite(normal_in)) throw std::invalid_argument("normal is not finite");
  if constexpr (!NumberTraits<T>::kExact) {
    if (!IsFinite(offset_in)) throw std::invalid_argument("offset is not finite");
  }
  if (normal_in == Point()) throw std::invalid_argument("normal is zero");
  CutResult result;
  if (!valid_options_) return result;
  Point normal = normal_in;
  T offset = offset_in;
  if constexpr (!NumberTraits<T>::kExact) {
    const double len = std::sqrt(SquaredNorm(normal));
    normal = normal / len;
    offset = offset / len;
  }
  result.status = CutStatus::kEmpty;
  if (vertices_.empty()) return result;
  const std::size_t nv = vertices_.size();
  slack_.resize(nv);
  // s_v = nᵀv − b. A double has them all; an exact type takes the sign from a double filter
  // (GEO-022) and forms the exact s_v only where the filter cannot tell or a new vertex needs it.
  side_.resize(nv);
  [[maybe_unused]] std::array<double, 4> plane{};
  [[maybe_unused]] bool filter = false;
  if constexpr (NumberTraits<T>::kExact) {
    known_.assign(nv, 0);
    filter = true;
    for (int k = 0; k < 3; ++k) {
      plane[static_cast<std::size_t>(k)] = NumberTraits<T>::ToDouble(normal[k]);
      filter = filter && Filterable(normal[k], plane[static_cast<std::size_t>(k)]);
    }
    plane[3] = NumberTraits<T>::ToDouble(offset);
    filter = filter && Filterable(offset, plane[3]);
  } else {
    for (std::size_t v = 0; v < nv; ++v) slack_[v] = Dot(normal, vertices_[v]) - offset;
  }
  auto slack = [&](std::size_t v) -> const T& {
    if constexpr (NumberTraits<T>::kExact) {
      if (!known_[v]) {
        slack_[v] = Dot(normal, vertices_[v]) - offset;
        known_[v] = 1;
      }
    }
    return slack_[v];
  };
  if constexpr (NumberTraits<T>::kExact) {
    for (std::size_t v = 0; v < nv; ++v) {
      int sign = filter && approx_ok_[v] ? FilteredSign(plane, approx_[v]) : 2;
      if (sign == 2) {
        const T& sv = slack(v);
        sign = T(0) < sv ? 1 : (sv < T(0) ? -1 : 0);
      }
      side_[v] = static_cast<signed char>(sign);
    }
  }
  // Classify with τ; but if ≥ 3 vertices of one facet F come out "on" the plane, the plane would
  // share a 2D region with F and the rule "adjacent iff ≥ 2 common facets" would break. Such a
  // plane is within τ of F's plane over F yet cuts elsewhere (it is slightly tilted), so decide
  // this cut with exact signs (τ = 0) instead; if even then ≥ 3 vertices of a facet are exactly on
  // it, the plane is F's to rounding and the cut is redundant.
  T tol = tol_;
  int n_out = 0, n_in = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    n_out = n_in = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      if constexpr (!NumberTraits<T>::kExact)
        side_[v] = static_cast<signed char>(tol < slack_[v] ? 1 : (slack_[v] < -tol ? -1 : 0));
      n_out += side_[v] > 0 ? 1 : 0;
      n_in += side_[v] < 0 ? 1 : 0;
    }
    if (n_out == 0) {
      result.status = CutStatus::kRedundant;
      return result;
    }
    if (n_in == 0) {
      vertices_.clear();
      approx_.clear();
      approx_ok_.clear();
      incidence_.clear();
      mask_.clear();
      halfspaces_.clear();
      IndexHalfspaces();
      return result;
    }
    count_.assign(halfspaces_.size(), 0);
    bool coplanar_face = false;
    for (std::size_t v = 0; v < nv && !coplanar_face; ++v) {
      if (side_[v] != 0) continue;
      for (std::uint64_t f : incidence_[v]) coplanar_face |= ++count_[FindHalfspace(f)] >= 3;
    }
    if (!coplanar_face) break;
    if (attempt == 1 || tol == T(0)) {
      result.status = CutStatus::kRedundant;
      return result;
    }
    tol = T(0);
  }
  const std::uint64_t id = next_id_++;
  // The removed vertices, listed once, and their facets marked (stamp_[f] == stamp_now_). A kept
  // vertex joined to a removed one by an edge shares ≥ 2 of its facets, so a kept vertex on fewer
  // than 2 marked facets is skipped at once; of the others, a pair whose facet filters (mask_) do
  // not meet shares no facet, and only the survivors merge their incidence lists.
  beyond_.clear();
  for (std::size_t v = 0; v < nv; ++v)
    if (side_[v] > 0) beyond_.push_back(v);
  if (++stamp_now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    stamp_now_ = 1;
  }
  if (stamp_.size() < next_id_) stamp_.resize(next_id_, 0u);
  for (std::size_t w : beyond_)
    for (std::uint64_t f : incidence_[w]) stamp_[f] = stamp_now_;
  // New vertices, one on each edge from a kept vertex u (strictly inside) to a removed one w.
  // Keep the incidence vectors' storage across cuts: only grow the pool.
  new_vertices_.clear();
  std::size_t added = 0;
  for (std::size_t u = 0; u < nv; ++u) {
    if (!(side_[u] < 0)) continue;
    int marked = 0;
    for (std::uint64_t f : incidence_[u]) marked += stamp_[f] == stamp_now_ ? 1 : 0;
    if (marked < 2) continue;
    const std::uint64_t mu = mask_[u];
    for (std::size_t w : beyond_) {
      if ((mu & mask_[w]) == 0) continue;
      if (SharedCount(incidence_[u], incidence_[w]) < 2) continue;
      // x = u + t (w − u) with t = s_u / (s_u − s_w) ∈ (0, 1): the point of the edge on the plane.
      const T t = slack(u) / (slack(u) - slack(w));
      new_vertices_.push_back(vertices_[u] + t * (vertices_[w] - vertices_[u]));
      if (added == new_incidence_.size()) new_incidence_.push_back(TakeSpare());
      std::vector<std::uint64_t>& inc = new_incidence_[added++];
      inc.clear();
      std::set_intersection(incidence_[u].begin(), incidence_[u].end(), incidence_[w].begin(),
                            incidence_[w].end(), std::back_inserter(inc));
      inc.push_back(id);
    }
  }
  // Two distinct planes meet a convex face in at most 2 points, so no old facet may carry ≥ 3
  // vertices of the new face (the kept vertices on the plane and the new ones). With rounding it
  // can (the cut nearly coincides with a facet over a region): the adjacency rule would break, so
  // refuse the cut and keep the (still outer) polytope.
  count_.assign(halfspaces_.size(), 0);
  auto crowded = [&](const std::vector<std::uint64_t>& inc, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      if (++count_[FindHalfspace(inc[k])] >= 3) return true;
    return false;
  };
  bool refused = false;
  for (std::size_t v = 0; v < nv && !refused; ++v)
    if (side_[v] == 0) refused = crowded(incidence_[v], incidence_[v].size());
  for (std::size_t k = 0; k < added && !refused; ++k) refused = crowded(new_incidence_[k], new_incidence_[k].size() - 1);
  if (refused) {
    result.status = CutStatus::kNumericalFailure;
    return result;
  }
  result.vertices_removed = n_out;
  result.vertices_added = static_cast<int>(added);
  Halfspace3<T> h;
  h.normal = normal;
  h.offset = offset;
  h.id = id;
  h.origin = HalfspaceOrigin::kCut;
  h.tag = tag;
  halfspaces_.push_back(h);
  index_of_id_.resize(next_id_, -1);
  index_of_id_[id] = static_cast<int>(halfspaces_.size()) - 1;
  vertex_count_.resize(next_id_, 0);
  // Compact the kept vertices in place (their order is kept), then append the new ones. Only the
  // facets of removed vertices lose vertices: they are the candidates for dropping below.
  touched_.clear();
  for (std::size_t w : beyond_)
    for (std::uint64_t f : incidence_[w]) {
      --vertex_count_[f];
      touched_.push_back(f);
    }
  touched_.push_back(id);
  std::size_t kept = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (side_[v] > 0) continue;
    if (kept != v) {
      vertices_[kept] = vertices_[v];
      if constexpr (NumberTraits<T>::kExact) {
        approx_[kept] = approx_[v];
        approx_ok_[kept] = approx_ok_[v];
      }
      incidence_[kept].swap(incidence_[v]);
      mask_[kept] = mask_[v];
    }
    if (side_[v] == 0) {  // on the plane
      incidence_[kept].push_back(id);
      mask_[kept] |= MaskOf(id);
      ++vertex_count_[id];
    }
    ++kept;
  }
  vertices_.resize(kept);
  mask_.resize(kept);
  if constexpr (NumberTraits<T>::kExact) {
    approx_.resize(kept);
    approx_ok_.resize(kept);
  }
  while (incidence_.size() < kept + added) incidence_.push_back(TakeSpare());
  for (std::size_t k = 0; k < added; ++k) {
    vertices_.push_back(new_vertices_[k]);
    if constexpr (NumberTraits<T>::kExact) PushApprox(new_vertices_[k]);
    incidence_[kept + k].swap(new_incidence_[k]);
    mask_.push_back(MaskOf(incidence_[kept + k]));
    for (std::uint64_t f : incidence_[kept + k]) ++vertex_count_[f];
  }
  while (incidence_.size() > kept + added) {
    spare_.push_back(std::move(incidence_.back()));
    incidence_.pop_back();
  }
  // Drop the halfspaces that no longer carry a 2D face (fewer than 3 vertices): every facet had
  // ≥ 3 before the cut, so only a facet of a removed vertex, or the new one, can fall below.
  dropped_.clear();
  for (std::uint64_t f : touched_)
    if (vertex_count_[f] < 3) dropped_.push_back(f);
  if (!dropped_.empty()) {
    std::sort(dropped_.begin(), dropped_.end());
    dropped_.erase(std::unique(dropped_.begin(), dropped_.end()), dropped_.end());
    std::size_t w = 0;
    for (std::size_t k = 0; k < halfspaces_.size(); ++k) {
      if (!std::binary_search(dropped_.begin(), dropped_.end(), halfspaces_[k].id)) halfspaces_[w++] = halfspaces_[k];
    }
    halfspaces_.resize(w);
    IndexHalfspaces();
    for (std::size_t v = 0; v < incidence_.size(); ++v) {
      auto& inc = incidence_[v];
      inc.erase(std::remove_if(inc.begin(), inc.end(),
                               [&](std::uint64_t f) {
                                 return std::binary_search(dropped_.begin(), dropped_.end(), f);
                               }),
                inc.end());
      mask_[v] = MaskOf(inc);
    }
  }
  result.status = CutStatus::kCut;
  result.id = id;
  return result;
}

template <class T>
int OuterPolytope3<T>::FindHalfspace(std::uint64_t id) const {
  return id < index_of_id_.size() ? index_of_id_[id] : -1;
}

template <class T>
void OuterPolytope3<T>::IndexHalfspaces() {
  index_of_id_.assign(next_id_, -1);
  for (std::size_t k = 0; k < halfspaces_.size(); ++k) index_of_id_[halfspaces_[k].id] = static_cast<int>(k);
}

template <class T>
bool OuterPolytope3<T>::HasBoxFacet() const {
  return std::any_of(halfspaces_.begin(), halfspaces_.end(),
                     [](const Halfspace3<T>& h) { return h.origin == HalfspaceOrigin::kBox; });
}

template <class T>
T OuterPolytope3<T>::MaxSlack(const Point& normal, const T& offset, int* argmax) const {
  T best(0);
  int arg = -1;
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    T s = Dot(normal, vertices_[v]) - offset;
    if (arg < 0 || best < s) best = s, arg = static_cast<int>(v);
  }
  if (argmax) *argmax = arg;
  return best;
}

template <class T>
template <class Visit>
void OuterPolytope3<T>::ForEachFace(Visit&& visit) const {
  // The vertices of each facet, ascending, in one pass over the incidences (one flat array: the
  // facets' lists are its consecutive ranges).
  const std::size_t nf = halfspaces_.size();
  std::vector<int> start(nf + 1, 0), on_all;
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    for (std::uint64_t f : incidence_[v]) {
      const int k = FindHalfspace(f);
      if (k >= 0) ++start[k + 1];
    }
  for (std::size_t k = 0; k < nf; ++k) start[k + 1] += start[k];
  on_all.resize(start[nf]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    for (std::uint64_t f : incidence_[v]) {
      const int k = FindHalfspace(f);
      if (k >= 0) on_all[fill[k]++] = static_cast<int>(v);
    }
  std::vector<char> used;
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed;
  std::vector<std::pair<std::size_t, std::size_t>> adjacent;
  std::vector<int> face;
  for (std::size_t hk = 0; hk < nf; ++hk) {
    const Halfspace3<T>& h = halfspaces_[hk];
    const int* on = on_all.data() + start[hk];
    const std::size_t n_on = static_cast<std::size_t>(start[hk + 1] - start[hk]);
    // Chain the face's vertices: consecutive ones share this facet and one more (an edge); the
    // walk takes the first unused neighbour. A large face finds the neighbours of each position
    // (ascending) from the pairs (other facet, position) sorted by facet, not by O(k²) merges.
    const bool large = n_on > 16;
    keyed.clear();
    for (std::size_t k = 0; large && k < n_on; ++k)
      for (std::uint64_t f : incidence_[on[k]])
        if (f != h.id) keyed.push_back({f, k});
    std::sort(keyed.begin(), keyed.end());
    adjacent.clear();
    for (std::size_t a = 0; a < keyed.size();) {
      std::size_t b = a;
      while (b < keyed.size() && keyed[b].first == keyed[a].first) ++b;
      for (std::size_t i = a; i < b; ++i)
        for (std::size_t j = a; j < b; ++j)
          if (i != j) adjacent.push_back({keyed[i].second, keyed[j].second});
      a = b;
    }
    std::sort(adjacent.begin(), adjacent.end());
    face.clear();
    used.assign(n_on, 0);
    std::size_t cur = 0;
    if (n_on > 0) {
      used[0] = 1;
      face.push_back(on[0]);
    }
    for (std::size_t step = 1; step < n_on; ++step) {
      std::size_t next = n_on;
      if (large) {
        auto it = std::lower_bound(adjacent.begin(), adjacent.end(), std::pair<std::size_t, std::size_t>{cur, 0});
        for (; it != adjacent.end() && it->first == cur; ++it) {
          if (!used[it->second]) {
            next = it->second;
            break;
          }
        }
      } else {
        for (std::size_t k = 0; k < n_on; ++k) {
          if (!used[k] && SharedCount(incidence_[on[cur]], incidence_[on[k]]) >= 2) {
            next = k;
            break;
          }
        }
      }
      if (next == n_on) break;
      used[next] = 1;
      face.push_back(on[next]);
      cur = next;
    }
    // Orientation: the area vector Σ (v_k − v_0) × (v_{k+1} − v_0) must point along the outward normal.
    Point newell;
    if (!face.empty()) {
      const Point& o = vertices_[face[0]];
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        newell = newell + Cross(vertices_[face[k]] - o, vertices_[face[k + 1]] - o);
      }
    }
    if (Dot(newell, h.normal) < T(0)) std::reverse(face.begin(), face.end());
    visit(face);
  }
}

template <class T>
Polytope3<T> OuterPolytope3<T>::ToPolytope() const {
  Polytope3<T> out;
  out.vertices = vertices_;
  out.halfspaces = halfspaces_;
  out.faces.reserve(halfspaces_.size());
  ForEachFace([&](const std::vector<int>& face) { out.faces.emplace_back(face.begin(), face.end()); });
  return out;
}

template <class T>
T OuterPolytope3<T>::Volume() const {
  // PolytopeVolume(ToPolytope()) without building the copy: the same fans from vertex 0.
  T six_volume(0);
  if (vertices_.empty()) return six_volume;
  const Point& o = vertices_[0];
  ForEachFace([&](const std::vector<int>& face) {
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      six_volume = six_volume + Dot(vertices_[face[0]] - o, Cross(vertices_[face[k]] - o, vertices_[face[k + 1]] - o));
  });
  return six_volume / T(6);
}

template <class T>
void OuterPolytope3<T>::Reset(const Point& box_min, const Point& box_max) {
  const OuterPolytope3 fresh(box_min, box_max, options_);
  // assign, not swap: the storage of this object's vectors is what is kept.
  vertices_.assign(fresh.vertices_.begin(), fresh.vertices_.end());
  approx_.assign(fresh.approx_.begin(), fresh.approx_.end());
  approx_ok_.assign(fresh.approx_ok_.begin(), fresh.approx_ok_.end());
  mask_.assign(fresh.mask_.begin(), fresh.mask_.end());
  halfspaces_.assign(fresh.halfspaces_.begin(), fresh.halfspaces_.end());
  index_of_id_.assign(fresh.index_of_id_.begin(), fresh.index_of_id_.end());
  vertex_count_.assign(fresh.vertex_count_.begin(), fresh.vertex_count_.end());
  next_id_ = fresh.next_id_;
  tol_ = fresh.tol_;
  valid_options_ = fresh.valid_options_;
  const std::size_t corners = fresh.incidence_.size();
  while (incidence_.size() > corners) {
    spare_.push_back(std::move(incidence_.back()));
    incidence_.pop_back();
  }
  incidence_.resize(corners);
  for (std::size_t v = 0; v < corners; ++v) incidence_[v].assign(fresh.incidence_[v].begin(), fresh.incidence_[v].end());
}

extern template class OuterPolytope3<double>;

}  // namespace polystance::geometry
