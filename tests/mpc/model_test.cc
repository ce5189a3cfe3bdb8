// The CoM model, condensed matrices, cost and stance constraints (spec/mpc.md MPC-001 … MPC-005).
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "polystance/core/acceleration_polytope.h"
#include "polystance/mpc/com_model.h"
#include "polystance/mpc/stance_constraints.h"
#include "polystance/testing/expect_invalid_argument.h"

namespace polystance::mpc {
namespace {

using testing::ExpectInvalidArgument;

// Constant jerk j over dt from (c, ċ, c̈): the Taylor polynomial is exact for a cubic.
Vec9 IntegrateOneStep(const Vec9& x, const Vec3& j, double dt) {
  const Vec3 c = x.segment<3>(0), cd = x.segment<3>(3), cdd = x.segment<3>(6);
  return StackState(c + dt * cd + dt * dt / 2 * cdd + dt * dt * dt / 6 * j, cd + dt * cdd + dt * dt / 2 * j,
                    cdd + dt * j);
}

TEST(ComModel, MPC_001_StepMatchesFineIntegrationOfConstantJerk) {
  const double dt = 0.15;
  const Mat9 a = TransitionMatrix(dt);
  const Mat93 b = InputMatrix(dt);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Vec9 x;
    for (int i = 0; i < 9; ++i) x[i] = d(rng);
    const Vec3 j(d(rng), d(rng), d(rng));
    // Explicit Euler on ẋ = (ċ, c̈, j) with 10⁶ substeps: first order, error O(dt·h).
    Vec3 c = x.segment<3>(0), cd = x.segment<3>(3), cdd = x.segment<3>(6);
    const int n = 1000000;
    const double h = dt / n;
    for (int s = 0; s < n; ++s) {
      c += h * cd;
      cd += h * cdd;
      cdd += h * j;
    }
    const Vec9 expected = StackState(c, cd, cdd);
    EXPECT_LT((a * x + b * j - expected).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((a * x + b * j - IntegrateOneStep(x, j, dt)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(ComModel, MPC_001_RejectsBadDt) {
  ExpectInvalidArgument([] { TransitionMatrix(0.0); }, "dt");
  ExpectInvalidArgument([] { InputMatrix(-1.0); }, "dt");
  ExpectInvalidArgument([] { BuildCondensedModel(std::nan(""), 3); }, "dt");
  ExpectInvalidArgument([] { BuildCondensedModel(0.1, 0); }, "horizon");
}

TEST(ComModel, MPC_002_CondensedMatchesStepByStepIntegration) {
  for (int horizon : {1, 2, 7, 15}) {
    const double dt = 0.1 + 0.01 * horizon;
    const CondensedModel m = BuildCondensedModel(dt, horizon);
    ASSERT_EQ(m.phi.rows(), 9 * horizon);
    ASSERT_EQ(m.psi.cols(), 3 * horizon);
    std::mt19937 rng(horizon);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    Vec9 x0;
    for (int i = 0; i < 9; ++i) x0[i] = d(rng);
    Eigen::VectorXd u(3 * horizon);
    for (int i = 0; i < 3 * horizon; ++i) u[i] = d(rng);
    const Eigen::VectorXd x = m.phi * x0 + m.psi * u;
    Vec9 xk = x0;
    for (int k = 0; k < horizon; ++k) {
      xk = IntegrateOneStep(xk, u.segment<3>(3 * k), dt);
      EXPECT_LT((x.segment<9>(9 * k) - xk).cwiseAbs().maxCoeff(), 1e-11) << "K " << horizon << " k " << k;
    }
    // Causality: x_k does not depend on u_j for j ≥ k.
    for (int k = 1; k <= horizon; ++k) {
      for (int j = k; j < horizon; ++j) EXPECT_EQ(m.psi.block(9 * (k - 1), 3 * j, 9, 3).norm(), 0.0);
    }
  }
}

TEST(ComModel, MPC_003_CondensedCostEqualsDirectSum) {
  const int horizon = 6;
  const double dt = 0.15, wx = 1.7, wu = 1e-3;
  const CondensedModel m = BuildCondensedModel(dt, horizon);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vec9 x0;
  for (int i = 0; i < 9; ++i) x0[i] = d(rng);
  const Vec3 target(d(rng), d(rng), d(rng));
  const CondensedCost cost = BuildCondensedCost(m, x0, target, wx, wu);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd u(3 * horizon);
    for (int i = 0; i < 3 * horizon; ++i) u[i] = d(rng);
    double direct = 0.0;
    Vec9 xk = x0;
    for (int k = 0; k < horizon; ++k) {
      direct += wu * u.segment<3>(3 * k).squaredNorm();
      xk = IntegrateOneStep(xk, u.segment<3>(3 * k), dt);
      direct += wx * ((xk.segment<3>(0) - target).squaredNorm() + xk.segment<6>(3).squaredNorm());
    }
    const double quadratic = u.dot(cost.q_tilde * u) + 2 * cost.c_tilde.dot(u) + cost.gamma;
    EXPECT_NEAR(quadratic, direct, 1e-10 * (1 + direct));
  }
  EXPECT_LT((cost.q_tilde - cost.q_tilde.transpose()).norm(), 1e-12);
}

TEST(StanceConstraints, MPC_004_ValidateNamesTheField) {
  StanceConstraints s;
  ExpectInvalidArgument([&] { ValidateStanceConstraints(s, "stances[0]"); }, "stances[0].h_p");
  BoxHRep(Vec3(-1, -1, -1), Vec3(1, 1, 1), &s.h_p, &s.b_p);
  EXPECT_NO_THROW(ValidateStanceConstraints(s, "stances[0]"));
  s.b_p[2] = std::numeric_limits<double>::infinity();
  ExpectInvalidArgument([&] { ValidateStanceConstraints(s, "stances[1]"); }, "stances[1].b_p");
  s.b_p[2] = 1.0;
  s.h_p.row(3).setZero();
  ExpectInvalidArgument([&] { ValidateStanceConstraints(s, "s"); }, "s.h_p");
  BoxHRep(Vec3(-1, -1, -1), Vec3(1, 1, 1), &s.h_p, &s.b_p);
  s.h_g.resize(2, 3);
  s.h_g.setOnes();
  s.b_g.resize(1);
  ExpectInvalidArgument([&] { ValidateStanceConstraints(s, "s"); }, "s.b_g");
}

// Every vertex satisfies the H-representation; points beyond each facet (and off the affine hull)
// are rejected; and conversely a point satisfying it lies in the hull (checked on sampled points
// against the known shape).
void ExpectRepresents(const HRep3& rep, const std::vector<Vec3>& vertices) {
  for (const Vec3& v : vertices) {
    if (rep.h.rows()) {
      EXPECT_LE(MaxViolation(rep.h, rep.b, v), 1e-9);
    }
    if (rep.a_eq.rows()) {
      EXPECT_LE((rep.a_eq * v - rep.b_eq).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
  for (int i = 0; i < rep.h.rows(); ++i) {
    EXPECT_NEAR(rep.h.row(i).norm(), 1.0, 1e-12);
    // Each facet is supporting: some vertex lies on it.
    double best = -1e300;
    for (const Vec3& v : vertices) best = std::max(best, rep.h.row(i).dot(v) - rep.b[i]);
    EXPECT_NEAR(best, 0.0, 1e-9) << "facet " << i;
  }
}

TEST(StanceConstraints, MPC_005_PointSegmentSquareOctahedron) {
  const double a = 0.5;
  {  // A point: three equalities, no inequality.
    const std::vector<Vec3> v = {Vec3(0.1, -0.2, 0.3)};
    const HRep3 rep = ConvexHullHRep(v);
    EXPECT_EQ(rep.dimension, 0);
    EXPECT_EQ(rep.a_eq.rows(), 3);
    EXPECT_EQ(rep.h.rows(), 0);
    ExpectRepresents(rep, v);
    EXPECT_GT((rep.a_eq * Vec3(0.1, -0.2, 0.31) - rep.b_eq).cwiseAbs().maxCoeff(), 1e-3);
  }
  {  // A segment: two equalities, two inequalities.
    const std::vector<Vec3> v = {Vec3(-a, 0, 0), Vec3(a, 0, 0), Vec3(0, 0, 0)};
    const HRep3 rep = ConvexHullHRep(v);
    EXPECT_EQ(rep.dimension, 1);
    EXPECT_EQ(rep.a_eq.rows(), 2);
    EXPECT_EQ(rep.h.rows(), 2);
    ExpectRepresents(rep, v);
    EXPECT_GT(MaxViolation(rep.h, rep.b, Vec3(0.6, 0, 0)), 0.09);
  }
  {  // [paper] eq. 26: the planar square; one equality c̈_z = 0 and four edges.
    const std::vector<Vec3> v = {Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)};
    const HRep3 rep = ConvexHullHRep(v);
    EXPECT_EQ(rep.dimension, 2);
    ASSERT_EQ(rep.a_eq.rows(), 1);
    EXPECT_NEAR(std::abs(rep.a_eq(0, 2)), 1.0, 1e-12);
    EXPECT_NEAR(rep.b_eq[0], 0.0, 1e-12);
    EXPECT_EQ(rep.h.rows(), 4);
    ExpectRepresents(rep, v);
    EXPECT_LE(MaxViolation(rep.h, rep.b, Vec3(0.2, 0.2, 0)), -0.05);
    EXPECT_GT(MaxViolation(rep.h, rep.b, Vec3(0.3, 0.3, 0)), 0.05);
  }
  {  // An octahedron (vertical extent, for stairs): 8 facets, no equality.
    std::vector<Vec3> v;
    for (int i = 0; i < 3; ++i) {
      Vec3 e = Vec3::Zero();
      e[i] = a;
      v.push_back(e);
      v.push_back(-e);
    }
    const HRep3 rep = ConvexHullHRep(v);
    EXPECT_EQ(rep.dimension, 3);
    EXPECT_EQ(rep.a_eq.rows(), 0);
    EXPECT_EQ(rep.h.rows(), 8);
    ExpectRepresents(rep, v);
    EXPECT_LE(MaxViolation(rep.h, rep.b, Vec3(0.15, 0.15, 0.15)), -0.01);
    EXPECT_GT(MaxViolation(rep.h, rep.b, Vec3(0.2, 0.2, 0.2)), 0.01);
  }
  ExpectInvalidArgument([] { ConvexHullHRep({}); }, "vertices");
}

TEST(StanceConstraints, MPC_005_MakeFromAccelerationPolytopeAndVertices) {
  RowMatrix3 h;
  Eigen::VectorXd b;
  BoxHRep(Vec3(0, 0, 0), Vec3(1, 2, 3), &h, &b);
  const AccelerationPolytope g({Vec3(0.5, 0, 0), Vec3(-0.5, 0, 0), Vec3(0, 0.5, 0), Vec3(0, -0.5, 0)});
  const StanceConstraints s = MakeStanceConstraints(h, b, g);
  EXPECT_NO_THROW(ValidateStanceConstraints(s, "s"));
  EXPECT_EQ(s.h_g.rows(), 4);
  EXPECT_EQ(s.a_eq_g.rows(), 1);
  const std::vector<Vec3> v = PolyhedronVertices(h, b);
  EXPECT_EQ(v.size(), 8u);
  for (const Vec3& p : v) EXPECT_LE(MaxViolation(h, b, p), 1e-9);
  // An unbounded set (one halfspace) has no vertex list.
  RowMatrix3 one(1, 3);
  one << 0, 0, 1;
  EXPECT_TRUE(PolyhedronVertices(one, Eigen::VectorXd::Ones(1)).empty());
}

}  // namespace
}  // namespace polystance::mpc
