// The core model: contacts, G, the CoM box, stances, scenarios (spec/core.md, MOD-*).
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "polystance/core/acceleration_polytope.h"
#include "polystance/core/com_box.h"
#include "polystance/core/contact.h"
#include "polystance/core/scenario.h"
#include "polystance/core/stance.h"

namespace polystance {
namespace {

void Require(bool condition, const std::string& argument, const std::string& reason) {
  if (!condition) throw std::invalid_argument(argument + ": " + reason);
}

void CheckCommon(const std::string& name, const Vec3& position, const Mat3& frame, double friction,
                 const NormalForceBounds& bounds) {
  Require(!name.empty(), "name", "must be a non-empty string");
  Require(position.allFinite(), "position", "must be a finite 3-vector");
  Require(frame.allFinite() && IsRotation(frame), "frame", "must be a rotation (orthonormal, det +1)");
  Require(std::isfinite(friction) && friction >= 0.0, "friction", "must be a finite number >= 0");
  Require(std::isfinite(bounds.min) && bounds.min >= 0.0, "fmin", "must be a finite number >= 0");
  Require(!std::isnan(bounds.max) && bounds.max > bounds.min, "fmax", "must be > fmin");
}

}  // namespace

Mat3 FrameFromNormal(const Vec3& normal) {
  Require(normal.allFinite() && normal.norm() > 1e-12, "normal", "must be a non-zero finite 3-vector");
  const Vec3 n = normal.normalized();
  Vec3 x = Vec3::UnitX() - n.x() * n;  // projection of world x on the contact plane
  if (x.norm() <= 1e-6) x = Vec3::UnitY() - n.y() * n;
  x.normalize();
  Mat3 frame;
  frame.col(0) = x;
  frame.col(1) = n.cross(x);
  frame.col(2) = n;
  return frame;
}

bool IsRotation(const Mat3& rotation, double tol) {
  if (!rotation.allFinite()) return false;
  const double orthonormality = (rotation.transpose() * rotation - Mat3::Identity()).cwiseAbs().maxCoeff();
  return orthonormality <= tol && std::abs(rotation.determinant() - 1.0) <= tol;
}

Contact Contact::Point(std::string name, const Vec3& position, const Mat3& frame, double friction,
                       NormalForceBounds bounds) {
  CheckCommon(name, position, frame, friction, bounds);
  Contact c;
  c.name_ = std::move(name);
  c.type_ = ContactType::kPoint;
  c.position_ = position;
  c.frame_ = frame;
  c.friction_ = friction;
  c.bounds_ = bounds;
  return c;
}

Contact Contact::Surface(std::string name, const Vec3& position, const Mat3& frame,
                         const Eigen::Vector2d& half_extents, double friction, NormalForceBounds bounds) {
  Require(half_extents.allFinite() && (half_extents.array() > 0.0).all(), "half_extents",
          "must be two finite numbers > 0");
  Contact c = Point(std::move(name), position, frame, friction, bounds);
  c.type_ = ContactType::kSurface;
  c.half_extents_ = half_extents;
  return c;
}

Contact Contact::Bilateral(std::string name, const Vec3& position, const Mat3& frame, double friction,
                           NormalForceBounds bounds) {
  Contact c = Point(std::move(name), position, frame, friction, bounds);
  c.type_ = ContactType::kBilateral;
  return c;
}

std::vector<ContactPoint> Contact::UnilateralPoints() const {
  std::vector<ContactPoint> points;
  ContactPoint base{position_, frame_, friction_, bounds_};
  switch (type_) {
    case ContactType::kPoint:
      points.push_back(base);
      break;
    case ContactType::kSurface: {
      const Vec3 tx = frame_.col(0) * half_extents_.x();
      const Vec3 ty = frame_.col(1) * half_extents_.y();
      for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        ContactPoint corner = base;
        corner.position = position_ + sx * tx + sy * ty;
        points.push_back(corner);
      }
      break;
    }
    case ContactType::kBilateral: {
      points.push_back(base);
      ContactPoint opposed = base;
      opposed.frame.col(1) = -frame_.col(1);
      opposed.frame.col(2) = -frame_.col(2);
      points.push_back(opposed);
      break;
    }
  }
  return points;
}

const char* ToString(ContactType type) {
  switch (type) {
    case ContactType::kPoint: return "point";
    case ContactType::kSurface: return "surface";
    case ContactType::kBilateral: return "bilateral";
  }
  return "unknown";
}

AccelerationPolytope::AccelerationPolytope(std::vector<Vec3> vertices) : vertices_(std::move(vertices)) {
  Require(!vertices_.empty(), "vertices", "must hold at least one vertex");
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    Require(vertices_[i].allFinite(), "vertices[" + std::to_string(i) + "]", "must be a finite 3-vector");
}

int AccelerationPolytope::AffineDimension(double tol) const {
  if (vertices_.size() < 2) return 0;
  Eigen::MatrixXd differences(3, vertices_.size() - 1);
  double scale = 1.0;
  for (const Vec3& v : vertices_) scale = std::max(scale, v.norm());
  for (std::size_t i = 1; i < vertices_.size(); ++i) differences.col(i - 1) = vertices_[i] - vertices_[0];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(differences);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s[i] > tol * scale ? 1 : 0;
  return rank;
}

ComBox::ComBox(const Vec3& min, const Vec3& max) : min_(min), max_(max) {
  Require(min.allFinite(), "min", "must be a finite 3-vector");
  Require(max.allFinite(), "max", "must be a finite 3-vector");
  Require((min.array() < max.array()).all(), "max", "must be > min componentwise");
}

bool ComBox::Contains(const Vec3& c, double margin) const {
  return (c.array() >= min_.array() - margin).all() && (c.array() <= max_.array() + margin).all();
}

std::vector<ContactPoint> Stance::UnilateralPoints() const {
  std::vector<ContactPoint> points;
  for (const Contact& contact : contacts) {
    auto more = contact.UnilateralPoints();
    points.insert(points.end(), more.begin(), more.end());
  }
  return points;
}

const Contact* Stance::FindContact(const std::string& contact_name) const {
  for (const Contact& contact : contacts)
    if (contact.name() == contact_name) return &contact;
  return nullptr;
}

const char* ToString(StanceAction action) {
  switch (action) {
    case StanceAction::kInitial: return "initial";
    case StanceAction::kAdd: return "add";
    case StanceAction::kRemove: return "remove";
  }
  return "unknown";
}

const AccelerationPolytope& Scenario::AccelerationPolytopeOf(std::size_t stance_index) const {
  if (stance_index >= stances.size())
    throw std::out_of_range("stance_index " + std::to_string(stance_index) + " >= " + std::to_string(stances.size()));
  const auto& override_polytope = stances[stance_index].acceleration_polytope;
  return override_polytope ? *override_polytope : acceleration_polytope;
}

std::optional<std::size_t> Scenario::FindStance(const std::string& stance_name) const {
  for (std::size_t i = 0; i < stances.size(); ++i)
    if (stances[i].name == stance_name) return i;
  return std::nullopt;
}

}  // namespace polystance
