#include "polystance/stability/cwc.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "polystance/geometry/hv_conversion.h"
#include "polystance/stability/robust_model.h"

namespace polystance {

const char* ToString(CwcStatus status) {
  switch (status) {
    case CwcStatus::kNotRun: return "not_run";
    case CwcStatus::kOk: return "ok";
    case CwcStatus::kEmpty: return "empty";
    case CwcStatus::kDegenerate: return "degenerate";
    case CwcStatus::kUnsupportedForceBounds: return "unsupported_force_bounds";
    case CwcStatus::kNumericalFailure: return "numerical_failure";
    case CwcStatus::kInvalidOptions: return "invalid_options";
  }
  return "unknown";
}

bool CwcOptions::Validate(std::string* why) const {
  std::string inner;
  if (!dd.Validate(&inner)) {
    if (why) *why = "dd: " + inner;
    return false;
  }
  if (!(geometry_tolerance > 0.0 && geometry_tolerance < 1e-3)) {
    if (why) *why = "geometry_tolerance: must lie in (0, 1e-3)";
    return false;
  }
  if (!(degenerate_relaxation > 0.0 && degenerate_relaxation < 1e-2)) {
    if (why) *why = "degenerate_relaxation: must lie in (0, 1e-2)";
    return false;
  }
  return true;
}

std::string CwcPolyhedron::BriefReport() const {
  std::ostringstream out;
  out << "cwc " << stance << ": " << ToString(status) << ", " << polytope.vertices.size() << " vertices, "
      << halfspaces.size() << " halfspaces, volume " << volume << ", W: " << cwc_generators << " generators, "
      << cwc_facets << " facets, " << cwc_equalities << " equalities; " << time_ms << " ms (dd " << dd_time_ms
      << ", intersection " << intersection_time_ms << ")";
  return out.str();
}

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// Row h = (h_f, h_τ) of W's face form and a unit required force w give, in normalized c',
// h_fᵀw + (w × h_τ)ᵀc' ≤ 0; returned in world c as nᵀc ≤ b with unit n. False when n ≈ 0
// (then *constant = h_fᵀw must be ≤ 0 on its own).
bool RowToHalfspace(const std::vector<double>& h, const Eigen::Vector3d& w, const Vec3& origin, double scale,
                    Eigen::Vector3d* n, double* b, double* constant) {
  const Eigen::Vector3d hf(h[0], h[1], h[2]), ht(h[3], h[4], h[5]);
  const Eigen::Vector3d np = w.cross(ht);
  *constant = hf.dot(w);
  const double norm = np.norm();
  if (norm <= 1e-12 * (hf.norm() + ht.norm())) return false;
  // np'ᵀ (c − o)/L ≤ −h_fᵀw  ⇔  npᵀc ≤ −L h_fᵀw + npᵀo.
  *n = np / norm;
  *b = (-scale * *constant + np.dot(origin)) / norm;
  return true;
}

}  // namespace

