#include "polystance/stability/cwc.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "polystance/stability/cwc_core.h"
#include "polystance/stability/robust_model.h"

namespace polystance {

const char* ToString(CwcStatus status) {
  switch (status) {
    case CwcStatus::kNotRun: return "not_run";
    case CwcStatus::kOk: return "ok";
    case CwcStatus::kEmpty: return "empty";
    case CwcStatus::kDegenerate: return "degenerate";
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
      << halfspaces.size() << " halfspaces, volume " << volume << ", W: " << cwc_generators << " generators ("
      << lifted_coordinates << " lifted), "
      << cwc_facets << " facets, " << cwc_equalities << " equalities; " << time_ms << " ms (dd " << dd_time_ms
      << ", intersection " << intersection_time_ms << ")";
  return out.str();
}

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// Without force bounds W is a cone: its generators (g, (r − o)/L × g) with g scaled to unit
// ∞-norm, and the required forces w_j scaled to unit length (w_j = 0 gives no constraint).
internal::CwcData<double> ConeData(const RobustModel& model) {
  internal::CwcData<double> data;
  const Vec3 origin = model.origin();
  const double scale = model.length_scale();
  for (std::size_t i = 0; i < model.num_points(); ++i) {
    const Eigen::Vector3d r = (model.points()[i].position - origin) / scale;
    internal::CwcPointData<double> point;
    for (int k = 0; k < model.friction_sides(); ++k) {
      Eigen::Vector3d g = model.Generator(i, k);
      g /= g.cwiseAbs().maxCoeff();
      const Eigen::Vector3d t = r.cross(g);
      point.wrenches.push_back({g.x(), g.y(), g.z(), t.x(), t.y(), t.z()});
    }
    data.points.push_back(std::move(point));
  }
  for (const Vec3& wj : model.required_forces()) {
    const double wnorm = wj.norm();
    if (wnorm == 0.0) continue;  // w = 0 is in every cone: no constraint
    data.required.push_back(geometry::FromEigen<double>(Vec3(wj / wnorm)));
  }
  data.origin = geometry::FromEigen<double>(origin);
  data.scale = scale;
  data.box_min = geometry::FromEigen<double>(model.box().min());
  data.box_max = geometry::FromEigen<double>(model.box().max());
  return data;
}

}  // namespace

CwcPolyhedron ComputeCwcPolyhedron(const Scenario& scenario, std::size_t stance_index, const CwcOptions& options) {
  const auto start = Clock::now();
  CwcPolyhedron out;
  const Stance& stance = scenario.stances.at(stance_index);
  out.stance = stance.name;
  std::string why;
  if (!options.Validate(&why)) {
    out.status = CwcStatus::kInvalidOptions;
    out.message = "options: " + why;
    out.time_ms = Ms(start, Clock::now());
    return out;
  }
  const RobustModel model(scenario, stance);
  // Force bounds: the wrench set is a polytope sum, lifted to a cone in R^{6+m} (CWC-006); its data
  // are the robust LP's, in its units (w' = w/F).
  const internal::CwcCoreResult<double> r = internal::SolveCwc(
      model.bounded_points().empty() ? ConeData(model) : internal::CwcDataFromRobustLp<double>(model), options);
  out.status = r.status;
  out.message = r.message;
  internal::CopyCwcCounters(r, &out);
  if (r.status == CwcStatus::kOk) {
    out.polytope = r.polytope;
    out.touches_box = r.touches_box;
    out.halfspaces = r.halfspaces;
    out.volume = geometry::PolytopeVolume(out.polytope);
  }
  out.time_ms = Ms(start, Clock::now());
  return out;
}

}  // namespace polystance
