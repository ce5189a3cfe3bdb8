// The independent trajectory checker (spec/mpc.md MPC-015) on hand-made trajectories.
#include <gtest/gtest.h>

#include <random>

#include "polystance/mpc/stance_constraints.h"
#include "polystance/mpc/trajectory_checker.h"

namespace polystance::mpc {
namespace {

struct Fixture {
  std::vector<StanceConstraints> stances;
  MpcOptions options;
  ComState x0;
  Vec3 target = Vec3(0.3, 0.0, 0.0);
  MpcResult result;
};

// Two boxes side by side, G an octahedron of radius 2; a random small-jerk trajectory that stays
// inside the first box until τ_1 = 3, then inside the second.
Fixture MakeFixture() {
  Fixture f;
  f.options.horizon = 6;
  f.options.lookahead = 1;
  std::vector<Vec3> octa;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = 2.0;
    octa.push_back(e);
    octa.push_back(-e);
  }
  const AccelerationPolytope g(octa);
  for (double x : {0.0, 0.5}) {
    RowMatrix3 h;
    Eigen::VectorXd b;
    BoxHRep(Vec3(x - 1.0, -1, -1), Vec3(x + 1.0, 1, 1), &h, &b);
    f.stances.push_back(MakeStanceConstraints(h, b, g));
  }
  f.result.status = MpcStatus::kOk;
  f.result.timings.size = 1;
  f.result.timings.tau[0] = 3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  Vec3 c = f.x0.c, cd = f.x0.cd, cdd = f.x0.cdd;
  const double dt = f.options.dt;
  for (int k = 0; k <= f.options.horizon; ++k) {
    TrajectoryPoint p;
    p.t = k * dt;
    p.c = c;
    p.cd = cd;
    p.cdd = cdd;
    p.stance = k <= 3 ? 0 : 1;
    if (k < f.options.horizon) p.jerk = Vec3(d(rng), d(rng), d(rng));
    f.result.trajectory.push_back(p);
    const Vec3 j = p.jerk;
    c += dt * cd + dt * dt / 2 * cdd + dt * dt * dt / 6 * j;
    cd += dt * cdd + dt * dt / 2 * j;
    cdd += dt * j;
  }
  f.result.cost = TrajectoryCost(f.result.trajectory, f.target, f.options.state_weight, f.options.jerk_weight);
  return f;
}

TrajectoryCheck Check(const Fixture& f) {
  return CheckTrajectory(f.stances, f.options, f.x0, 0, f.target, f.result);
}

TEST(Checker, MPC_015_AcceptsAConsistentTrajectory) {
  const Fixture f = MakeFixture();
  const TrajectoryCheck check = Check(f);
  EXPECT_TRUE(check.ok) << check.Report();
  EXPECT_LT(check.max_state_error, 1e-12);
}

TEST(Checker, MPC_015_RejectsEachKindOfDefect) {
  {
    Fixture f = MakeFixture();
    f.result.trajectory[2].jerk.x() += 1e-3;  // states no longer follow the jerks
    const TrajectoryCheck check = Check(f);
    EXPECT_FALSE(check.ok);
    EXPECT_NE(check.Report().find("jerk integration"), std::string::npos) << check.Report();
  }
  {
    Fixture f = MakeFixture();
    f.result.cost *= 1.001;
    EXPECT_NE(Check(f).Report().find("cost"), std::string::npos);
  }
  {
    Fixture f = MakeFixture();
    f.result.trajectory[5].stance = 0;  // disagrees with τ_1 = 3
    EXPECT_NE(Check(f).Report().find("stance"), std::string::npos);
  }
  {
    Fixture f = MakeFixture();
    f.result.timings.tau[0] = 7;  // outside 0..K
    EXPECT_FALSE(Check(f).ok);
  }
  {
    Fixture f = MakeFixture();
    f.result.trajectory.pop_back();
    EXPECT_FALSE(Check(f).ok);
  }
  {
    // A polyhedron that excludes step 4's CoM (shift the second box far away).
    Fixture f = MakeFixture();
    f.stances[1].b_p[0] = -5.0;  // −x ≤ −5: x ≥ 5
    const TrajectoryCheck check = Check(f);
    EXPECT_FALSE(check.ok);
    EXPECT_NE(check.Report().find("k = 4: h_p row 0"), std::string::npos) << check.Report();
  }
  {
    // The equality of a planar G: c̈_z = 0 is violated by the random jerks.
    Fixture f = MakeFixture();
    const AccelerationPolytope square({Vec3(2, 0, 0), Vec3(-2, 0, 0), Vec3(0, 2, 0), Vec3(0, -2, 0)});
    f.stances[0] = MakeStanceConstraints(f.stances[0].h_p, f.stances[0].b_p, square);
    EXPECT_NE(Check(f).Report().find("a_eq_g"), std::string::npos);
  }
  {
    Fixture f = MakeFixture();
    f.result.status = MpcStatus::kInfeasible;
    EXPECT_FALSE(Check(f).ok);
  }
}

}  // namespace
}  // namespace polystance::mpc
