// The QPs for fixed timings and the timing searches (spec/mpc.md MPC-009 … MPC-014), every
// returned trajectory re-checked by the independent checker (MPC-015).
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "polystance/mpc/mpc_solver.h"
#include "polystance/mpc/trajectory_checker.h"
#include "polystance/testing/mpc_synthetic.h"

namespace polystance::mpc {
namespace {

using testing::OctahedronG;
using testing::PaperSquareG;
using testing::PathCenter;
using testing::TangentPolyhedronPath;

struct Case {
  std::vector<StanceConstraints> stances;
  MpcOptions options;
  ComState x0;
  int n0 = 0;
  Vec3 target;
};

// Three overlapping 24-facet polyhedra, octahedral G; the target at the last one's centre.
Case SmallCase(int horizon, int lookahead, unsigned seed) {
  Case c;
  const double spacing = 0.3, rise = 0.05;
  c.stances = TangentPolyhedronPath(4, 24, spacing, Vec3(0.22, 0.15, 0.12), rise, OctahedronG(0.6));
  c.options.horizon = horizon;
  c.options.lookahead = lookahead;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  c.x0.c = PathCenter(0, spacing, rise) + Vec3(0.08 * d(rng), 0.05 * d(rng), 0.04 * d(rng));
  c.x0.cd = Vec3(0.1 * d(rng), 0.05 * d(rng), 0.0);
  c.target = PathCenter(lookahead, spacing, rise) + Vec3(0.05 * d(rng), 0.05 * d(rng), 0.0);
  return c;
}

void ExpectChecked(const Case& c, const MpcResult& r) {
  ASSERT_EQ(r.status, MpcStatus::kOk) << r.message;
  const TrajectoryCheck check = CheckTrajectory(c.stances, c.options, c.x0, c.n0, c.target, r);
  EXPECT_TRUE(check.ok) << check.Report();
}

TEST(MpcQp, MPC_009_MPC_010_MPC_019_SparseAndCondensedAgreeOnEveryCandidate) {
  const Case c = SmallCase(6, 2, 1);
  MpcSolver solver(c.stances, c.options);
  int feasible = 0, infeasible = 0;
  ForEachStaircase(c.options.horizon, 2, [&](const Timing& t) {
    const MpcResult sparse = solver.SolveTiming(c.x0, c.n0, c.target, t, QpFormulation::kSparse);
    const MpcResult dense = solver.SolveTiming(c.x0, c.n0, c.target, t, QpFormulation::kCondensed);
    const MpcResult active =
        solver.SolveTiming(c.x0, c.n0, c.target, t, QpFormulation::kCondensed, QpBackend::kActiveSet);
    ASSERT_EQ(sparse.status, dense.status) << t.ToString() << ": " << sparse.message << " / " << dense.message;
    ASSERT_EQ(sparse.status, active.status) << t.ToString() << ": " << sparse.message << " / " << active.message;
    const MpcResult lazy =
        solver.SolveTiming(c.x0, c.n0, c.target, t, QpFormulation::kCondensed, QpBackend::kActiveSetLazy);
    ASSERT_EQ(sparse.status, lazy.status) << t.ToString() << ": " << sparse.message << " / " << lazy.message;
    if (sparse.status == MpcStatus::kOk) {
      ++feasible;
      EXPECT_NEAR(sparse.cost, dense.cost, 1e-7 * (1 + sparse.cost)) << t.ToString();
      ExpectChecked(c, sparse);
      ExpectChecked(c, dense);
      ExpectChecked(c, active);
      EXPECT_NEAR(sparse.cost, active.cost, 1e-7 * (1 + sparse.cost)) << t.ToString();
      ExpectChecked(c, lazy);
      EXPECT_NEAR(sparse.cost, lazy.cost, 1e-7 * (1 + sparse.cost)) << t.ToString();
      for (int k = 0; k <= c.options.horizon; ++k) {
        EXPECT_LT((sparse.trajectory[k].c - dense.trajectory[k].c).norm(), 1e-5) << t.ToString() << " k " << k;
      }
    } else {
      ++infeasible;
      EXPECT_EQ(sparse.status, MpcStatus::kInfeasible);
      EXPECT_TRUE(sparse.trajectory.empty());
    }
  });
  EXPECT_GT(feasible, 0);
  EXPECT_GT(infeasible, 0);  // the case is built so that early switches are impossible
  // One symbolic analysis per formulation for all 2 × 22 solves.
  EXPECT_EQ(solver.symbolic_setups(), 2);
}

TEST(MpcSearch, MPC_011_MPC_012_MPC_013_SearchesAgreeAndAreChecked) {
  int total_relaxations = 0, total_pruned_infeasible = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    for (int horizon : {5, 8}) {
      const Case c = SmallCase(horizon, 2, seed);
      MpcSolver solver(c.stances, c.options);
      // Reference: the minimum over every candidate solved one by one.
      double reference = std::numeric_limits<double>::infinity();
      ForEachStaircase(horizon, 2, [&](const Timing& t) {
        const MpcResult& r = solver.SolveTiming(c.x0, c.n0, c.target, t, QpFormulation::kSparse);
        if (r.status == MpcStatus::kOk) reference = std::min(reference, r.cost);
      });
      ASSERT_TRUE(std::isfinite(reference)) << "seed " << seed;
      solver.SetSearch(TimingSearch::kExhaustive);
      const MpcResult exhaustive = solver.Solve(c.x0, c.n0, c.target);
      ExpectChecked(c, exhaustive);
      EXPECT_NEAR(exhaustive.cost, reference, 1e-9 * (1 + reference));
      EXPECT_EQ(exhaustive.qp_solves, static_cast<int>(StaircaseCount(horizon, 2)));
      solver.SetSearch(TimingSearch::kFast);
      const MpcResult fast = solver.Solve(c.x0, c.n0, c.target);
      ExpectChecked(c, fast);
      EXPECT_NEAR(fast.cost, exhaustive.cost, 1e-7 * (1 + exhaustive.cost)) << "seed " << seed << " K " << horizon;
      EXPECT_LE(fast.qp_solves, exhaustive.qp_solves + fast.relaxations);
      {
        // Plain branch and bound (no incumbent from the root): still the exhaustive optimum.
        MpcOptions plain = c.options;
        plain.fast_incumbent = false;
        plain.search = TimingSearch::kFast;
        plain.formulation = QpFormulation::kCondensed;
        plain.backend = QpBackend::kActiveSetLazy;
        MpcSolver bb(c.stances, plain);
        const MpcResult r = bb.Solve(c.x0, c.n0, c.target);
        ExpectChecked(c, r);
        EXPECT_NEAR(r.cost, exhaustive.cost, 1e-7 * (1 + exhaustive.cost)) << "seed " << seed << " K " << horizon;
        EXPECT_GT(r.relaxations, 1);  // it did branch
        total_relaxations += r.relaxations;
        total_pruned_infeasible += r.qp_infeasible;
      }
      solver.SetBackend(QpBackend::kActiveSet);
      solver.SetFormulation(QpFormulation::kCondensed);
      const MpcResult fast_active = solver.Solve(c.x0, c.n0, c.target);
      ExpectChecked(c, fast_active);
      EXPECT_NEAR(fast_active.cost, exhaustive.cost, 1e-7 * (1 + exhaustive.cost));
      solver.SetBackend(QpBackend::kActiveSetLazy);
      for (TimingSearch search : {TimingSearch::kFast, TimingSearch::kExhaustive}) {
        solver.SetSearch(search);
        const MpcResult lazy = solver.Solve(c.x0, c.n0, c.target);
        ExpectChecked(c, lazy);
        EXPECT_NEAR(lazy.cost, exhaustive.cost, 1e-7 * (1 + exhaustive.cost)) << ToString(search);
        EXPECT_GE(lazy.lazy_rounds, lazy.qp_solves);
      }
      solver.SetSearch(TimingSearch::kFast);
      solver.SetBackend(QpBackend::kInteriorPoint);
      solver.SetFormulation(QpFormulation::kSparse);
      solver.SetSearch(TimingSearch::kMintim);
      const MpcResult mintim = solver.Solve(c.x0, c.n0, c.target);
      if (mintim.status == MpcStatus::kOk) {
        ExpectChecked(c, mintim);
        EXPECT_GE(mintim.cost, exhaustive.cost - 1e-9 * (1 + exhaustive.cost));
      }
      EXPECT_LE(mintim.qp_solves, static_cast<int>(MintimSpaceCount(horizon, 2)));
    }
  }
  EXPECT_GT(total_pruned_infeasible, 0);  // infeasibility proofs pruned families
  EXPECT_GT(total_relaxations, 12);
}

TEST(MpcSearch, MPC_013_FastEqualsExhaustiveWithPlanarG) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Case c = SmallCase(10, 2, seed);
    c.stances = TangentPolyhedronPath(4, 30, 0.3, Vec3(0.22, 0.15, 0.12), 0.0, PaperSquareG(0.5));
    c.x0.cd.z() = 0.0;
    c.target.z() = c.x0.c.z();
    MpcSolver solver(c.stances, c.options);
    solver.SetSearch(TimingSearch::kExhaustive);
    const MpcResult exhaustive = solver.Solve(c.x0, c.n0, c.target);
    ExpectChecked(c, exhaustive);
    solver.SetSearch(TimingSearch::kFast);
    const MpcResult fast = solver.Solve(c.x0, c.n0, c.target);
    ExpectChecked(c, fast);
    EXPECT_NEAR(fast.cost, exhaustive.cost, 1e-7 * (1 + exhaustive.cost));
    for (const TrajectoryPoint& p : fast.trajectory) EXPECT_NEAR(p.cdd.z(), 0.0, 1e-8);
  }
}

