// The core model API (spec/core.md MOD-*, SCN-008, SCN-009, SCN-014).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "polystance/core/acceleration_polytope.h"
#include "polystance/core/com_box.h"
#include "polystance/core/contact.h"
#include "polystance/core/scenario.h"
#include "polystance/testing/expect_invalid_argument.h"

namespace polystance {
namespace {

using testing::ExpectInvalidArgument;

const Mat3 kIdentity = Mat3::Identity();

TEST(Contact, MOD_001_FactoriesRejectBadArgumentsNamingThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalidArgument([] { Contact::Point("", Vec3::Zero(), kIdentity, 0.5); }, "name");
  ExpectInvalidArgument([&] { Contact::Point("c", Vec3(0, nan, 0), kIdentity, 0.5); }, "position");
  ExpectInvalidArgument([] { Contact::Point("c", Vec3::Zero(), 2.0 * kIdentity, 0.5); }, "frame");
  ExpectInvalidArgument([] { Contact::Point("c", Vec3::Zero(), kIdentity, -0.1); }, "friction");
  ExpectInvalidArgument([] { Contact::Point("c", Vec3::Zero(), kIdentity, 0.5, {-1.0, 10.0}); }, "fmin");
  ExpectInvalidArgument([] { Contact::Point("c", Vec3::Zero(), kIdentity, 0.5, {5.0, 5.0}); }, "fmax");
  ExpectInvalidArgument([] { Contact::Surface("c", Vec3::Zero(), kIdentity, {0.1, 0.0}, 0.5); }, "half_extents");
  ExpectInvalidArgument([] { AccelerationPolytope({}); }, "vertices");
  ExpectInvalidArgument([&] { AccelerationPolytope({Vec3::Zero(), Vec3(nan, 0, 0)}); }, "vertices[1]");
  ExpectInvalidArgument([] { ComBox(Vec3::Zero(), Vec3(1, 0, 1)); }, "max");
  Mat3 reflection = kIdentity;
  reflection(2, 2) = -1.0;
  ExpectInvalidArgument([&] { Contact::Bilateral("c", Vec3::Zero(), reflection, 0.5); }, "frame");
  EXPECT_NO_THROW(Contact::Point("c", Vec3::Zero(), kIdentity, 0.0));  // μ = 0 is allowed
}

TEST(Contact, MOD_002_SCN_014_SurfaceExpandsToFourCornersWithBounds) {
  const Mat3 frame = FrameFromNormal(Vec3(0, 0, 1));
  const Contact foot = Contact::Surface("foot", Vec3(1, 2, 0), frame, {0.115, 0.07}, 0.7, {5.0, 400.0});
  const auto corners = foot.UnilateralPoints();
  ASSERT_EQ(corners.size(), 4u);
  const double expected[4][2] = {{-0.115, -0.07}, {0.115, -0.07}, {0.115, 0.07}, {-0.115, 0.07}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((corners[i].position - Vec3(1 + expected[i][0], 2 + expected[i][1], 0)).norm(), 0.0, 1e-15) << i;
    EXPECT_TRUE(corners[i].normal().isApprox(Vec3::UnitZ()));
    EXPECT_EQ(corners[i].friction, 0.7);
    EXPECT_EQ(corners[i].bounds, (NormalForceBounds{5.0, 400.0}));
  }
}

TEST(Contact, MOD_002_SCN_014_BilateralIsTwoOpposedUnilateralPoints) {
  const Mat3 frame = FrameFromNormal(Vec3(-0.6, 0, 0.8));
  const Contact grasp = Contact::Bilateral("grasp", Vec3(0.3, -0.45, 1.1), frame, 1.0, {0.0, 250.0});
  const auto points = grasp.UnilateralPoints();
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].position, points[1].position);
  EXPECT_TRUE(points[0].normal().isApprox(-points[1].normal()));
  EXPECT_TRUE(IsRotation(points[0].frame));
  EXPECT_TRUE(IsRotation(points[1].frame));
  EXPECT_EQ(points[1].bounds.max, 250.0);
  const Contact point = Contact::Point("p", Vec3::Zero(), frame, 0.3);
  EXPECT_EQ(point.UnilateralPoints().size(), 1u);
}

