// The robust CoM polyhedron: closed form, membership, hard inputs, invariances (spec/projection.md RPH-*).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/lp/certificates.h"
#include "polystance/stability/robust_lp.h"
#include "polystance/stability/robust_polyhedron.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

using geometry::Vec3d;

using testing::FlatSquare;
using testing::Sample;

RobustPolyhedronOptions Exact() {
  RobustPolyhedronOptions o;
  o.projection.precision = 0.0;  // until every facet is final
  return o;
}

double MaxViolation(const geometry::Polytope3d& p, const Vec3& c) {
  double worst = -INFINITY;
  for (const auto& h : p.halfspaces) worst = std::max(worst, geometry::Dot(h.normal, geometry::FromEigen<double>(c)) - h.offset);
  return worst;
}

// A scenario of tests/data/regressions/ (a random set that once failed, kept as data).
Scenario Regression(const std::string& name) {
  const auto loaded = LoadScenarioFromFile(std::string(POLYSTANCE_SOURCE_DIR) + "/tests/data/regressions/" + name + ".json");
  if (!loaded.ok()) throw std::runtime_error(name + ": " + loaded.ProblemReport());
  return *loaded.scenario;
}

TEST(RobustPolyhedron, RPH_001_FlatSquareMatchesTheClosedForm) {
  // P = {c : |c_x| ≤ h − k c_z, |c_y| ≤ h − k c_z}, k = a/|g| (spec RPH-001), cut by the box.
  const double h = 0.1, a = 0.5, k = a / 9.81, z0 = 0.2, z1 = 1.2;
  const Scenario s = FlatSquare(h, 10.0, a, Vec3(-1, -1, z0), Vec3(1, 1, z1));
  const RobustPolyhedron r = ComputeRobustPolyhedron(s, 0, Exact());
  ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  ASSERT_EQ(r.projection.inner.vertices.size(), 8u);
  std::vector<Vec3> expected;
  for (double z : {z0, z1})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) expected.push_back(Vec3(sx * (h - k * z), sy * (h - k * z), z));
  for (const Vec3& e : expected) {
    double nearest = INFINITY;
    for (const auto& v : r.projection.inner.vertices) nearest = std::min(nearest, (geometry::ToEigen(v) - e).norm());
    EXPECT_LE(nearest, 1e-7) << e.transpose();
  }
  const double volume = 4.0 / (3.0 * k) * (std::pow(h - k * z0, 3) - std::pow(h - k * z1, 3));
  EXPECT_NEAR(r.projection.inner_volume, volume, 1e-8);
  EXPECT_NEAR(r.projection.outer_volume, volume, 1e-8);
  // The sample flat_square is this case.
  const RobustPolyhedron sample = ComputeRobustPolyhedron(Sample("flat_square"), 0, Exact());
  EXPECT_NEAR(sample.projection.inner_volume, volume, 1e-8);
}

TEST(RobustPolyhedron, RPH_002_MembershipAgreesWithInnerAndOuter) {
  std::mt19937 rng(11);
  for (const std::string name : {"ridge", "stairs_handrail", "wall_push"}) {
    const Scenario s = Sample(name);
    for (std::size_t i = 0; i < s.stances.size(); i += 3) {
      RobustPolyhedronOptions options;
      options.projection.precision = 1e-4;
      const RobustPolyhedron r = ComputeRobustPolyhedron(s, i, options);
      ASSERT_EQ(r.status(), ProjectionStatus::kOk) << name << " " << i << " " << r.projection.message;
      RobustLp lp(RobustModel(s, s.stances[i]));
      const Vec3 lo = s.com_box.min(), hi = s.com_box.max();
      std::uniform_real_distribution<double> u(0, 1);
      int inside = 0, outside = 0;
      for (int trial = 0; trial < 400 && (inside < 20 || outside < 20); ++trial) {
        const Vec3 c = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
        const double margin = 1e-6 * (hi - lo).norm();
        if (MaxViolation(r.projection.inner, c) < -margin) {
          const auto check = lp.Check(c, false);
          EXPECT_TRUE(check.robust) << name << " stance " << i << " c " << c.transpose();
          EXPECT_TRUE(check.witness_check.ok(1e-9)) << check.witness_check.newton_euler_residual;
          ++inside;
        } else if (MaxViolation(r.projection.outer, c) > margin) {
          EXPECT_FALSE(lp.Check(c, false).robust) << name << " stance " << i << " c " << c.transpose();
          ++outside;
        }
      }
      EXPECT_GT(inside + outside, 0);
    }
  }
}

