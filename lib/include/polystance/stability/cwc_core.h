#pragma once
/// \file The CWC method over a number type T (spec/cwc.md CWC-001, CWC-005): the one algorithm
/// behind ComputeCwcPolyhedron (T = double, stability/cwc.cc) and ComputeExactCwcPolyhedron
/// (T = CGAL::Gmpq, stability_exact/exact_cwc.cc). Callers build the wrench data; this header
/// needs no CGAL.
///
/// Point i contributes W_i = {Σ_k λ_k u_ik : λ ≥ 0, lower_i ≤ Σ_k λ_k ≤ upper_i} with u_ik its
/// generator wrenches (normalized units). W = Σ_i W_i. Lifting (one coordinate t_b per bounded
/// point b): C = cone{(s u_bk, e_b) : s ∈ {lower_b, upper_b}} + cone{(u_ik, 0) : i unbounded, or
/// upper_i = ∞} ⊂ R^{6+m}, and W = {w : (w, 1, …, 1) ∈ C}. A face row (a, b) of C (aᵀw + bᵀt ≤ 0)
/// gives aᵀw ≤ β = −Σ_b b_b. Without bounded points (m = 0) this is the contact wrench cone.

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "polystance/geometry/double_description.h"
#include "polystance/geometry/hv_conversion.h"
#include "polystance/geometry/number_traits.h"
#include "polystance/geometry/polytope_3.h"
#include "polystance/stability/cwc.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_model.h"

namespace polystance::internal {

template <class T>
struct CwcPointData {
  std::vector<std::array<T, 6>> wrenches;  ///< u_ik = (force part, moment part about o, over L)
  bool bounded = false;                    ///< has a lifted coordinate (fmin > 0 or fmax < ∞)
  T lower{0};                              ///< bounded: Σλ ≥ lower
  bool upper_finite = false;               ///< bounded: Σλ ≤ upper
  T upper{0};
};

template <class T>
struct CwcData {
  std::vector<CwcPointData<T>> points;
  /// Required wrench force parts w'_j, in the units of the wrenches (any positive multiple when no
  /// point is bounded: W is then a cone).
  std::vector<geometry::Vec3T<T>> required;
  geometry::Vec3T<T> origin;  ///< c' = (c − origin)/scale
  T scale{1};
  geometry::Vec3T<T> box_min, box_max;
};

template <class T>
struct CwcCoreResult {
  CwcStatus status = CwcStatus::kNotRun;
  std::string message;
  int generators = 0, facets = 0, equalities = 0, candidates = 0, lifted = 0;
  std::vector<geometry::Halfspace3<T>> halfspaces;  ///< irredundant, without the box
  geometry::Polytope3<T> polytope;
  bool touches_box = false;
  geometry::DdSummary dd;
  double dd_time_ms = 0.0, intersection_time_ms = 0.0;
};

/// The wrench data of the stance's robust LP (STB-003) as T: per point the generator columns
/// (g_ik, ρ_i × g_ik) of vertex 0 (the same for every vertex), the bounds of Σ_k λ'_ik (fmin/F,
/// fmax/F), w'_j = w_j/F, and o, L and the box. The LP is BuildRobustLp<T> (exact for rationals,
/// STB-011; T = CGAL::Gmpq is instantiated in stability_exact), so the exact CWC and the exact
/// projection describe the same S.
template <class T>
CwcData<T> CwcDataFromRobustLp(const RobustModel& model) {
  using NT = geometry::NumberTraits<T>;
  const LpProblem<T> lp = BuildRobustLp<T>(model, RobustLpKind::kSupport);
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kSupport);
  const auto& bounded = model.bounded_points();
  auto vec = [](const Vec3& v) { return geometry::Vec3T<T>{NT::FromDouble(v.x()), NT::FromDouble(v.y()), NT::FromDouble(v.z())}; };
  CwcData<T> data;
  const Eigen::Index p = static_cast<Eigen::Index>(model.num_points());
  const int k = model.friction_sides();
  for (Eigen::Index i = 0; i < p; ++i) {
    CwcPointData<T> point;
    for (int g = 0; g < k; ++g) {
      const Eigen::Index col = layout.lambda_begin + i * k + g;  // vertex j = 0
      std::array<T, 6> u;
      for (int r = 0; r < 6; ++r) u[r] = lp.A(r, col);
      point.wrenches.push_back(u);
    }
    for (std::size_t b = 0; b < bounded.size(); ++b) {
      if (static_cast<Eigen::Index>(bounded[b]) != i) continue;
      const Eigen::Index slack = layout.slack_begin + static_cast<Eigen::Index>(b);  // vertex j = 0
      point.bounded = true;
      point.lower = lp.lower[slack];
      point.upper_finite = LpScalarTraits<T>::IsFinite(lp.upper[slack]);
      if (point.upper_finite) point.upper = lp.upper[slack];
    }
    data.points.push_back(std::move(point));
  }
  for (std::size_t j = 0; j < model.num_vertices(); ++j) {
    const Eigen::Index row = 6 * static_cast<Eigen::Index>(j);
    data.required.push_back({lp.b[row], lp.b[row + 1], lp.b[row + 2]});
  }
  data.origin = vec(model.origin());
  data.scale = NT::FromDouble(model.length_scale());
  data.box_min = vec(model.box().min());
  data.box_max = vec(model.box().max());
  return data;
}