TEST(MpcSearch, MPC_014_InfeasibleStartGivesStatusAndReason) {
  Case c = SmallCase(6, 2, 1);
  c.x0.c = Vec3(5.0, 0.0, 0.8);  // far outside stance 0
  MpcSolver solver(c.stances, c.options);
  for (TimingSearch s : {TimingSearch::kMintim, TimingSearch::kExhaustive, TimingSearch::kFast}) {
    solver.SetSearch(s);
    const MpcResult& r = solver.Solve(c.x0, 0, c.target);
    EXPECT_EQ(r.status, MpcStatus::kInfeasible);
    EXPECT_NE(r.message.find("outside the polyhedron of stance 0"), std::string::npos) << r.message;
    EXPECT_TRUE(r.trajectory.empty());
    EXPECT_EQ(r.qp_solves, 0);
  }
  c.x0 = SmallCase(6, 2, 1).x0;
  c.x0.cdd = Vec3(0.0, 0.0, 3.0);  // outside G
  const MpcResult& g = solver.Solve(c.x0, 0, c.target);
  EXPECT_EQ(g.status, MpcStatus::kInfeasible);
  EXPECT_NE(g.message.find("outside G"), std::string::npos) << g.message;
}

TEST(MpcSearch, MPC_014_NoFeasibleTimingGivesStatusAndReason) {
  // Inside the polyhedron but moving out at 3 m/s with |c̈| ≤ 0.6: no timing can keep it inside.
  Case c = SmallCase(6, 2, 1);
  c.x0.c = PathCenter(0, 0.3, 0.05);
  c.x0.cd = Vec3(0.0, 3.0, 0.0);
  MpcSolver solver(c.stances, c.options);
  for (TimingSearch s : {TimingSearch::kMintim, TimingSearch::kExhaustive, TimingSearch::kFast}) {
    solver.SetSearch(s);
    const MpcResult& r = solver.Solve(c.x0, 0, c.target);
    EXPECT_EQ(r.status, MpcStatus::kInfeasible) << ToString(s) << ": " << r.BriefReport();
    EXPECT_NE(r.message.find("no timing candidate is feasible"), std::string::npos) << r.message;
    EXPECT_TRUE(r.trajectory.empty());
    EXPECT_GT(r.qp_infeasible, 0);
  }
}

