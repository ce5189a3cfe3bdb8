#pragma once
/// \file Basic vector types and the input-problem record shared by every module.

#include <Eigen/Dense>
#include <string>

namespace polystance {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// One problem found in user input: where (a JSON path such as `stances[2].contacts[0].normal`,
/// or a named argument) and why. Printed as `path: reason`.
struct InputProblem {
  std::string path;
  std::string reason;
  std::string ToString() const { return path + ": " + reason; }
  bool operator==(const InputProblem&) const = default;
};

}  // namespace polystance