TEST(RobustPolyhedron, RPH_003_HardInputsGiveTheirStatedOutcomes) {
  const Vec3 lo(-1, -1, 0.2), hi(1, 1, 1.2);
  {  // G = {0}: the vertical prism over the support square, cut by the box.
    Scenario s = FlatSquare(0.1, 0.5, 0.5, lo, hi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    const auto r = ComputeRobustPolyhedron(s, 0, Exact());
    ASSERT_EQ(r.status(), ProjectionStatus::kOk);
    EXPECT_NEAR(r.projection.inner_volume, 0.04 * 1.0, 1e-9);
  }
  {  // zero friction with lateral accelerations: empty.
    const Scenario s = FlatSquare(0.1, 0.0, 0.5, lo, hi);
    EXPECT_EQ(ComputeRobustPolyhedron(s, 0, Exact()).status(), ProjectionStatus::kEmpty);
  }
  {  // a single point contact: c must lie on every line r + t (a_j − g): only r, outside the box.
    Scenario s = FlatSquare(0.1, 1.0, 0.5, lo, hi);
    s.stances[0].contacts.erase(s.stances[0].contacts.begin() + 1, s.stances[0].contacts.end());
    EXPECT_EQ(ComputeRobustPolyhedron(s, 0, Exact()).status(), ProjectionStatus::kEmpty);
  }
  {  // collinear contacts with G = {0}: a vertical rectangle, no interior.
    Scenario s = FlatSquare(0.1, 1.0, 0.5, lo, hi);
    s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
    s.stances[0].contacts = {Contact::Point("a", Vec3(-0.1, 0, 0), Mat3::Identity(), 1.0),
                             Contact::Point("b", Vec3(0.1, 0, 0), Mat3::Identity(), 1.0)};
    const auto r = ComputeRobustPolyhedron(s, 0, Exact());
    EXPECT_EQ(r.status(), ProjectionStatus::kDegenerate);
    EXPECT_EQ(r.projection.affine_dimension, 2);
  }
  {  // duplicate contacts change nothing.
    const Scenario s = FlatSquare(0.1, 10.0, 0.5, lo, hi);
    Scenario d = s;
    d.stances[0].contacts.push_back(s.stances[0].contacts[0]);
    EXPECT_NEAR(ComputeRobustPolyhedron(d, 0, Exact()).projection.inner_volume,
                ComputeRobustPolyhedron(s, 0, Exact()).projection.inner_volume, 1e-9);
  }
  {  // a box that excludes every robust point: empty.
    const Scenario s = FlatSquare(0.1, 10.0, 0.5, Vec3(0.5, 0.5, 0.2), Vec3(1, 1, 1.2));
    EXPECT_EQ(ComputeRobustPolyhedron(s, 0, Exact()).status(), ProjectionStatus::kEmpty);
  }
  {  // force closure without fmax (a pinch between two walls): unbounded, cut by the box.
    Scenario s = FlatSquare(0.1, 1.0, 0.5, lo, hi);
    s.stances[0].contacts = {
        Contact::Point("l1", Vec3(0, -0.3, 0.5), FrameFromNormal(Vec3(0, 1, 0)), 1.0),
        Contact::Point("l2", Vec3(0, -0.3, 1.0), FrameFromNormal(Vec3(0, 1, 0)), 1.0),
        Contact::Point("r1", Vec3(0.2, 0.3, 0.5), FrameFromNormal(Vec3(0, -1, 0)), 1.0),
        Contact::Point("r2", Vec3(-0.2, 0.3, 1.0), FrameFromNormal(Vec3(0, -1, 0)), 1.0)};
    RobustPolyhedronOptions o;
    o.projection.precision = 1e-3;
    const auto r = ComputeRobustPolyhedron(s, 0, o);
    ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
    int box_faces = 0;
    for (const auto& hs : r.projection.inner.halfspaces) box_faces += hs.origin == geometry::HalfspaceOrigin::kBox;
    EXPECT_GE(box_faces, 2);
  }
  for (double scale : {1e-6, 1e6}) {  // length scales: P scales with the contacts and the box
    const Scenario s = FlatSquare(0.1 * scale, 10.0, 0.5, scale * lo, scale * hi);
    RobustPolyhedronOptions o = Exact();
    const auto r = ComputeRobustPolyhedron(s, 0, o);
    ASSERT_EQ(r.status(), ProjectionStatus::kOk) << scale << " " << r.projection.message;
    const double k = 0.5 / 9.81;
    const double volume = 4.0 / (3.0 * k) * (std::pow(0.1 - k * 0.2, 3) - std::pow(0.1 - k * 1.2, 3));
    EXPECT_NEAR(r.projection.inner_volume / std::pow(scale, 3), volume, 1e-6 * volume) << scale;
  }
}

TEST(RobustPolyhedron, RPH_004_TranslationRotationAndMassInvariance) {
  const Scenario base = Sample("ridge");
  const std::size_t stance = 1;  // two feet and a hand
  RobustPolyhedronOptions o = Exact();
  const auto reference = ComputeRobustPolyhedron(base, stance, o);
  ASSERT_EQ(reference.status(), ProjectionStatus::kOk);
  auto transformed = [&](const Mat3& R, const Vec3& t) {
    Scenario s = base;
    for (Stance& st : s.stances)
      for (Contact& c : st.contacts) {
        const Mat3 frame = R * c.frame();
        if (c.type() == ContactType::kSurface)
          c = Contact::Surface(c.name(), R * c.position() + t, frame, c.half_extents(), c.friction(), c.bounds());
        else
          c = Contact::Point(c.name(), R * c.position() + t, frame, c.friction(), c.bounds());
      }
    std::vector<Vec3> g;
    for (const Vec3& a : base.acceleration_polytope.vertices()) g.push_back(R * a);
    s.acceleration_polytope = AccelerationPolytope(g);
    // A box that contains the transformed box of the base scenario's P.
    const Vec3 center = R * base.com_box.Center() + t;
    const Vec3 half = Vec3::Constant((base.com_box.max() - base.com_box.min()).norm());
    s.com_box = ComBox(center - half, center + half);
    return s;
  };
  // The base box cuts P; compare against the same scenario with the large box.
  const auto wide = ComputeRobustPolyhedron(transformed(Mat3::Identity(), Vec3::Zero()), stance, o);
  ASSERT_EQ(wide.status(), ProjectionStatus::kOk);
  const Vec3 t(0.7, -1.3, 0.4);
  const Mat3 R = Eigen::AngleAxisd(0.9, Vec3::UnitZ()).toRotationMatrix();
  const auto moved = ComputeRobustPolyhedron(transformed(R, t), stance, o);
  ASSERT_EQ(moved.status(), ProjectionStatus::kOk);
  EXPECT_NEAR(moved.projection.inner_volume, wide.projection.inner_volume, 1e-7 * wide.projection.inner_volume);
  for (const auto& v : wide.projection.inner.vertices) {  // every vertex maps onto the moved polyhedron
    const Vec3 image = R * geometry::ToEigen(v) + t;
    EXPECT_LE(std::abs(MaxViolation(moved.projection.inner, image)), 1e-6) << image.transpose();
  }
  // Without force bounds the mass does not change P (the equations scale with m).
  Scenario flat = FlatSquare(0.1, 10.0, 0.5, Vec3(-1, -1, 0.2), Vec3(1, 1, 1.2));
  const double v58 = ComputeRobustPolyhedron(flat, 0, o).projection.inner_volume;
  flat.mass = 3.0;
  EXPECT_NEAR(ComputeRobustPolyhedron(flat, 0, o).projection.inner_volume, v58, 1e-9);
}

TEST(RobustPolyhedron, RPH_010_LP_010_RegressionPhaseOneDoesNotPriceRoundingNoise) {
  // Random set 5859 of bench/projection_bench's sweep (seed 20261214): at τ = 1e−12 every cold
  // support LP cycled in phase 1 between two columns whose |d_j| ≈ 1e−12 lay below the rounding of
  // d_j itself (‖y‖∞ ≈ 1.4e4): 200000 iterations and numerical_failure.
  const Scenario s = Regression("phase1_rounding_noise_cycle");
  Simplex<double>::Options tight;  // phase 1 at 1e−12 too: what the support LPs did before τ₁
  tight.optimality_tolerance = tight.phase1_tolerance = 1e-12;
  RobustLp cold(RobustModel(s, s.stances[0]), tight);
  RobustLp loose(RobustModel(s, s.stances[0]));  // the simplex default τ = 1e−9
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Vec3 d = Vec3::Zero();
      d[axis] = sign;
      cold.ResetSupportBasis();
      const SupportResult a = cold.Support(d);
      ASSERT_EQ(a.status, LpStatus::kOptimal) << cold.last_support_summary().BriefReport();
      EXPECT_LT(a.iterations, 10000);
      const SupportResult b = loose.Support(d);
      ASSERT_EQ(b.status, LpStatus::kOptimal);
      EXPECT_NEAR(a.value, b.value, 1e-8) << d.transpose();
    }
  RobustPolyhedronOptions o;
  o.projection.precision = 1e-3;
  const auto r = ComputeRobustPolyhedron(s, 0, o);
  EXPECT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  EXPECT_EQ(r.projection.failed_queries, 0);
}

