#pragma once
/// \file Recursive projection in 3D (DESIGN.md §3; Bretl & Lall 2008; Audren & Kheddar 2018):
/// rebuilds a convex set S ⊂ R³ — here the robust CoM polyhedron P intersected with the CoM box —
/// from a support oracle d ↦ (argmax_{x∈S} dᵀx, max dᵀx), keeping an inner approximation
/// I = conv(support points) and an outer one O = box ∩ {dᵀx ≤ h(d)} (spec/stability.md PRJ-*).
///
/// Written once over a number type T (double now; an exact rational type with an exact oracle
/// gives the exact path) and an oracle type:
///   SupportAnswer<T> oracle(const geometry::Vec3T<T>& direction)
/// The direction is a unit vector for double. Deterministic: the same oracle answers give the same
/// result, in the same order.

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <string>
#include <vector>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/geometry/support_gap.h"

namespace polystance {

/// What a support query says about S (PRJ-001).
enum class SupportStatus {
  kOptimal,   ///< point ∈ S with directionᵀpoint = value = max over S
  kEmpty,     ///< S is empty (the LP is infeasible)
  kFailure,   ///< the query failed numerically; nothing is known
};

template <class T>
struct SupportAnswer {
  SupportStatus status = SupportStatus::kFailure;
  geometry::Vec3T<T> point;
  T value{0};
};

enum class ProjectionStatus {
  kOk,                ///< vol(O) − vol(I) ≤ ε, or every inner facet is final (I = O up to τ)
  kIterationLimit,    ///< stopped at max_iterations; I ⊆ S ⊆ O still hold, the gap is reported
  kEmpty,             ///< S is empty: no robust CoM inside the box
  kDegenerate,        ///< S has no interior (dimension < 3); its support points are reported
  kNumericalFailure,  ///< a support query failed at the start, or the approximations broke down
  kInvalidOptions,    ///< ProjectionOptions::Validate failed; nothing was run
  kNotRun,
};

const char* ToString(ProjectionStatus status);

/// Which inner facet to refine next (PRJ-004).
enum class GapMeasure {
  kSupportGap,         ///< max over outer vertices v of nᵀv − b (a distance; cheap)
  kUncertaintyVolume,  ///< vol(O ∩ {nᵀx ≥ b}): the volume the facet leaves undecided
};

struct ProjectionOptions {
  /// ε: stop when vol(O) − vol(I) ≤ max(precision, relative_precision · vol(O)) [m³].
  double precision = 1e-3;
  double relative_precision = 0.0;
  /// Support queries after the initial ones.
  int max_iterations = 1000;
  GapMeasure measure = GapMeasure::kSupportGap;
  /// A facet is final when h(n) − b ≤ final_tolerance · L (L = box diagonal): its support point
  /// lies on it, so it is a facet of S (within the tolerance); also the gap below which a facet
  /// needs no query.
  double final_tolerance = 1e-9;
  /// Tolerances of the hull and the outer cuts, relative to L (GEO-001, GEO-009).
  double geometry_tolerance = 1e-10;
  bool Validate(std::string* why) const;
};

template <class T>
struct ProjectionResult {
  ProjectionStatus status = ProjectionStatus::kNotRun;
  std::string message = "RecursiveProjection was not called.";
  geometry::Polytope3<T> inner;  ///< I: merged faces; halfspaces on a box plane have origin kBox
  geometry::Polytope3<T> outer;  ///< O: halfspaces from the box have origin kBox, cuts kCut
  double inner_volume = 0.0;
  double outer_volume = 0.0;
  double gap_volume = 0.0;       ///< vol(O) − vol(I)
  std::vector<geometry::Vec3T<T>> support_points;  ///< every optimal answer, in query order
  int affine_dimension = 3;      ///< of the support points (< 3 only when kDegenerate)
  int iterations = 0;            ///< queries after the initial ones
  int support_queries = 0;       ///< all queries, initial ones included
  int final_facets = 0;          ///< facets made final because their support point lay on them
  int failed_queries = 0;
  double support_ms = 0.0;       ///< time inside the oracle
  double total_ms = 0.0;
};

namespace internal {

inline double Milliseconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

/// Affine dimension of points (double SVD, singular values > tol · max(1, scale)) and a basis of
/// the orthogonal complement of their affine hull (columns).
template <class T>
int AffineDimension(const std::vector<geometry::Vec3T<T>>& points, double tol, Eigen::Matrix3d* complement) {
  if (points.empty()) {
    *complement = Eigen::Matrix3d::Identity();
    return -1;
  }
  const Eigen::Vector3d p0 = geometry::ToEigen(points[0]);
  Eigen::MatrixXd diff(3, std::max<std::size_t>(points.size() - 1, 1));
  diff.setZero();
  for (std::size_t i = 1; i < points.size(); ++i) diff.col(i - 1) = geometry::ToEigen(points[i]) - p0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(diff, Eigen::ComputeFullU);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > tol ? 1 : 0;
  *complement = svd.matrixU();  // columns rank..2 span the complement
  return rank;
}

/// The box face (0..5 = −x, +x, −y, +y, −z, +z) that halfspace h lies on, or −1: its normal is
/// axis-aligned (exactly for exact T, within 1e-12 for unit double normals) and its plane is the
/// box plane within tol.
template <class T>
int BoxFace(const geometry::Halfspace3<T>& h, const geometry::Vec3T<T>& box_min, const geometry::Vec3T<T>& box_max,
            const T& tol) {
  using Traits = geometry::NumberTraits<T>;
  for (int axis = 0; axis < 3; ++axis) {
    const T& a = h.normal[(axis + 1) % 3];
    const T& b = h.normal[(axis + 2) % 3];
    const bool aligned = Traits::kExact ? (a == T(0) && b == T(0))
                                        : std::abs(Traits::ToDouble(a)) + std::abs(Traits::ToDouble(b)) <= 1e-12;
    if (!aligned || h.normal[axis] == T(0)) continue;
    const bool upper = T(0) < h.normal[axis];
    const T scale = upper ? h.normal[axis] : T(-h.normal[axis]);
    // On the plane x_axis = bound: nᵀx = ±scale · bound.
    const T plane_offset = upper ? T(scale * box_max[axis]) : T(-(scale * box_min[axis]));
    if (geometry::Abs(T(h.offset - plane_offset)) <= tol * scale) return 2 * axis + (upper ? 1 : 0);
  }
  return -1;
}

}  // namespace internal

/// Runs the recursive projection of S = P ∩ [box_min, box_max] (PRJ-002 … PRJ-007).
template <class T, class Oracle>
ProjectionResult<T> RecursiveProjection(Oracle& oracle, const geometry::Vec3T<T>& box_min,
                                        const geometry::Vec3T<T>& box_max, const ProjectionOptions& options) {
  using Point = geometry::Vec3T<T>;
  using Traits = geometry::NumberTraits<T>;
  const auto start = std::chrono::steady_clock::now();
  ProjectionResult<T> result;
  std::string why;
  if (!options.Validate(&why)) {
    result.status = ProjectionStatus::kInvalidOptions;
    result.message = why;
    return result;
  }
  const double length = std::sqrt(Traits::ToDouble(geometry::SquaredNorm(box_max - box_min)));
  const T final_tol = Traits::Tolerance(options.final_tolerance, length);
  auto finish = [&](ProjectionStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.total_ms = internal::Milliseconds(std::chrono::steady_clock::now() - start);
    return result;
  };
  auto query = [&](const Point& direction) {
    const auto t0 = std::chrono::steady_clock::now();
    SupportAnswer<T> answer = oracle(direction);
    result.support_ms += internal::Milliseconds(std::chrono::steady_clock::now() - t0);
    ++result.support_queries;
    if (answer.status == SupportStatus::kOptimal) result.support_points.push_back(answer.point);
    if (answer.status == SupportStatus::kFailure) ++result.failed_queries;
    return answer;
  };
  auto unit = [](Point d) {
    if constexpr (!Traits::kExact) d = d / std::sqrt(geometry::SquaredNorm(d));
    return d;
  };

  geometry::OuterOptions outer_options;
  outer_options.relative_tolerance = options.geometry_tolerance;
  geometry::OuterPolytope3<T> outer(box_min, box_max, outer_options);

  // Initial directions ±e_x, ±e_y, ±e_z: they positively span R³ (PRJ-002).
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {+1, -1}) {
      Point d;
      d[axis] = T(sign);
      const SupportAnswer<T> answer = query(d);
      if (answer.status == SupportStatus::kEmpty) return finish(ProjectionStatus::kEmpty, "no point of the box is in the set");
      if (answer.status == SupportStatus::kFailure)
        return finish(ProjectionStatus::kNumericalFailure, "an initial support query failed");
      outer.Cut(d, answer.value, -1);
    }
  }
  // Raise the affine dimension of the support points by querying ±(normals of their affine hull)
  // until they span R³, or every complement direction is flat (PRJ-003).
  const double flat_tol = options.final_tolerance * std::max(1.0, length);
  for (;;) {
    Eigen::Matrix3d complement;
    const int dim = internal::AffineDimension(result.support_points, flat_tol, &complement);
    if (dim == 3) break;
    bool grew = false;
    for (int c = std::max(dim, 0); c < 3 && !grew; ++c) {
      const Eigen::Vector3d v = complement.col(c);
      for (double sign : {1.0, -1.0}) {
        const Point d = unit(geometry::FromEigen<T>(sign * v));
        const SupportAnswer<T> answer = query(d);
        if (answer.status != SupportStatus::kOptimal)
          return finish(ProjectionStatus::kNumericalFailure, "a support query failed while finding the dimension");
        outer.Cut(d, answer.value, -1);
        Eigen::Matrix3d unused;
        if (internal::AffineDimension(result.support_points, flat_tol, &unused) > dim) {
          grew = true;
          break;
        }
      }
    }
    if (!grew) {
      result.affine_dimension = dim;
      result.outer = outer.ToPolytope();
      result.outer_volume = Traits::ToDouble(geometry::PolytopeVolume(result.outer));
      return finish(ProjectionStatus::kDegenerate,
                    "the set has no interior: its support points span dimension " + std::to_string(dim));
    }
  }

  geometry::HullOptions hull_options;
  hull_options.relative_tolerance = options.geometry_tolerance;
  geometry::ConvexHull3<T> inner(hull_options);
  if (inner.Build(result.support_points) != geometry::HullStatus::kOk)
    return finish(ProjectionStatus::kNumericalFailure, "the initial inner hull could not be built");

  // Lazy max-heap of facet measures (PRJ-004): O only shrinks, so a facet's support gap (and the
  // volume of O beyond it) only decreases; a stored value is an upper bound. Pop the top, refresh
  // it, and take it when it still beats the next stored bound; this replaces an O(F·V) scan per
  // iteration by a few O(V) refreshes.
  struct Entry {
    double measure;
    std::uint64_t id;
    bool operator<(const Entry& other) const {  // largest measure first, then smallest id
      return measure < other.measure || (measure == other.measure && id > other.id);
    }
  };
  std::vector<Entry> heap;
  heap.reserve(4 * static_cast<std::size_t>(options.max_iterations) + 64);
  // The facet's measure now, or a negative value after marking it final (nothing to learn).
  auto measure_of = [&](const typename geometry::ConvexHull3<T>::Facet& facet) {
    const T slack = outer.MaxSlack(facet.normal, facet.offset);
    if (!(final_tol < slack)) {
      inner.SetFinal(facet.id);
      return -1.0;
    }
    if (options.measure == GapMeasure::kUncertaintyVolume) {
      geometry::OuterPolytope3<T> beyond = outer;
      beyond.Cut(-facet.normal, T(-facet.offset), -2);
      return Traits::ToDouble(beyond.Volume());
    }
    double distance = Traits::ToDouble(slack);
    if constexpr (Traits::kExact) distance /= std::sqrt(Traits::ToDouble(geometry::SquaredNorm(facet.normal)));
    return distance;
  };
  auto push_facets_after = [&](std::uint64_t first_id) {
    for (const auto& facet : inner.facets()) {
      if (facet.id < first_id || facet.final) continue;
      const double m = measure_of(facet);
      if (m >= 0.0) {
        heap.push_back({m, facet.id});
        std::push_heap(heap.begin(), heap.end());
      }
    }
  };
  push_facets_after(0);
  ProjectionStatus status = ProjectionStatus::kOk;
  std::string message;
  // vol(O) costs a traversal of O, so the gap is checked at iterations 0..8 and then every
  // ⌈iterations/8⌉: at most 1/8 more queries than needed, never fewer (PRJ-005).
  int next_check = 0;
  for (;;) {
    if (result.iterations >= next_check) {
      next_check = result.iterations + std::max(1, result.iterations / 8);
      const double inner_volume = Traits::ToDouble(inner.Volume());
      const double outer_volume = Traits::ToDouble(outer.Volume());
      const double target = std::max(options.precision, options.relative_precision * outer_volume);
      if (outer_volume - inner_volume <= target) {
        message = "converged: vol(O) - vol(I) <= precision";
        break;
      }
    }
    int best = -1;
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end());
      const Entry top = heap.back();
      heap.pop_back();
      const int index = inner.FindFacet(top.id);
      if (index < 0 || inner.facets()[index].final) continue;  // replaced or final since
      const double m = measure_of(inner.facets()[index]);
      if (m < 0.0) continue;
      if (heap.empty() || !(m < heap.front().measure)) {
        best = index;
        break;
      }
      heap.push_back({m, top.id});
      std::push_heap(heap.begin(), heap.end());
    }
    if (best < 0) {
      message = "every inner facet is final";
      break;
    }
    if (result.iterations >= options.max_iterations) {
      status = ProjectionStatus::kIterationLimit;
      message = "stopped after max_iterations support queries";
      break;
    }
    ++result.iterations;
    const auto facet = inner.facets()[best];  // copy: Insert invalidates references
    const SupportAnswer<T> answer = query(facet.normal);
    if (answer.status != SupportStatus::kOptimal) {
      inner.SetFinal(facet.id);  // I ⊆ S ⊆ O still hold; this facet is not refined further
      continue;
    }
    outer.Cut(facet.normal, answer.value, result.iterations);
    if (!(final_tol < answer.value - facet.offset)) {
      inner.SetFinal(facet.id);  // the support point lies on the facet: a facet of S
      ++result.final_facets;
      continue;
    }
    const std::uint64_t first_new = inner.facets().empty() ? 0 : inner.facets().back().id + 1;
    const auto inserted = inner.Insert(answer.point);
    if (inserted.outcome == geometry::InsertOutcome::kAdded) {
      push_facets_after(first_new);
    } else {
      inner.SetFinal(facet.id);
    }
  }
  if (result.failed_queries > 0 && status == ProjectionStatus::kOk) {
    status = ProjectionStatus::kNumericalFailure;
    message = std::to_string(result.failed_queries) + " support queries failed; the gap may exceed the precision";
  }
  result.inner = inner.ToPolytope();
  result.outer = outer.ToPolytope();
  // Inner faces lying on a box plane are reported as coming from the box (PRJ-006).
  for (auto& h : result.inner.halfspaces) {
    const int face = internal::BoxFace(h, box_min, box_max, final_tol);
    if (face >= 0) {
      h.origin = geometry::HalfspaceOrigin::kBox;
      h.box_face = face;
    }
  }
  result.inner_volume = Traits::ToDouble(geometry::PolytopeVolume(result.inner));
  result.outer_volume = Traits::ToDouble(geometry::PolytopeVolume(result.outer));
  result.gap_volume = result.outer_volume - result.inner_volume;
  return finish(status, message);
}

