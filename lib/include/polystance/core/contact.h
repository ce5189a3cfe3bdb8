#pragma once
/// \file Contacts: point, surface (rectangle, 4 corners) and bilateral (two opposed unilateral
/// contacts at one point), and the unilateral contact points they expand to.

#include <limits>
#include <string>
#include <vector>

#include "polystance/core/types.h"

namespace polystance {

enum class ContactType { kPoint, kSurface, kBilateral };

/// Normal-force bounds fmin ≤ nᵀf ≤ fmax [N], per unilateral contact point.
struct NormalForceBounds {
  double min = 0.0;                                         ///< fmin ≥ 0
  double max = std::numeric_limits<double>::infinity();     ///< fmax > fmin (+inf: unbounded)
  bool operator==(const NormalForceBounds&) const = default;
};

/// A unilateral contact point: force f with ‖f_t‖ ≤ μ nᵀf and fmin ≤ nᵀf ≤ fmax.
/// `frame` columns are (t_x, t_y, n): the linearized cone's generators are laid out in it.
struct ContactPoint {
  Vec3 position = Vec3::Zero();  ///< [m], world frame
  Mat3 frame = Mat3::Identity(); ///< orthonormal, det +1, third column the inward normal n
  double friction = 0.0;         ///< μ ≥ 0
  NormalForceBounds bounds;
  Vec3 normal() const { return frame.col(2); }
};

/// The frame used when only a normal is given (SCN-008): local x is the projection of world x on
/// the contact plane, or of world y when world x is parallel to the normal (projection norm ≤ 1e-6).
/// Throws std::invalid_argument when `normal` is not finite or has norm ≤ 1e-12.
Mat3 FrameFromNormal(const Vec3& normal);

/// True when `rotation` is orthonormal (‖RᵀR − I‖_max ≤ tol) with det +1 ± tol.
bool IsRotation(const Mat3& rotation, double tol = 1e-9);

/// A contact of the robot with the environment, as written in a scenario.
class Contact {
 public:
  /// All factories validate their arguments and throw std::invalid_argument naming the argument.
  static Contact Point(std::string name, const Vec3& position, const Mat3& frame, double friction,
                       NormalForceBounds bounds = {});
  /// A rectangle centred at `position` with half sizes (hx, hy) along the frame's x, y columns.
  static Contact Surface(std::string name, const Vec3& position, const Mat3& frame,
                         const Eigen::Vector2d& half_extents, double friction,
                         NormalForceBounds bounds = {});
  /// Two opposed unilateral contacts at `position` with normals ±n, each with μ and the bounds.
  static Contact Bilateral(std::string name, const Vec3& position, const Mat3& frame,
                           double friction, NormalForceBounds bounds = {});

  const std::string& name() const { return name_; }
  ContactType type() const { return type_; }
  const Vec3& position() const { return position_; }
  const Mat3& frame() const { return frame_; }
  Vec3 normal() const { return frame_.col(2); }
  const Eigen::Vector2d& half_extents() const { return half_extents_; }  ///< zero unless surface
  double friction() const { return friction_; }
  const NormalForceBounds& bounds() const { return bounds_; }

  /// The unilateral points this contact stands for (SCN-011, SCN-014): 1 for a point, the 4
  /// corners p ± hx t_x ± hy t_y of a surface (order −−, +−, ++, −+), 2 for a bilateral contact
  /// (normal n, then −n with frame (t_x, −t_y, −n)). Bounds apply to each point.
  std::vector<ContactPoint> UnilateralPoints() const;

  bool operator==(const Contact&) const = default;

 private:
  Contact() = default;
  std::string name_;
  ContactType type_ = ContactType::kPoint;
  Vec3 position_ = Vec3::Zero();
  Mat3 frame_ = Mat3::Identity();
  Eigen::Vector2d half_extents_ = Eigen::Vector2d::Zero();
  double friction_ = 0.0;
  NormalForceBounds bounds_;
};

const char* ToString(ContactType type);

}  // namespace polystance
