// The robust equilibrium model (spec/stability.md STB-*): evidence is always recomputed from the
// scenario data by RobustModel::CheckWitness / CheckCertificate, never taken from the LP.
#include "polystance/stability/robust_lp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"
#include "polystance/lp/certificates.h"
#include "polystance/testing/scenario_builders.h"

namespace polystance {
namespace {

Scenario Sample(const char* name) {
  auto result = LoadScenarioFromString(SampleScenarioText(name));
  EXPECT_TRUE(result.ok()) << result.ProblemReport();
  return *result.scenario;
}

// Closed form of DESIGN.md §2 for flat_square (STB-007): contacts at (±0.1, ±0.1, 0), G = conv{±a e_x,
// ±a e_y}, a = 0.5, |g| = 9.81: c is robust iff |c_x| ≤ 0.1 − a c_z/|g| and |c_y| ≤ 0.1 − a c_z/|g|.
double FlatSquareHalfWidth(double cz) { return 0.1 - 0.5 * cz / 9.81; }

void ExpectRobustWithWitness(const RobustnessResult& r) {
  ASSERT_TRUE(r.robust) << r.message;
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_LE(r.witness_check.newton_euler_residual, 1e-9);
  EXPECT_LE(r.witness_check.cone_violation, 1e-9);
}

void ExpectNotRobustWithCertificate(const RobustnessResult& r) {
  ASSERT_FALSE(r.robust);
  ASSERT_EQ(r.lp_status, LpStatus::kInfeasible) << r.message;
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_TRUE(r.certificate_check.valid(1e-12)) << r.certificate_check.gap << " " << r.certificate_check.relative_gap;
}

TEST(RobustModel, STB_001_ModelFromStance) {
  const Scenario s = Sample("wall_push");
  const RobustModel model(s, s.stances[0]);
  EXPECT_EQ(model.num_points(), 4u);
  EXPECT_EQ(model.num_vertices(), 6u);
  EXPECT_EQ(model.friction_sides(), 16);
  EXPECT_EQ(model.bounded_points().size(), 4u);
  for (std::size_t j = 0; j < model.num_vertices(); ++j)
    EXPECT_TRUE(model.required_forces()[j].isApprox(40.0 * (model.accelerations()[j] - s.gravity)));
  // A stance override of G is used.
  Scenario t = s;
  t.stances[0].acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
  EXPECT_EQ(RobustModel(t, t.stances[0]).num_vertices(), 1u);
  t.friction_sides = 2;
  EXPECT_THROW(RobustModel(t, t.stances[0]), std::invalid_argument);
  t = s;
  t.mass = 0.0;
  EXPECT_THROW(RobustModel(t, t.stances[0]), std::invalid_argument);
}

TEST(RobustModel, STB_002_GeneratorsOnTheConeSurface) {
  const Scenario s = Sample("wall_push");
  const RobustModel model(s, s.stances[0]);
  for (std::size_t i = 0; i < model.num_points(); ++i) {
    const ContactPoint& p = model.points()[i];
    Vec3 sum = Vec3::Zero();
    for (int k = 0; k < model.friction_sides(); ++k) {
      const Vec3 g = model.Generator(i, k);
      EXPECT_NEAR(p.normal().dot(g), 1.0, 1e-15);                              // unit normal part
      EXPECT_NEAR((g - p.normal()).norm(), p.friction, 1e-15);                 // on the surface
      sum += g;
    }
    EXPECT_TRUE(sum.isApprox(model.friction_sides() * p.normal(), 1e-12));  // symmetric about n
  }
}

TEST(RobustLp, STB_003_LpSizesAndLayout) {
  const Scenario s = Sample("wall_push");
  const RobustModel model(s, s.stances[0]);
  const auto lp = BuildRobustLp(model, RobustLpKind::kSupport);
  // 3 + V·Σk generator weights + V·B normal-force slacks; 6V equilibrium rows + V·B bound rows.
  EXPECT_EQ(lp.cols(), 3 + 6 * 4 * 16 + 6 * 4);
  EXPECT_EQ(lp.rows(), 6 * 6 + 6 * 4);
  const auto flat = Sample("flat_square");
  const RobustModel square(flat, flat.stances[0]);
  const auto lp2 = BuildRobustLp(square, RobustLpKind::kSupport);
  EXPECT_EQ(lp2.cols(), 3 + 4 * 4 * 8);  // no force bounds: no slack rows
  EXPECT_EQ(lp2.rows(), 6 * 4);
  EXPECT_NO_THROW(lp2.CheckContract());
  const auto margin = BuildRobustLp(square, RobustLpKind::kMargin, Vec3(0, 0, 0.5));
  EXPECT_EQ(margin.cols(), lp2.cols() + 1);
  EXPECT_EQ(margin.lower[0], margin.upper[0]);
}

// The entries BuildRobustLp must hold, evaluated directly in double from the model (STB-003).
void ExpectDirectEvaluation(const RobustModel& model, RobustLpKind kind, const Vec3& com) {
  const auto lp = BuildRobustLp(model, kind, com);
  const RobustLpLayout layout = LayoutOf(model, kind);
  const double length = model.length_scale(), force = model.force_scale();
  const Vec3& o = model.origin();
  const Eigen::Index p = static_cast<Eigen::Index>(model.num_points());
  const int k = model.friction_sides();
  for (int a = 0; a < 3; ++a) {
    const double lo = kind == RobustLpKind::kSupport ? (model.box().min()[a] - o[a]) / length : (com[a] - o[a]) / length;
    const double hi = kind == RobustLpKind::kSupport ? (model.box().max()[a] - o[a]) / length : (com[a] - o[a]) / length;
    EXPECT_EQ(lp.lower[a], lo);
    EXPECT_EQ(lp.upper[a], hi);
  }
  for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(model.num_vertices()); ++j) {
    const Vec3 w = model.required_forces()[j] / force;
    EXPECT_EQ(Vec3(lp.b.segment<3>(6 * j)), w);
    Mat3 cross;  // [w]×: [w]× c = w × c
    cross << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    EXPECT_EQ(Mat3(lp.A.block<3, 3>(6 * j + 3, 0)), cross);
    for (Eigen::Index i = 0; i < p; ++i) {
      const Vec3 rho = (model.points()[i].position - o) / length;
      for (int g = 0; g < k; ++g) {
        const Eigen::Index col = layout.lambda_begin + (j * p + i) * k + g;
        EXPECT_EQ(Vec3(lp.A.block<3, 1>(6 * j, col)), model.Generator(i, g));
        EXPECT_EQ(Vec3(lp.A.block<3, 1>(6 * j + 3, col)), rho.cross(model.Generator(i, g)));
      }
    }
  }
}

TEST(RobustLp, STB_011_DoubleInstantiationIsTheDirectEvaluation) {
  const Scenario wall = Sample("wall_push");
  const RobustModel bounded(wall, wall.stances[0]);  // force bounds: slack rows
  ExpectDirectEvaluation(bounded, RobustLpKind::kSupport, Vec3::Zero());
  ExpectDirectEvaluation(bounded, RobustLpKind::kMembership, Vec3(0.1, 0.05, 0.9));
  const Scenario three = testing::StaticThreePoints();
  const RobustModel model(three, three.stances[0]);
  ExpectDirectEvaluation(model, RobustLpKind::kSupport, Vec3::Zero());
  const auto margin = BuildRobustLp(model, RobustLpKind::kMargin, Vec3(0.01, 0.05, 0.5));
  const RobustLpLayout layout = LayoutOf(model, RobustLpKind::kMargin);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(margin.rows());
  for (Eigen::Index col = layout.lambda_begin; col < layout.slack_begin; ++col) sum += margin.A.col(col);
  EXPECT_EQ(Eigen::VectorXd(margin.A.col(layout.margin_column)), sum);
}

TEST(RobustLp, STB_011_LongDoubleInstantiationRoundsToTheDoubleOne) {
  const Scenario wall = Sample("wall_push");
  for (const Stance& stance : wall.stances) {
    const RobustModel model(wall, stance);
    const auto d = BuildRobustLp<double>(model, RobustLpKind::kSupport);
    const auto l = BuildRobustLp<long double>(model, RobustLpKind::kSupport);
    ASSERT_EQ(d.rows(), l.rows());
    ASSERT_EQ(d.cols(), l.cols());
    // Each entry is at most three roundings away in either type: within 4 ulps of the double.
    const double scale = d.A.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      for (Eigen::Index i = 0; i < d.rows(); ++i)
        EXPECT_LE(std::abs(static_cast<double>(l.A(i, j)) - d.A(i, j)), 4 * 0x1p-52 * scale) << i << " " << j;
    for (Eigen::Index j = 0; j < d.cols(); ++j) {
      if (std::isinf(d.upper[j])) EXPECT_TRUE(std::isinf(l.upper[j]));
      else EXPECT_NEAR(static_cast<double>(l.upper[j]), d.upper[j], 4 * 0x1p-52 * std::abs(d.upper[j]) + 1e-300);
      EXPECT_NEAR(static_cast<double>(l.lower[j]), d.lower[j], 4 * 0x1p-52 * std::abs(d.lower[j]) + 1e-300);
    }
  }
}

TEST(RobustLp, STB_004_STB_007_FlatSquareSupportMatchesClosedForm) {
  const Scenario s = Sample("flat_square");
  RobustLp lp(RobustModel(s, s.stances[0]));
  // Box z ∈ [0.2, 1.2]: the widest section is at z = 0.2.
  const double w = FlatSquareHalfWidth(0.2);
  struct Case {
    Vec3 d;
    double h;
  } cases[] = {{Vec3(1, 0, 0), w},        {Vec3(-1, 0, 0), w},        {Vec3(0, 1, 0), w},
               {Vec3(0, -1, 0), w},       {Vec3(1, 1, 0), 2 * w},     {Vec3(0, 0, 1), 1.2},
               {Vec3(0, 0, -1), -0.2},    {Vec3(1, 0, 1), std::max(w + 0.2, FlatSquareHalfWidth(1.2) + 1.2)}};
  int cold_iterations = 0, warm_iterations = 0;
  for (const Case& c : cases) {
    const SupportResult r = lp.Support(c.d);
    ASSERT_EQ(r.status, LpStatus::kOptimal);
    EXPECT_NEAR(r.value, c.h, 1e-9) << c.d.transpose();
    EXPECT_NEAR(r.value, c.d.dot(r.point), 1e-12);
    warm_iterations += r.iterations;
    RobustLp cold(RobustModel(s, s.stances[0]));
    const SupportResult rc = cold.Support(c.d);
    EXPECT_FALSE(rc.warm_start);
    EXPECT_NEAR(rc.value, r.value, 1e-9);
    cold_iterations += rc.iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
  EXPECT_THROW(lp.Support(Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(lp.Support(Vec3(std::nan(""), 0, 0)), std::invalid_argument);
}

TEST(RobustLp, STB_004_SetSupportBasisRestartsFromAStoredBasis) {
  const Scenario s = Sample("flat_square");
  RobustLp lp(RobustModel(s, s.stances[0]));
  ASSERT_EQ(lp.Support(Vec3(1, 0, 0)).status, LpStatus::kOptimal);
  const LpBasis at_x = lp.last_support_summary().basis;
  ASSERT_EQ(lp.Support(Vec3(0, -1, 0)).status, LpStatus::kOptimal);
  // Back to the stored basis of +x: the same direction is optimal there without a pivot.
  lp.SetSupportBasis(at_x);
  const SupportResult again = lp.Support(Vec3(1, 0, 0));
  ASSERT_EQ(again.status, LpStatus::kOptimal);
  EXPECT_TRUE(again.warm_start);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_NEAR(again.value, FlatSquareHalfWidth(0.2), 1e-9);
  LpBasis wrong = at_x;
  wrong.structural.pop_back();
  EXPECT_THROW(lp.SetSupportBasis(wrong), std::invalid_argument);
}

TEST(RobustLp, STB_005_STB_006_STB_007_FlatSquareMembershipInsideAndOutside) {
  const Scenario s = Sample("flat_square");
  RobustLp lp(RobustModel(s, s.stances[0]));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), height(0.2, 1.2);
  for (int trial = 0; trial < 60; ++trial) {
    const double cz = height(rng);
    const double hw = FlatSquareHalfWidth(cz);
    // Inside, shrunk by 1e−4: robust. Outside in x or y, grown by 1e−4: not robust.
    const Vec3 inside((hw - 1e-4) * unit(rng), (hw - 1e-4) * unit(rng), cz);
    ExpectRobustWithWitness(lp.Check(inside, /*with_margin=*/false));
    const double sign = unit(rng) < 0 ? -1.0 : 1.0;
    Vec3 outside = inside;
    outside[trial % 2] = sign * (hw + 1e-4 + 0.05 * std::abs(unit(rng)));
    ExpectNotRobustWithCertificate(lp.Check(outside, false));
  }
  // One-shot API and a point below the ground plane height range.
  ExpectRobustWithWitness(IsRobust(s.stances[0], s, Vec3(0.01, -0.02, 0.75)));
  ExpectNotRobustWithCertificate(IsRobust(s.stances[0], s, Vec3(0.08, 0.0, 0.75)));
  EXPECT_THROW(lp.Check(Vec3(0, std::nan(""), 0)), std::invalid_argument);
}

TEST(RobustLp, STB_006_TamperedCertificateFails) {
  const Scenario s = Sample("flat_square");
  const RobustModel model(s, s.stances[0]);
  RobustLp lp(model);
  const Vec3 c(0.09, 0.0, 0.75);
  const RobustnessResult r = lp.Check(c, false);
  ExpectNotRobustWithCertificate(r);
  // The same multipliers do not prove anything at a robust point.
  EXPECT_FALSE(model.CheckCertificate(Vec3(0, 0, 0.75), *r.certificate).valid(0.0));
  RobustCertificate flipped = *r.certificate;
  for (auto& m : flipped.multipliers) m = -m;
  EXPECT_FALSE(model.CheckCertificate(c, flipped).valid(0.0));
  RobustCertificate wrong_size;
  EXPECT_THROW(model.CheckCertificate(c, wrong_size), std::invalid_argument);
  // A tampered witness fails its check.
  const RobustnessResult ok = lp.Check(Vec3(0, 0, 0.75), false);
  ASSERT_TRUE(ok.robust);
  RobustWitness bad = *ok.witness;
  bad.forces[0][0] += Vec3(0, 0, 1.0);
  EXPECT_GT(model.CheckWitness(Vec3(0, 0, 0.75), bad).newton_euler_residual, 1e-6);
}

TEST(RobustLp, STB_008_MarginSignAgreesWithMembership) {
  for (const char* name : {"flat_square", "wall_push"}) {
    const Scenario s = Sample(name);
    RobustLp lp(RobustModel(s, s.stances[0]));
    std::mt19937 rng(8);
    const ComBox& box = s.com_box;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int robust = 0;
    for (int trial = 0; trial < 80; ++trial) {
      // Sample near the contacts so both outcomes occur.
      Vec3 c;
      for (int a = 0; a < 3; ++a) {
        const double lo = std::max(box.min()[a], -1.0), hi = std::min(box.max()[a], 1.5);
        c[a] = lo + (hi - lo) * u(rng);
      }
      if (std::string(name) == "flat_square") c.head<2>() *= 0.15;
      const RobustnessResult r = lp.Check(c);
      ASSERT_EQ(r.margin_status == LpStatus::kOptimal || r.margin_status == LpStatus::kInfeasible, true);
      if (r.robust) {
        ++robust;
        ExpectRobustWithWitness(r);
        EXPECT_GE(r.margin, -1e-9) << name << " " << c.transpose();
      } else {
        ExpectNotRobustWithCertificate(r);
        EXPECT_LT(r.margin, 1e-9) << name << " " << c.transpose();
      }
      EXPECT_LE(r.margin, 1.0);
    }
    EXPECT_GT(robust, 0) << name;
    EXPECT_LT(robust, 80) << name;
  }
  // The centre of the flat square is strictly robust; the margin shrinks toward the boundary.
  const Scenario s = Sample("flat_square");
  RobustLp lp(RobustModel(s, s.stances[0]));
  const double centre = lp.Check(Vec3(0, 0, 0.5)).margin;
  const double edge = lp.Check(Vec3(FlatSquareHalfWidth(0.5) - 1e-3, 0, 0.5)).margin;
  EXPECT_GT(centre, edge);
  EXPECT_GT(edge, 0.0);
}

TEST(RobustLp, STB_009_TranslationInvariance) {
  const Scenario s = Sample("wall_push");
  const Vec3 shift(3.25, -1.5, 0.75);
  Scenario moved = s;
  moved.com_box = ComBox(s.com_box.min() + shift, s.com_box.max() + shift);
  for (Contact& contact : moved.stances[0].contacts)
    contact = Contact::Point(contact.name(), contact.position() + shift, contact.frame(), contact.friction(),
                             contact.bounds());
  RobustLp a(RobustModel(s, s.stances[0])), b(RobustModel(moved, moved.stances[0]));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 c(u(rng), u(rng), 1.0 + u(rng));
    const RobustnessResult ra = a.Check(c), rb = b.Check(c + shift);
    ASSERT_EQ(ra.robust, rb.robust) << c.transpose();
    EXPECT_NEAR(ra.margin, rb.margin, 1e-9);
    if (rb.robust) ExpectRobustWithWitness(rb);
    else ExpectNotRobustWithCertificate(rb);
  }
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, -1, -1), Vec3(0.3, -0.2, 0.9)}) {
    const SupportResult sa = a.Support(d), sb = b.Support(d);
    ASSERT_EQ(sa.status, LpStatus::kOptimal);
    ASSERT_EQ(sb.status, LpStatus::kOptimal);
    EXPECT_NEAR(sb.value, sa.value + d.dot(shift), 1e-8);
  }
}

