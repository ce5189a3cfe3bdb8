// Properties of the timing searches over random stance plans (spec/mpc.md MPC-011 … MPC-015,
// MPC-019): every returned trajectory passes the checker, fast = exhaustive, mintim is never
// better, and no timing beats the exhaustive optimum. RC_PARAMS sets the seed and case count.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "polystance/mpc/mpc_solver.h"
#include "polystance/mpc/trajectory_checker.h"
#include "polystance/testing/mpc_synthetic.h"

namespace polystance::mpc {
namespace {

rc::Gen<double> GenDouble(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1001), [lo, hi](int i) { return lo + (hi - lo) * i / 1000.0; });
}

struct RandomCase {
  std::vector<StanceConstraints> stances;
  MpcOptions options;
  ComState x0;
  Vec3 target;
};

RandomCase GenCase() {
  RandomCase c;
  const bool planar = *rc::gen::arbitrary<bool>();
  const AccelerationPolytope g = planar ? testing::PaperSquareG(*GenDouble(0.3, 1.0))
                                        : testing::OctahedronG(*GenDouble(0.3, 1.0));
  const int count = *rc::gen::inRange(2, 5);
  const double spacing = *GenDouble(0.15, 0.35), rise = planar ? 0.0 : *GenDouble(-0.05, 0.05);
  const Vec3 radii(*GenDouble(0.18, 0.3), *GenDouble(0.1, 0.2), *GenDouble(0.08, 0.15));
  c.stances = testing::TangentPolyhedronPath(count, *rc::gen::inRange(8, 40), spacing, radii, rise, g);
  c.options.horizon = *rc::gen::inRange(3, 9);
  c.options.lookahead = *rc::gen::inRange(1, 3);
  c.options.formulation = QpFormulation::kCondensed;
  c.options.backend = QpBackend::kActiveSetLazy;
  c.x0.c = testing::PathCenter(0, spacing, rise) +
           Vec3(*GenDouble(-0.5, 0.5) * radii.x(), *GenDouble(-0.5, 0.5) * radii.y(), planar ? 0.0 : *GenDouble(-0.5, 0.5) * radii.z());
  c.x0.cd = Vec3(*GenDouble(-0.3, 0.3), *GenDouble(-0.3, 0.3), planar ? 0.0 : *GenDouble(-0.1, 0.1));
  c.target = testing::PathCenter(count - 1, spacing, rise) + Vec3(*GenDouble(-0.2, 0.2), *GenDouble(-0.2, 0.2), 0.0);
  if (planar) c.target.z() = c.x0.c.z();
  return c;
}

void RequireChecked(const RandomCase& c, const MpcResult& r) {
  const TrajectoryCheck check = CheckTrajectory(c.stances, c.options, c.x0, 0, c.target, r);
  RC_ASSERT(check.ok);
}

RC_GTEST_PROP(MpcProperties, MPC_011_MPC_012_MPC_013_MPC_015_SearchesAreConsistent, ()) {
  const RandomCase c = GenCase();
  MpcSolver solver(c.stances, c.options);
  solver.SetSearch(TimingSearch::kExhaustive);
  const MpcResult exhaustive = solver.Solve(c.x0, 0, c.target);
  solver.SetSearch(TimingSearch::kFast);
  const MpcResult fast = solver.Solve(c.x0, 0, c.target);
  solver.SetFastIncumbent(false);
  const MpcResult plain = solver.Solve(c.x0, 0, c.target);
  solver.SetSearch(TimingSearch::kMintim);
  const MpcResult mintim = solver.Solve(c.x0, 0, c.target);
  RC_TAG(ToString(exhaustive.status));
  RC_ASSERT(fast.status == exhaustive.status);
  RC_ASSERT(plain.status == exhaustive.status);
  if (exhaustive.status != MpcStatus::kOk) {
    RC_ASSERT(mintim.status != MpcStatus::kOk);
    RC_ASSERT(exhaustive.trajectory.empty());
    return;
  }
  RequireChecked(c, exhaustive);
  RequireChecked(c, fast);
  RequireChecked(c, plain);
  const double tol = 1e-7 * (1.0 + exhaustive.cost);
  RC_ASSERT(std::abs(fast.cost - exhaustive.cost) <= tol);
  RC_ASSERT(std::abs(plain.cost - exhaustive.cost) <= tol);
  if (mintim.status == MpcStatus::kOk) {
    RequireChecked(c, mintim);
    RC_ASSERT(mintim.cost >= exhaustive.cost - tol);
  }
  // No other timing is better (one random staircase, solved by the sparse interior point).
  const int n_eff = solver.EffectiveLookahead(0);
  const int pick = *rc::gen::inRange<int>(0, static_cast<int>(StaircaseCount(c.options.horizon, n_eff)));
  int index = 0;
  Timing chosen = NoSwitchTiming(c.options.lookahead, c.options.horizon);
  ForEachStaircase(c.options.horizon, n_eff, [&](const Timing& t) {
    if (index++ == pick) {
      for (int j = 0; j < n_eff; ++j) chosen.tau[j] = t.tau[j];
    }
  });
  const MpcResult one = solver.SolveTiming(c.x0, 0, c.target, chosen, QpFormulation::kSparse, QpBackend::kInteriorPoint);
  if (one.status == MpcStatus::kOk) {
    RequireChecked(c, one);
    RC_ASSERT(one.cost >= exhaustive.cost - 1e-6 * (1.0 + exhaustive.cost));
  }
}

}  // namespace
}  // namespace polystance::mpc