TEST(RobustPolyhedron, RPH_011_LP_010_RegressionDegeneratePhaseOneAtTheSupportTolerance) {
  // Random set 8409 of the projection sweep (seed 20261214), an empty set: with phase 1 at the
  // support LPs' τ = 1e−12 the first support LP cycled through degenerate Bland pivots (and basis
  // repairs) to the iteration cap; phase 1 at τ₁ = 1e−9 ends infeasible with a proof.
  const Scenario s = Regression("phase1_degenerate_empty");
  const RobustPolyhedronOptions defaults;
  EXPECT_EQ(defaults.lp.phase1_tolerance, 1e-9);
  RobustLp lp(RobustModel(s, s.stances[0]), defaults.lp);
  const SupportResult first = lp.Support(Vec3(1, 0, 0));
  ASSERT_EQ(first.status, LpStatus::kInfeasible) << lp.last_support_summary().BriefReport();
  const LpFarkasCheck proof = CheckFarkasCertificate(lp.support_problem(), lp.last_support_summary().farkas);
  EXPECT_TRUE(proof.valid(1e-12)) << proof.relative_gap;
  RobustPolyhedronOptions o;
  o.projection.precision = 1e-3;
  const auto r = ComputeRobustPolyhedron(s, 0, o);
  EXPECT_EQ(r.status(), ProjectionStatus::kEmpty) << r.projection.message;
  EXPECT_EQ(r.projection.failed_queries, 0);
}