TEST(RobustLp, STB_004_STB_005_SupportPointsAreRobust) {
  const Scenario s = Sample("wall_push");
  RobustLp lp(RobustModel(s, s.stances[0]));
  std::mt19937 rng(10);
  std::normal_distribution<double> g(0.0, 1.0);
  // An interior reference point: the average of the support points of ±axes.
  std::vector<Vec3> points;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
    const SupportResult r = lp.Support(d);
    ASSERT_EQ(r.status, LpStatus::kOptimal);
    points.push_back(r.point);
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : points) centre += p / 6.0;
  ExpectRobustWithWitness(lp.Check(centre, false));
  int warm = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 d(g(rng), g(rng), g(rng));
    const SupportResult r = lp.Support(d);
    ASSERT_EQ(r.status, LpStatus::kOptimal);
    warm += r.warm_start;
    // Slightly inside, the support point is robust; slightly beyond it along d, not.
    ExpectRobustWithWitness(lp.Check(r.point + 1e-6 * (centre - r.point), false));
    const Vec3 beyond = r.point + 1e-4 * d.normalized();
    if (s.com_box.Contains(beyond)) ExpectNotRobustWithCertificate(lp.Check(beyond, false));
  }
  EXPECT_EQ(warm, 50);
}

TEST(RobustLp, STB_006_EmptyWhenBoxExcludesRobustPoints) {
  Scenario s = Sample("flat_square");
  s.com_box = ComBox(Vec3(0.5, 0.5, 0.2), Vec3(1.0, 1.0, 1.2));  // far outside the support square
  RobustLp lp(RobustModel(s, s.stances[0]));
  const SupportResult r = lp.Support(Vec3(0, 0, 1));
  EXPECT_EQ(r.status, LpStatus::kInfeasible);
  const auto check = CheckFarkasCertificate(lp.support_problem(), lp.last_support_summary().farkas);
  EXPECT_TRUE(check.valid(1e-9));
}

}  // namespace
}  // namespace polystance
