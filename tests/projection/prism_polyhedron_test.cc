// The prism decomposition of the robust polyhedron (spec/projection.md PRM-*, RPH-006): closed
// form, stated outcomes, agreement with the recursive projection and with membership.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polystance/stability/prism_polyhedron.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::FlatSquare;
using testing::Sample;

RobustPolyhedronOptions Prisms(double precision) {
  RobustPolyhedronOptions o;
  o.method = PolyhedronMethod::kPrisms;
  o.projection.precision = precision;
  return o;
}

double MaxViolation(const geometry::Polytope3d& p, const Vec3& c) {
  double worst = -INFINITY;
  for (const auto& h : p.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, geometry::FromEigen<double>(c)) - h.offset);
  return worst;
}

double FlatSquareVolume(double h, double k, double z0, double z1) {
  return 4.0 / (3.0 * k) * (std::pow(h - k * z0, 3) - std::pow(h - k * z1, 3));
}

TEST(PrismPolyhedron, PRM_001_RPH_006_FlatSquareMatchesTheClosedForm) {
  // P = {c : |c_x| ≤ h − k c_z, |c_y| ≤ h − k c_z}, k = a/|g| (RPH-001), by the prism method.
  const double h = 0.1, a = 0.5, k = a / 9.81, z0 = 0.2, z1 = 1.2;
  const Scenario s = FlatSquare(h, 10.0, a, Vec3(-1, -1, z0), Vec3(1, 1, z1));
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, Prisms(0.0));
  EXPECT_STREQ(ToString(PolyhedronMethod::kPrisms), "prisms");
  ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  EXPECT_TRUE(r.projection.support_points.empty());
  for (double z : {z0, z1})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const Vec3 e(sx * (h - k * z), sy * (h - k * z), z);
        double nearest = INFINITY;
        for (const auto& v : r.projection.inner.vertices) nearest = std::min(nearest, (geometry::ToEigen(v) - e).norm());
        EXPECT_LE(nearest, 1e-7) << e.transpose();
      }
  EXPECT_NEAR(r.projection.inner_volume, FlatSquareVolume(h, k, z0, z1), 1e-8);
  EXPECT_NEAR(r.projection.outer_volume, FlatSquareVolume(h, k, z0, z1), 1e-8);
}

TEST(PrismPolyhedron, PRM_001_PRM_002_GapBoundPrecisionAndDeterminism) {
  const Scenario s = Sample("wall_push");
  for (double precision : {1e-2, 1e-3}) {
    const PrismPolyhedron p = ComputePrismPolyhedron(s, 0, Prisms(precision));
    const auto& r = p.polyhedron.projection;
    ASSERT_EQ(r.status, ProjectionStatus::kOk) << r.message;
    EXPECT_LE(r.gap_volume, precision);
    EXPECT_GE(r.gap_volume, -1e-9);
    EXPECT_EQ(p.shadows.size(), 6u);
    for (const auto& shadow : p.shadows) {
      EXPECT_GE(shadow.points.size(), 3u);
      EXPECT_NEAR(shadow.axis.norm(), 1.0, 1e-12);
      EXPECT_NEAR(shadow.axis.dot(shadow.e1), 0.0, 1e-12);
      // Support values are those of the points (h(d) = dᵀp) and the points are counter-clockwise.
      for (std::size_t k = 0; k < shadow.points.size(); ++k) {
        EXPECT_NEAR(shadow.directions[k].dot(shadow.points[k]), shadow.values[k], 1e-9);
        const Eigen::Vector2d& d0 = shadow.directions[k];
        const Eigen::Vector2d& d1 = shadow.directions[(k + 1) % shadow.points.size()];
        EXPECT_GT(d0.x() * d1.y() - d0.y() * d1.x(), 0.0);
      }
    }
    const PrismPolyhedron again = ComputePrismPolyhedron(s, 0, Prisms(precision));
    EXPECT_EQ(again.polyhedron.projection.inner.vertices.size(), r.inner.vertices.size());
    EXPECT_EQ(again.polyhedron.projection.support_queries, r.support_queries);
    EXPECT_EQ(again.polyhedron.projection.inner_volume, r.inner_volume);
  }
  RobustPolyhedronOptions bad = Prisms(-1.0);
  EXPECT_EQ(ComputeRobustPolyhedron(s, 0, bad).status(), ProjectionStatus::kInvalidOptions);
  RobustPolyhedronOptions capped = Prisms(0.0);
  capped.projection.max_iterations = 5;
  const auto r = ComputeRobustPolyhedron(s, 0, capped);
  EXPECT_EQ(r.status(), ProjectionStatus::kIterationLimit);
  EXPECT_EQ(r.projection.iterations, 5);
  EXPECT_THROW(ComputePrismPolyhedron(s, 7, Prisms(1e-3)), std::out_of_range);
}