TEST(RobustPolyhedron, RPH_005_RegressionStalledPhaseOneOfTheSupportLp) {
  // Found by the random sweep of bench/projection_bench: the first support LP stalled for 100000
  // degenerate phase-1 pivots under Harris' ratio test.
  const Scenario s = Regression("stalled_phase1_three_surfaces");
  RobustPolyhedronOptions o;
  o.projection.precision = 1e-2;
  const auto r = ComputeRobustPolyhedron(s, 0, o);
  ASSERT_EQ(r.status(), ProjectionStatus::kOk) << r.projection.message;
  EXPECT_EQ(r.projection.failed_queries, 0);
  RobustLp lp(RobustModel(s, s.stances[0]));
  const Vec3 centroid = [&] {
    Vec3 sum = Vec3::Zero();
    for (const auto& v : r.projection.inner.vertices) sum += geometry::ToEigen(v);
    return Vec3(sum / static_cast<double>(r.projection.inner.vertices.size()));
  }();
  for (std::size_t k = 0; k < r.projection.inner.vertices.size(); k += 7) {  // points just inside I
    const Vec3 c = centroid + (1.0 - 1e-6) * (geometry::ToEigen(r.projection.inner.vertices[k]) - centroid);
    const auto check = lp.Check(c, false);
    EXPECT_TRUE(check.robust) << c.transpose();
    EXPECT_TRUE(check.witness_check.ok(1e-9));
  }
}

}  // namespace
}  // namespace polystance
