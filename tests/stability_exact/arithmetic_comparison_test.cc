// One body, both arithmetics (issue 4 item 7; spec/exact_polyhedron.md EXP-003, spec/projection.md
// RPH-001, RPH-003, RPH-004): each test computes the robust polyhedron through an adapter that is
// either the floating path or the exact one and checks the same closed forms and invariances.
#include <gtest/gtest.h>

#include <cmath>

#include "polystance/stability/robust_polyhedron.h"
#include "polystance/stability_exact/exact_polyhedron.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using testing::FlatSquare;

enum class Arithmetic { kDouble, kExact };

struct Computed {
  ProjectionStatus status = ProjectionStatus::kNotRun;
  geometry::Polytope3d inner, outer;
  double inner_volume = 0.0, outer_volume = 0.0;
};

Computed Compute(Arithmetic arithmetic, const Scenario& s, double precision) {
  Computed c;
  if (arithmetic == Arithmetic::kDouble) {
    RobustPolyhedronOptions o;
    o.projection.precision = precision;
    const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, o);
    c = {r.status(), r.projection.inner, r.projection.outer, r.projection.inner_volume, r.projection.outer_volume};
  } else {
    ExactPolyhedronOptions o;
    o.projection.precision = precision;
    const ExactPolyhedron r = ComputeExactPolyhedron(s, 0, o);
    c = {r.status, r.inner.rounded, r.outer.rounded, r.inner.volume_value, r.outer.volume_value};
  }
  return c;
}

class BothArithmetics : public ::testing::TestWithParam<Arithmetic> {};

const Vec3 kLo(-1, -1, 0.2), kHi(1, 1, 1.2);
const double kK = 0.5 / 9.81;

double ClosedFormVolume(double h) {
  return 4.0 / (3.0 * kK) * (std::pow(h - kK * 0.2, 3) - std::pow(h - kK * 1.2, 3));
}

TEST_P(BothArithmetics, RPH_001_EXP_003_FlatSquareClosedForm) {
  const Computed c = Compute(GetParam(), FlatSquare(0.1, 10.0, 0.5, kLo, kHi), 0.0);
  ASSERT_EQ(c.status, ProjectionStatus::kOk);
  ASSERT_EQ(c.inner.vertices.size(), 8u);
  for (const auto& v : c.inner.vertices) {
    EXPECT_NEAR(std::abs(v.x), 0.1 - kK * v.z, 1e-9);
    EXPECT_NEAR(std::abs(v.y), 0.1 - kK * v.z, 1e-9);
  }
  EXPECT_NEAR(c.inner_volume, ClosedFormVolume(0.1), 1e-9);
  EXPECT_NEAR(c.outer_volume, ClosedFormVolume(0.1), 1e-9);
}

TEST_P(BothArithmetics, RPH_004_EXP_003_TranslationMovesThePolyhedron) {
  const Vec3 t(0.25, -0.5, 0.125);
  Scenario moved = FlatSquare(0.1, 10.0, 0.5, kLo + t, kHi + t);
  for (auto& contact : moved.stances[0].contacts)
    contact = Contact::Point(contact.name(), contact.position() + t, Mat3::Identity(), 10.0);
  const Computed a = Compute(GetParam(), FlatSquare(0.1, 10.0, 0.5, kLo, kHi), 0.0);
  const Computed b = Compute(GetParam(), moved, 0.0);
  ASSERT_EQ(a.status, ProjectionStatus::kOk);
  ASSERT_EQ(b.status, ProjectionStatus::kOk);
  EXPECT_NEAR(a.inner_volume, b.inner_volume, 1e-9);
  ASSERT_EQ(a.inner.vertices.size(), b.inner.vertices.size());
  for (const auto& v : a.inner.vertices) {
    double nearest = INFINITY;
    for (const auto& w : b.inner.vertices)
      nearest = std::min(nearest, (geometry::ToEigen(v) + t - geometry::ToEigen(w)).norm());
    EXPECT_LE(nearest, 1e-9);
  }
}

TEST_P(BothArithmetics, RPH_003_EXP_004_HardInputs) {
  {  // G = {0}: the vertical prism over the support square, cut by the box.
    Scenario s = FlatSquare(0.1, 0.5, 0.5, kLo, kHi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    const Computed c = Compute(GetParam(), s, 0.0);
    ASSERT_EQ(c.status, ProjectionStatus::kOk);
    EXPECT_NEAR(c.inner_volume, 0.04, 1e-9);
  }
  // A box that excludes every robust point; zero friction with lateral accelerations.
  EXPECT_EQ(Compute(GetParam(), FlatSquare(0.1, 10.0, 0.5, Vec3(0.5, 0.5, 0.2), Vec3(1, 1, 1.2)), 1e-3).status,
            ProjectionStatus::kEmpty);
  EXPECT_EQ(Compute(GetParam(), FlatSquare(0.1, 0.0, 0.5, kLo, kHi), 1e-3).status, ProjectionStatus::kEmpty);
}

INSTANTIATE_TEST_SUITE_P(Arithmetics, BothArithmetics, ::testing::Values(Arithmetic::kDouble, Arithmetic::kExact),
                         [](const ::testing::TestParamInfo<Arithmetic>& param_info) {
                           return param_info.param == Arithmetic::kDouble ? "double" : "exact";
                         });

}  // namespace
}  // namespace polystance