CwcPolyhedron ComputeCwcPolyhedron(const Scenario& scenario, std::size_t stance_index, const CwcOptions& options) {
  const auto start = Clock::now();
  CwcPolyhedron out;
  const Stance& stance = scenario.stances.at(stance_index);
  out.stance = stance.name;
  auto finish = [&](CwcStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    out.time_ms = Ms(start, Clock::now());
    return out;
  };
  std::string why;
  if (!options.Validate(&why)) return finish(CwcStatus::kInvalidOptions, "options: " + why);
  const RobustModel model(scenario, stance);
  if (!model.bounded_points().empty()) {
    return finish(CwcStatus::kUnsupportedForceBounds,
                  std::to_string(model.bounded_points().size()) +
                      " point(s) have fmin > 0 or fmax < inf: the wrench set is a Minkowski sum of truncated "
                      "cones, not a cone; the CWC method supports fmin = 0, fmax = inf only (CWC-005)");
  }
  const Vec3 origin = model.origin();
  const double scale = model.length_scale();

  // W's generators in normalized coordinates: (g, (r − o)/L × g), g scaled to unit ∞-norm.
  geometry::ConeGenerators<double> generators;
  generators.dim = 6;
  for (std::size_t i = 0; i < model.num_points(); ++i) {
    const Eigen::Vector3d r = (model.points()[i].position - origin) / scale;
    for (int k = 0; k < model.friction_sides(); ++k) {
      Eigen::Vector3d g = model.Generator(i, k);
      g /= g.cwiseAbs().maxCoeff();
      const Eigen::Vector3d t = r.cross(g);
      generators.rays.push_back({g.x(), g.y(), g.z(), t.x(), t.y(), t.z()});
    }
  }
  out.cwc_generators = static_cast<int>(generators.rays.size());
  const auto dd_start = Clock::now();
  const geometry::ConeFaces<double> faces = geometry::ComputeConeFaces(generators, options.dd);
  out.dd_time_ms = Ms(dd_start, Clock::now());
  out.dd = faces.summary;
  if (faces.summary.status != geometry::DdStatus::kOk) {
    return finish(CwcStatus::kNumericalFailure, "double description: " + geometry::ToString(faces.summary.status));
  }
  out.cwc_facets = static_cast<int>(faces.inequalities.size());
  out.cwc_equalities = static_cast<int>(faces.equalities.size());

  // Rows: every facet, every equality both ways, against every vertex a_j of G.
  std::vector<std::vector<double>> rows = faces.inequalities;
  for (const auto& e : faces.equalities) {
    rows.push_back(e);
    std::vector<double> minus(e);
    for (double& x : minus) x = -x;
    rows.push_back(std::move(minus));
  }
  std::vector<geometry::Halfspace3<double>> candidates;
  bool infeasible_constant = false;
  for (const Vec3& wj : model.required_forces()) {
    const double wnorm = wj.norm();
    if (wnorm == 0.0) continue;  // w = 0 is in every cone: no constraint
    const Eigen::Vector3d w = wj / wnorm;
    for (const auto& h : rows) {
      Eigen::Vector3d n;
      double b = 0.0, constant = 0.0;
      if (RowToHalfspace(h, w, origin, scale, &n, &b, &constant)) {
        geometry::Halfspace3<double> half;
        half.normal = geometry::FromEigen<double>(n);
        half.offset = b;
        half.tag = static_cast<std::int64_t>(candidates.size());
        candidates.push_back(half);
      } else if (constant > options.dd.relative_tolerance * 1e3) {
        infeasible_constant = true;  // h_fᵀw > 0 whatever c is
      }
    }
  }
  out.candidate_halfspaces = static_cast<int>(candidates.size());
  if (infeasible_constant) {
    return finish(CwcStatus::kEmpty, "a required force lies outside the force part of W for every CoM");
  }

  const auto cut_start = Clock::now();
  geometry::OuterOptions outer;
  outer.relative_tolerance = options.geometry_tolerance;
  const geometry::Vec3d lo = geometry::FromEigen<double>(model.box().min());
  const geometry::Vec3d hi = geometry::FromEigen<double>(model.box().max());
  const geometry::HalfspaceIntersection3<double> cut = geometry::IntersectHalfspaces(candidates, lo, hi, outer);
  if (cut.status == geometry::ConversionStatus::kEmpty) {
    // Relax every offset by δ: a flat P becomes a thin slab, an empty one stays empty.
    std::vector<geometry::Halfspace3<double>> relaxed = candidates;
    for (auto& h : relaxed) h.offset += options.degenerate_relaxation * scale;
    const auto again = geometry::IntersectHalfspaces(relaxed, lo, hi, outer);
    out.intersection_time_ms = Ms(cut_start, Clock::now());
    if (again.status == geometry::ConversionStatus::kOk) {
      return finish(CwcStatus::kDegenerate, "P ∩ box has no interior (non-empty only with offsets relaxed by δ)");
    }
    return finish(CwcStatus::kEmpty, "no robust CoM in the box");
  }
  out.intersection_time_ms = Ms(cut_start, Clock::now());
  if (cut.status != geometry::ConversionStatus::kOk) {
    return finish(CwcStatus::kNumericalFailure, "halfspace intersection: " + geometry::ToString(cut.status));
  }
  out.polytope = cut.polytope;
  out.touches_box = cut.touches_box;
  for (int index : cut.irredundant) out.halfspaces.push_back(candidates[index]);
  out.volume = geometry::PolytopeVolume(out.polytope);
  return finish(CwcStatus::kOk, cut.touches_box ? "ok; the CoM box cuts P" : "ok");
}

}  // namespace polystance
