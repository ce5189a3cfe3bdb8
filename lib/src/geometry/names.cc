// Names of the geometry enums and option validation.

#include <cmath>
#include <string>

#include "polystance/geometry/convex_hull_3.h"
#include "polystance/geometry/double_description.h"
#include "polystance/geometry/hv_conversion.h"
#include "polystance/geometry/outer_polytope_3.h"
#include "polystance/geometry/polytope_3.h"

namespace polystance::geometry {

std::string ToString(HalfspaceOrigin origin) {
  switch (origin) {
    case HalfspaceOrigin::kBox: return "box";
    case HalfspaceOrigin::kCut: return "cut";
    case HalfspaceOrigin::kHull: return "hull";
    case HalfspaceOrigin::kInput: return "input";
  }
  return "unknown";
}

std::string ToString(HullStatus status) {
  switch (status) {
    case HullStatus::kNotRun: return "not_run";
    case HullStatus::kOk: return "ok";
    case HullStatus::kDegenerate: return "degenerate";
    case HullStatus::kInvalidOptions: return "invalid_options";
  }
  return "unknown";
}

std::string ToString(InsertOutcome outcome) {
  switch (outcome) {
    case InsertOutcome::kAdded: return "added";
    case InsertOutcome::kInside: return "inside";
    case InsertOutcome::kOnBoundary: return "on_boundary";
    case InsertOutcome::kNumericalFailure: return "numerical_failure";
    case InsertOutcome::kNotBuilt: return "not_built";
  }
  return "unknown";
}

std::string ToString(CutStatus status) {
  switch (status) {
    case CutStatus::kCut: return "cut";
    case CutStatus::kRedundant: return "redundant";
    case CutStatus::kEmpty: return "empty";
    case CutStatus::kNumericalFailure: return "numerical_failure";
    case CutStatus::kInvalidOptions: return "invalid_options";
  }
  return "unknown";
}

std::string ToString(ConversionStatus status) {
  switch (status) {
    case ConversionStatus::kNotRun: return "not_run";
    case ConversionStatus::kOk: return "ok";
    case ConversionStatus::kEmpty: return "empty";
    case ConversionStatus::kDegenerate: return "degenerate";
    case ConversionStatus::kInvalidOptions: return "invalid_options";
  }
  return "unknown";
}

std::string ToString(DdStatus status) {
  switch (status) {
    case DdStatus::kNotRun: return "not_run";
    case DdStatus::kOk: return "ok";
    case DdStatus::kTooManyRays: return "too_many_rays";
    case DdStatus::kInvalidOptions: return "invalid_options";
  }
  return "unknown";
}

bool DdOptions::Validate(std::string* why) const {
  if (!(std::isfinite(relative_tolerance) && relative_tolerance >= 0.0 && relative_tolerance < 1e-2)) {
    if (why) *why = "relative_tolerance must be finite and in [0, 1e-2)";
    return false;
  }
  if (max_rays < 1) {
    if (why) *why = "max_rays must be >= 1";
    return false;
  }
  return true;
}

bool OuterOptions::Validate(std::string* why) const {
  if (!(std::isfinite(relative_tolerance) && relative_tolerance >= 0.0 && relative_tolerance < 1e-2)) {
    if (why) *why = "relative_tolerance must be finite and in [0, 1e-2)";
    return false;
  }
  if (!(std::isfinite(length_scale) && length_scale >= 0.0)) {
    if (why) *why = "length_scale must be finite and >= 0";
    return false;
  }
  return true;
}

std::string ToString(PointLocation location) {
  switch (location) {
    case PointLocation::kInside: return "inside";
    case PointLocation::kOnBoundary: return "on_boundary";
    case PointLocation::kOutside: return "outside";
  }
  return "unknown";
}

bool HullOptions::Validate(std::string* why) const {
  if (!(std::isfinite(relative_tolerance) && relative_tolerance >= 0.0 && relative_tolerance < 1e-2)) {
    if (why) *why = "relative_tolerance must be finite and in [0, 1e-2)";
    return false;
  }
  if (!(std::isfinite(length_scale) && length_scale >= 0.0)) {
    if (why) *why = "length_scale must be finite and >= 0";
    return false;
  }
  return true;
}

}  // namespace polystance::geometry