/// Copies the counters and times of `r` into a CwcPolyhedron or ExactCwcPolyhedron.
template <class T, class Out>
void CopyCwcCounters(const CwcCoreResult<T>& r, Out* out) {
  out->cwc_generators = r.generators;
  out->lifted_coordinates = r.lifted;
  out->cwc_facets = r.facets;
  out->cwc_equalities = r.equalities;
  out->candidate_halfspaces = r.candidates;
  out->dd = r.dd;
  out->dd_time_ms = r.dd_time_ms;
  out->intersection_time_ms = r.intersection_time_ms;
}

/// The lifted cone's generators (R^{6+m}, m = number of bounded points).
template <class T>
geometry::ConeGenerators<T> LiftedCwcGenerators(const CwcData<T>& data) {
  int m = 0;
  for (const auto& p : data.points) m += p.bounded ? 1 : 0;
  geometry::ConeGenerators<T> out;
  out.dim = 6 + m;
  int b = 0;
  for (const auto& p : data.points) {
    auto push = [&](const std::array<T, 6>& u, const T& s, bool lifted) {
      std::vector<T> g;
      g.reserve(out.dim);
      for (const T& x : u) g.push_back(s * x);
      for (int c = 0; c < m; ++c) g.push_back(T(lifted && c == b ? 1 : 0));
      out.rays.push_back(std::move(g));
    };
    if (!p.bounded) {
      for (const auto& u : p.wrenches) {
        out.rays.emplace_back(u.begin(), u.end());
        out.rays.back().resize(out.dim, T(0));
      }
      continue;
    }
    if (p.lower == T(0)) {
      push(p.wrenches.front(), T(0), true);  // the vertex 0 of W_b, once
    } else {
      for (const auto& u : p.wrenches) push(u, p.lower, true);
    }
    for (const auto& u : p.wrenches) {
      if (p.upper_finite) {
        push(u, p.upper, true);
      } else {
        push(u, T(1), false);  // a ray of W_b
      }
    }
    ++b;
  }
  return out;
}

/// Row (h_f, h_τ) with offset β and required force w (wrench units) in world c: nᵀc ≤ b, from
/// h_fᵀw + (w × h_τ)ᵀc' ≤ β. False when n ≈ 0 (zero exactly for exact T); *constant = h_fᵀw − β
/// must then be ≤ 0 on its own. Double: n is a unit vector.
template <class T>
bool CwcRowToHalfspace(const std::vector<T>& h, const T& beta, const geometry::Vec3T<T>& w,
                       const geometry::Vec3T<T>& origin, const T& scale, geometry::Vec3T<T>* n, T* b,
                       T* constant) {
  const geometry::Vec3T<T> hf{h[0], h[1], h[2]}, ht{h[3], h[4], h[5]};
  const geometry::Vec3T<T> np = geometry::Cross(w, ht);
  *constant = geometry::Dot(hf, w) - beta;
  if constexpr (geometry::NumberTraits<T>::kExact) {
    if (np == geometry::Vec3T<T>{T(0), T(0), T(0)}) return false;
    *n = np;
    *b = -scale * *constant + geometry::Dot(np, origin);
  } else {
    const double norm = std::sqrt(geometry::SquaredNorm(np));
    if (norm <= 1e-12 * (std::sqrt(geometry::SquaredNorm(hf)) + std::sqrt(geometry::SquaredNorm(ht)))) return false;
    // np'ᵀ (c − o)/L ≤ β − h_fᵀw  ⇔  npᵀc ≤ −L (h_fᵀw − β) + npᵀo.
    *n = np / norm;
    *b = (-scale * *constant + geometry::Dot(np, origin)) / norm;
  }
  return true;
}