TEST(PrismPolyhedron, PRM_002_HardInputsGiveTheirStatedOutcomes) {
  const Vec3 lo(-1, -1, 0.2), hi(1, 1, 1.2);
  {  // G = {0}: the vertical prism over the support square, cut by the box.
    Scenario s = FlatSquare(0.1, 0.5, 0.5, lo, hi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    const auto r = ComputeRobustPolyhedron(s, 0, Prisms(0.0));
    ASSERT_EQ(r.status(), ProjectionStatus::kOk);
    EXPECT_NEAR(r.projection.inner_volume, 0.04 * 1.0, 1e-9);
  }
  // Zero friction with lateral accelerations, a single point contact, a box that excludes every
  // robust point: empty.
  EXPECT_EQ(ComputeRobustPolyhedron(FlatSquare(0.1, 0.0, 0.5, lo, hi), 0, Prisms(0.0)).status(), ProjectionStatus::kEmpty);
  {
    Scenario s = FlatSquare(0.1, 1.0, 0.5, lo, hi);
    s.stances[0].contacts.erase(s.stances[0].contacts.begin() + 1, s.stances[0].contacts.end());
    EXPECT_EQ(ComputeRobustPolyhedron(s, 0, Prisms(0.0)).status(), ProjectionStatus::kEmpty);
  }
  EXPECT_EQ(ComputeRobustPolyhedron(FlatSquare(0.1, 10.0, 0.5, Vec3(0.5, 0.5, 0.2), Vec3(1, 1, 1.2)), 0, Prisms(0.0)).status(),
            ProjectionStatus::kEmpty);
  {  // collinear contacts with G = {0}: a vertical rectangle, no interior.
    Scenario s = FlatSquare(0.1, 1.0, 0.5, lo, hi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    s.stances[0].contacts = {Contact::Point("a", Vec3(-0.1, 0, 0), Mat3::Identity(), 1.0),
                             Contact::Point("b", Vec3(0.1, 0, 0), Mat3::Identity(), 1.0)};
    const auto r = ComputeRobustPolyhedron(s, 0, Prisms(0.0));
    EXPECT_EQ(r.status(), ProjectionStatus::kDegenerate) << r.projection.message;
    EXPECT_EQ(r.projection.affine_dimension, 2);
  }
  for (double scale : {1e-6, 1e6}) {  // length scales: P scales with the contacts and the box
    const Scenario s = FlatSquare(0.1 * scale, 10.0, 0.5, scale * lo, scale * hi);
    const auto r = ComputeRobustPolyhedron(s, 0, Prisms(0.0));
    ASSERT_EQ(r.status(), ProjectionStatus::kOk) << scale << " " << r.projection.message;
    const double volume = FlatSquareVolume(0.1, 0.5 / 9.81, 0.2, 1.2);
    EXPECT_NEAR(r.projection.inner_volume / std::pow(scale, 3), volume, 1e-6 * volume) << scale;
  }
}

TEST(PrismPolyhedron, PRM_003_AgreesWithTheProjectionAndWithMembership) {
  std::mt19937 rng(5);
  for (const std::string name : {"ridge", "stairs_handrail", "wall_push"}) {
    const Scenario s = Sample(name);
    for (std::size_t i = 0; i < s.stances.size(); i += 4) {
      const double precision = 1e-3;
      RobustPolyhedronOptions projection_options;
      projection_options.projection.precision = precision;
      const RobustPolyhedron proj = ComputeRobustPolyhedron(s, i, projection_options);
      const RobustPolyhedron prism = ComputeRobustPolyhedron(s, i, Prisms(precision));
      ASSERT_EQ(proj.status(), ProjectionStatus::kOk) << name << " " << i;
      ASSERT_EQ(prism.status(), ProjectionStatus::kOk) << name << " " << i << " " << prism.projection.message;
      EXPECT_LE(prism.projection.gap_volume, precision);
      const double length = (s.com_box.max() - s.com_box.min()).norm();
      for (const auto& v : prism.projection.inner.vertices)
        EXPECT_LE(MaxViolation(proj.projection.outer, geometry::ToEigen(v)), 1e-7 * length) << name << " " << i;
      for (const auto& v : proj.projection.inner.vertices)
        EXPECT_LE(MaxViolation(prism.projection.outer, geometry::ToEigen(v)), 1e-7 * length) << name << " " << i;
      // Inner vertices (moved slightly towards the centroid) are robust; points beyond an outer
      // facet are not.
      RobustLp lp(RobustModel(s, s.stances[i]));
      Vec3 centroid = Vec3::Zero();
      for (const auto& v : prism.projection.inner.vertices) centroid += geometry::ToEigen(v);
      centroid /= static_cast<double>(prism.projection.inner.vertices.size());
      for (const auto& v : prism.projection.inner.vertices) {
        const Vec3 c = geometry::ToEigen(v) + 1e-6 * length * (centroid - geometry::ToEigen(v)).normalized();
        const auto check = lp.Check(c, false);
        EXPECT_TRUE(check.robust) << name << " " << i << " vertex " << c.transpose();
        EXPECT_TRUE(check.witness_check.ok(1e-9));
      }
      std::uniform_real_distribution<double> u(0, 1);
      int outside = 0;
      for (int trial = 0; trial < 300 && outside < 15; ++trial) {
        const Vec3 c = s.com_box.min() + (s.com_box.max() - s.com_box.min()).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
        if (MaxViolation(prism.projection.outer, c) > 1e-3 * length) {
          EXPECT_FALSE(lp.Check(c, false).robust) << name << " " << i << " c " << c.transpose();
          ++outside;
        }
      }
    }
  }
}

}  // namespace
}  // namespace polystance
