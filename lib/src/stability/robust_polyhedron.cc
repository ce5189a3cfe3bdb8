#include "polystance/stability/robust_polyhedron.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "polystance/geometry/hausdorff.h"
#include "polystance/stability/prism_polyhedron.h"
#include "polystance/stability/robust_lp.h"

namespace polystance {

const char* ToString(PolyhedronMethod method) {
  return method == PolyhedronMethod::kPrisms ? "prisms" : "projection";
}

namespace {

// The same polytope scaled by s about its vertex centroid g: v ← g + s(v − g) and
// nᵀx ≤ b ↦ nᵀx ≤ nᵀg + s(b − nᵀg), so vertices and halfspaces stay consistent.
void ScaleAboutCentroid(double s, geometry::Polytope3d* p) {
  if (p->vertices.empty()) return;
  geometry::Vec3d g{0.0, 0.0, 0.0};
  for (const auto& v : p->vertices) g = {g.x + v.x, g.y + v.y, g.z + v.z};
  const double count = static_cast<double>(p->vertices.size());
  g = {g.x / count, g.y / count, g.z / count};
  for (auto& v : p->vertices) v = {g.x + s * (v.x - g.x), g.y + s * (v.y - g.y), g.z + s * (v.z - g.z)};
  for (auto& h : p->halfspaces) {
    const double at_centroid = h.normal.x * g.x + h.normal.y * g.y + h.normal.z * g.z;
    h.offset = at_centroid + s * (h.offset - at_centroid);
  }
}

// VER-007: inner shrunk by (1 − δ), outer grown by (1 + δ); volumes, gap and Hausdorff recomputed.
void ApplyCertificationMargin(double delta, RobustPolyhedron* r) {
  if (delta == 0.0) return;
  ProjectionResult<double>& p = r->projection;
  ScaleAboutCentroid(1.0 - delta, &p.inner);
  ScaleAboutCentroid(1.0 + delta, &p.outer);
  if (!p.inner.empty()) p.inner_volume = geometry::PolytopeVolume(p.inner);
  if (!p.outer.empty()) p.outer_volume = geometry::PolytopeVolume(p.outer);
  if (!p.inner.empty() && !p.outer.empty()) {
    p.gap_volume = p.outer_volume - p.inner_volume;
    r->hausdorff = geometry::Hausdorff(p.inner, p.outer).distance;
  }
}

}  // namespace

bool RobustPolyhedronOptions::Validate(std::string* why) const {
  if (!(certification_margin >= 0.0 && certification_margin <= 1e-3)) {
    if (why) *why = "certification_margin: must be in [0, 1e-3]";
    return false;
  }
  if (!projection.Validate(why)) return false;
  std::string lp_why;
  if (!lp.Validate(&lp_why)) {
    if (why) *why = "lp: " + lp_why;
    return false;
  }
  return true;
}

std::string RobustPolyhedron::BriefReport() const {
  std::ostringstream out;
  out << "stance " << stance << ": " << ToString(projection.status) << ", " << projection.inner.vertices.size()
      << " inner vertices, " << projection.inner.faces.size() << " faces, vol(I) " << projection.inner_volume
      << " m^3, gap " << projection.gap_volume << " m^3, Hausdorff " << hausdorff << " m, "
      << projection.support_queries << " LPs (" << lp_iterations << " simplex iterations), " << time_ms << " ms";
  return out.str();
}

RobustPolyhedron ComputeRobustPolyhedron(const Scenario& scenario, std::size_t stance_index,
                                         const RobustPolyhedronOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (stance_index >= scenario.stances.size())
    throw std::out_of_range("stance_index " + std::to_string(stance_index) + " >= " +
                            std::to_string(scenario.stances.size()));
  RobustPolyhedron result;
  result.stance = scenario.stances[stance_index].name;
  std::string why;
  if (!options.Validate(&why)) {
    result.projection.status = ProjectionStatus::kInvalidOptions;
    result.projection.message = why;
    return result;
  }
  if (options.method == PolyhedronMethod::kPrisms) {
    // ApplyCertificationMargin measures the Hausdorff distance of the scaled polytopes; the prism
    // method measures it only when there is no margin (the reported value is the same).
    result = internal::ComputePrismPolyhedron(scenario, stance_index, options, options.certification_margin == 0.0)
                 .polyhedron;
    const auto margin_start = std::chrono::steady_clock::now();
    ApplyCertificationMargin(options.certification_margin, &result);
    result.time_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - margin_start).count();
    return result;
  }
  RobustLp lp(RobustModel(scenario, scenario.stances[stance_index]), options.lp);
  // The oracle: h(d) = max dᵀc over the robust set; an infeasible LP means P ∩ box = ∅.
  auto oracle = [&](const geometry::Vec3d& direction) {
    if (!options.warm_start) lp.ResetSupportBasis();
    const SupportResult answer = lp.Support(geometry::ToEigen(direction));
    result.lp_iterations += answer.iterations;
    result.warm_started_queries += answer.warm_start ? 1 : 0;
    SupportAnswer<double> out;
    if (answer.status == LpStatus::kOptimal) {
      out.status = SupportStatus::kOptimal;
      out.point = geometry::FromEigen<double>(answer.point);
      out.value = answer.value;
    } else if (answer.status == LpStatus::kInfeasible) {
      out.status = SupportStatus::kEmpty;
    } else {
      out.status = SupportStatus::kFailure;  // unbounded cannot happen inside the box
    }
    return out;
  };
  const ComBox& box = scenario.com_box;
  result.projection = RecursiveProjection<double>(oracle, geometry::FromEigen<double>(box.min()),
                                                  geometry::FromEigen<double>(box.max()), options.projection);
  if (options.certification_margin == 0.0 && !result.projection.inner.empty() && !result.projection.outer.empty())
    result.hausdorff = geometry::Hausdorff(result.projection.inner, result.projection.outer).distance;
  ApplyCertificationMargin(options.certification_margin, &result);
  result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace polystance