TEST(MpcSearch, MPC_014_ContractsAndOptions) {
  const Case c = SmallCase(6, 2, 1);
  MpcSolver solver(c.stances, c.options);
  EXPECT_THROW(solver.Solve(c.x0, 7, c.target), std::invalid_argument);
  EXPECT_THROW(solver.Solve(c.x0, 0, Vec3(std::nan(""), 0, 0)), std::invalid_argument);
  Timing bad;
  bad.size = 2;
  bad.tau = {3, 3};
  EXPECT_THROW(solver.SolveTiming(c.x0, 0, c.target, bad, QpFormulation::kSparse), std::invalid_argument);
  EXPECT_THROW(solver.SolveTiming(c.x0, 0, c.target, NoSwitchTiming(2, 6), QpFormulation::kSparse,
                                  QpBackend::kActiveSetLazy),
               std::invalid_argument);
  MpcOptions o = c.options;
  o.jerk_weight = 0.0;
  MpcSolver invalid(c.stances, o);
  const MpcResult& r = invalid.Solve(c.x0, 0, c.target);
  EXPECT_EQ(r.status, MpcStatus::kInvalidOptions);
  EXPECT_NE(r.message.find("jerk_weight"), std::string::npos);
  std::vector<StanceConstraints> broken = c.stances;
  broken[2].b_p.resize(1);
  EXPECT_THROW(MpcSolver(broken, c.options), std::invalid_argument);
}

TEST(MpcSearch, MPC_006_LookaheadShrinksNearTheLastStance) {
  const Case c = SmallCase(6, 2, 2);
  MpcSolver solver(c.stances, c.options);
  EXPECT_EQ(solver.EffectiveLookahead(3), 0);
  EXPECT_EQ(solver.EffectiveLookahead(2), 1);
  ComState x;
  x.c = PathCenter(3, 0.3, 0.05);
  const MpcResult& r = solver.Solve(x, 3, x.c);
  ExpectChecked({c.stances, c.options, x, 3, x.c}, r);
  EXPECT_EQ(r.timings, NoSwitchTiming(2, 6));
  EXPECT_NEAR(r.cost, 0.0, 1e-8);  // already at rest on the target
}

}  // namespace
}  // namespace polystance::mpc