/// The CWC polyhedron P ∩ box of `data` (CWC-001, CWC-004, CWC-005).
template <class T>
CwcCoreResult<T> SolveCwc(const CwcData<T>& data, const CwcOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); };
  constexpr bool kExact = geometry::NumberTraits<T>::kExact;
  CwcCoreResult<T> out;
  auto finish = [&](CwcStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    return out;
  };
  const geometry::ConeGenerators<T> generators = LiftedCwcGenerators(data);
  out.lifted = generators.dim - 6;
  out.generators = static_cast<int>(generators.rays.size());
  const auto dd_start = Clock::now();
  const geometry::ConeFaces<T> faces = geometry::ComputeConeFaces(generators, options.dd);
  out.dd_time_ms = ms(dd_start);
  out.dd = faces.summary;
  if (faces.summary.status != geometry::DdStatus::kOk) {
    std::string why = "double description: " + geometry::ToString(faces.summary.status);
    if (faces.summary.status == geometry::DdStatus::kTooManyRays) {
      why += " (over dd.max_rays = " + std::to_string(options.dd.max_rays) + " in R^" +
             std::to_string(generators.dim) + " with " + std::to_string(out.generators) + " generators)";
    }
    return finish(CwcStatus::kNumericalFailure, why);
  }
  out.facets = static_cast<int>(faces.inequalities.size());
  out.equalities = static_cast<int>(faces.equalities.size());

  // Rows (a, β): every facet, every equality both ways.
  auto beta_of = [&](const std::vector<T>& row) {
    T s(0);
    for (int k = 6; k < generators.dim; ++k) s = s + row[k];
    return T(-s);
  };
  std::vector<std::pair<std::vector<T>, T>> rows;
  for (const auto& f : faces.inequalities) rows.emplace_back(f, beta_of(f));
  for (const auto& e : faces.equalities) {
    rows.emplace_back(e, beta_of(e));
    std::vector<T> minus(e);
    for (T& x : minus) x = -x;
    const T beta = beta_of(minus);
    rows.emplace_back(std::move(minus), beta);
  }
  std::vector<geometry::Halfspace3<T>> candidates;
  bool infeasible_constant = false;
  for (const auto& w : data.required) {
    for (const auto& [h, beta] : rows) {
      geometry::Vec3T<T> n;
      T b(0), constant(0);
      if (CwcRowToHalfspace(h, beta, w, data.origin, data.scale, &n, &b, &constant)) {
        geometry::Halfspace3<T> half;
        half.normal = n;
        half.offset = b;
        half.tag = static_cast<std::int64_t>(candidates.size());
        candidates.push_back(half);
      } else if (kExact ? T(0) < constant : T(options.dd.relative_tolerance * 1e3) < constant) {
        infeasible_constant = true;  // h_fᵀw > β whatever c is
      }
    }
  }
  out.candidates = static_cast<int>(candidates.size());
  if (infeasible_constant) {
    return finish(CwcStatus::kEmpty, "a required force lies outside the force part of W for every CoM");
  }

  const auto cut_start = Clock::now();
  geometry::OuterOptions outer;
  outer.relative_tolerance = options.geometry_tolerance;
  const auto cut = geometry::IntersectHalfspaces(candidates, data.box_min, data.box_max, outer);
  if (cut.status == geometry::ConversionStatus::kEmpty) {
    // Relax every offset by δ: a flat P becomes a thin slab, an empty one stays empty.
    std::vector<geometry::Halfspace3<T>> relaxed = candidates;
    const T delta = geometry::NumberTraits<T>::FromDouble(options.degenerate_relaxation) * data.scale;
    for (auto& h : relaxed) {
      if constexpr (kExact) {  // exact normals are not unit: δ per unit of (rounded) normal length
        const double length = std::sqrt(geometry::NumberTraits<T>::ToDouble(geometry::SquaredNorm(h.normal)));
        h.offset = h.offset + delta * geometry::NumberTraits<T>::FromDouble(length);
      } else {
        h.offset += delta;
      }
    }
    const auto again = geometry::IntersectHalfspaces(relaxed, data.box_min, data.box_max, outer);
    out.intersection_time_ms = ms(cut_start);
    if (again.status == geometry::ConversionStatus::kOk) {
      return finish(CwcStatus::kDegenerate, "P ∩ box has no interior (non-empty only with offsets relaxed by δ)");
    }
    return finish(CwcStatus::kEmpty, "no robust CoM in the box");
  }
  out.intersection_time_ms = ms(cut_start);
  if (cut.status != geometry::ConversionStatus::kOk) {
    return finish(CwcStatus::kNumericalFailure, "halfspace intersection: " + geometry::ToString(cut.status));
  }
  out.polytope = cut.polytope;
  out.touches_box = cut.touches_box;
  for (int index : cut.irredundant) out.halfspaces.push_back(candidates[index]);
  return finish(CwcStatus::kOk, cut.touches_box ? "ok; the CoM box cuts P" : "ok");
}

}  // namespace polystance::internal