TEST(ContactFrame, SCN_008_FrameFromNormalFollowsWorldXThenWorldY) {
  // Inclined normal: x is the normalised projection of world x on the plane.
  const Vec3 n = Vec3(0, -0.866, 0.5).normalized();
  const Mat3 frame = FrameFromNormal(Vec3(0, -0.866, 0.5) * 3.0);  // not unit: normalised
  EXPECT_TRUE(IsRotation(frame, 1e-12));
  EXPECT_TRUE(frame.col(2).isApprox(n));
  EXPECT_TRUE(frame.col(0).isApprox(Vec3::UnitX()));
  // Normal parallel to world x: world y is projected instead.
  const Mat3 wall = FrameFromNormal(Vec3(-2, 0, 0));
  EXPECT_TRUE(IsRotation(wall, 1e-12));
  EXPECT_TRUE(wall.col(0).isApprox(Vec3::UnitY()));
  EXPECT_TRUE(wall.col(2).isApprox(-Vec3::UnitX()));
  ExpectInvalidArgument([] { FrameFromNormal(Vec3::Zero()); }, "normal");
}

TEST(ContactFrame, SCN_009_IsRotationTolerance) {
  Mat3 r = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_TRUE(IsRotation(r));
  r(0, 1) += 1e-7;
  EXPECT_FALSE(IsRotation(r));
  EXPECT_FALSE(IsRotation(-Mat3::Identity()));  // det −1
}

TEST(AccelerationPolytope, MOD_003_AffineDimension) {
  EXPECT_EQ(AccelerationPolytope({Vec3(1, 2, 3)}).AffineDimension(), 0);
  EXPECT_EQ(AccelerationPolytope({Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0.5, 0, 0)}).AffineDimension(), 1);
  EXPECT_EQ(AccelerationPolytope({Vec3(.5, 0, 0), Vec3(-.5, 0, 0), Vec3(0, .5, 0), Vec3(0, -.5, 0)}).AffineDimension(), 2);
  EXPECT_EQ(AccelerationPolytope({Vec3(.5, 0, 0), Vec3(-.5, 0, 0), Vec3(0, .5, 0), Vec3(0, 0, .5)}).AffineDimension(), 3);
  // Duplicates do not add dimension; a tiny offset below the tolerance does not either.
  EXPECT_EQ(AccelerationPolytope({Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-12)}).AffineDimension(), 0);
}

TEST(ComBox, MOD_004_ContainsWithMargin) {
  const ComBox box(Vec3(-1, -1, 0), Vec3(1, 1, 2));
  EXPECT_TRUE(box.Contains(Vec3(0, 0, 1)));
  EXPECT_TRUE(box.Contains(Vec3(1, -1, 2)));  // the boundary is inside
  EXPECT_FALSE(box.Contains(Vec3(1.01, 0, 1)));
  EXPECT_TRUE(box.Contains(Vec3(1.01, 0, 1), 0.02));
  EXPECT_FALSE(box.Contains(Vec3(0.5, 0, 1), -0.6));
  EXPECT_EQ(box.Center(), Vec3(0, 0, 1));
}

TEST(Scenario, MOD_005_StanceOverridesAccelerationPolytope) {
  Scenario s;
  s.acceleration_polytope = AccelerationPolytope({Vec3(0, 0, 0)});
  Stance plain{"a", {Contact::Point("p", Vec3::Zero(), kIdentity, 0.5)}, StanceAction::kInitial, std::nullopt};
  Stance own = plain;
  own.name = "b";
  own.action = StanceAction::kAdd;
  own.acceleration_polytope = AccelerationPolytope({Vec3(1, 0, 0), Vec3(-1, 0, 0)});
  s.stances = {plain, own};
  EXPECT_EQ(s.AccelerationPolytopeOf(0).vertices().size(), 1u);
  EXPECT_EQ(s.AccelerationPolytopeOf(1).vertices().size(), 2u);
  EXPECT_THROW(s.AccelerationPolytopeOf(2), std::out_of_range);
  EXPECT_EQ(s.FindStance("b"), std::optional<std::size_t>(1));
  EXPECT_EQ(s.FindStance("zzz"), std::nullopt);
}

}  // namespace
}  // namespace polystance