inline const char* ToString(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kOk: return "ok";
    case ProjectionStatus::kIterationLimit: return "iteration_limit";
    case ProjectionStatus::kEmpty: return "empty";
    case ProjectionStatus::kDegenerate: return "degenerate";
    case ProjectionStatus::kNumericalFailure: return "numerical_failure";
    case ProjectionStatus::kInvalidOptions: return "invalid_options";
    case ProjectionStatus::kNotRun: return "not_run";
  }
  return "unknown";
}

inline bool ProjectionOptions::Validate(std::string* why) const {
  auto fail = [&](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (!(precision >= 0.0) || !std::isfinite(precision)) return fail("precision: must be a finite number >= 0");
  if (!(relative_precision >= 0.0 && relative_precision < 1.0)) return fail("relative_precision: must be in [0, 1)");
  if (precision == 0.0 && relative_precision == 0.0 && max_iterations <= 0)
    return fail("max_iterations: must be > 0");
  if (max_iterations < 0) return fail("max_iterations: must be >= 0");
  if (!(final_tolerance >= 0.0 && final_tolerance < 1e-2)) return fail("final_tolerance: must be in [0, 1e-2)");
  if (!(geometry_tolerance >= 0.0 && geometry_tolerance < 1e-2)) return fail("geometry_tolerance: must be in [0, 1e-2)");
  return true;
}

}  // namespace polystance
