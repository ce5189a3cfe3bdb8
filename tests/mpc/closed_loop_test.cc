// Receding-horizon driver and the reduced-model closed loop (spec/mpc.md MPC-016 … MPC-018) on a
// synthetic plan of nested boxes: A ⊂ AB ⊃ B ⊂ BC ⊃ C (add, remove, add, remove).
#include <gtest/gtest.h>

#include <cstdio>

#include "polystance/mpc/receding_horizon.h"
#include "polystance/mpc/trajectory_checker.h"
#include "polystance/testing/mpc_synthetic.h"

namespace polystance::mpc {
namespace {

std::vector<StanceConstraints> NestedBoxes(const AccelerationPolytope& g) {
  std::vector<StanceConstraints> s;
  const double lo_y = -0.15, hi_y = 0.15, lo_z = 0.7, hi_z = 0.9;
  const double xs[][2] = {{0.0, 0.4}, {0.0, 0.8}, {0.4, 0.8}, {0.4, 1.2}, {0.8, 1.2}};
  for (const auto& x : xs) s.push_back(testing::BoxStance(Vec3(x[0], lo_y, lo_z), Vec3(x[1], hi_y, hi_z), g));
  return s;
}

const std::vector<StanceAction> kActions = {StanceAction::kInitial, StanceAction::kAdd, StanceAction::kRemove,
                                            StanceAction::kAdd, StanceAction::kRemove};

MpcOptions LoopOptions() {
  MpcOptions o;
  o.horizon = 10;
  o.lookahead = 2;
  o.search = TimingSearch::kFast;
  o.formulation = QpFormulation::kCondensed;
  o.backend = QpBackend::kActiveSet;
  // Between grid points the cubic may bulge out of P by ~1e−4 m; the next cycle starts there.
  o.start_tolerance = 2e-3;
  return o;
}

TEST(RecedingHorizon, MPC_016_CommandIsTheFirstPointOfTheCheckedPlan) {
  const auto stances = NestedBoxes(testing::OctahedronG(0.6));
  RecedingHorizon mpc(stances, LoopOptions(), Vec3(1.0, 0.0, 0.8));
  ComState x0;
  x0.c = Vec3(0.2, 0.0, 0.8);
  const MpcCommand& cmd = mpc.Step(x0, 0);
  ASSERT_EQ(cmd.status, MpcStatus::kOk) << cmd.message;
  const MpcResult& r = mpc.solver().result();
  const TrajectoryCheck check = CheckTrajectory(stances, mpc.solver().options(), x0, 0, cmd.target, r);
  EXPECT_TRUE(check.ok) << check.Report();
  EXPECT_EQ(cmd.next.c, r.trajectory[1].c);
  EXPECT_EQ(cmd.next.cdd, r.trajectory[1].cdd);
  EXPECT_EQ(cmd.jerk, r.trajectory[0].jerk);
  ASSERT_EQ(cmd.switch_times.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    if (r.timings.tau[j] < 10) {
      EXPECT_DOUBLE_EQ(cmd.switch_times[j], (r.timings.tau[j] + 1) * 0.15);
    } else {
      EXPECT_TRUE(std::isinf(cmd.switch_times[j]));
    }
  }
  // Target policy MPC-017: the centre of stance N0 + N while the last stance is out of the window.
  EXPECT_LT((cmd.target - Vec3(0.6, 0.0, 0.8)).norm(), 1e-9);
  EXPECT_LT((mpc.TargetFor(2) - Vec3(1.0, 0.0, 0.8)).norm(), 1e-12);  // last stance in the window
  // An earliest switch restricts τ_1.
  const MpcCommand& late = mpc.Step(x0, 0, 4);
  ASSERT_EQ(late.status, MpcStatus::kOk);
  EXPECT_GE(late.timings.tau[0], 4);
  EXPECT_THROW(mpc.Step(x0, 0, 11), std::invalid_argument);
}

void ExpectReachesLastStance(const AccelerationPolytope& g, const ComState& x0) {
  const auto stances = NestedBoxes(g);
  RecedingHorizon mpc(stances, LoopOptions(), Vec3(1.0, 0.0, 0.8));
  const ClosedLoopResult r = RunClosedLoop(mpc, kActions, x0);
  std::printf("%s\n", r.BriefReport().c_str());
  ASSERT_EQ(r.status, ClosedLoopStatus::kReachedLastStance) << r.BriefReport();
  EXPECT_EQ(r.switch_times.size(), 4u);
  EXPECT_EQ(r.samples.back().stance, 4);
  EXPECT_EQ(r.mpc_failures, 0) << r.BriefReport();
  // Never leaving the current polyhedron, at the control rate (grid points are exact; between
  // them the cubic may bulge by less than this).
  EXPECT_LT(r.max_violation, 1e-3) << r.BriefReport();
  // The stance sequence is monotone by one, and c̈ stays in G at the control rate.
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const int ds = r.samples[i].stance - r.samples[i - 1].stance;
    EXPECT_TRUE(ds == 0 || ds == 1);
    const StanceConstraints& s = stances[r.samples[i].stance];
    if (s.h_g.rows()) {
      EXPECT_LE(MaxViolation(s.h_g, s.b_g, r.samples[i].x.cdd), 1e-6) << "t = " << r.samples[i].t;
    }
  }
  // The add transitions waited for the end-effector motion (≥ min_swing_time after entry).
  const double entries[] = {0.0, r.switch_times[0], r.switch_times[1], r.switch_times[2]};
  EXPECT_GE(r.switch_times[0] - entries[0], 0.3 - 1e-9);
  EXPECT_GE(r.switch_times[2] - entries[2], 0.3 - 1e-9);
}

TEST(ClosedLoop, MPC_017_MPC_018_ReachesTheLastStanceWithOctahedralG) {
  ComState x0;
  x0.c = Vec3(0.1, 0.05, 0.8);
  ExpectReachesLastStance(testing::OctahedronG(0.6), x0);
}

TEST(ClosedLoop, MPC_018_ReachesTheLastStanceWithThePapersPlanarG) {
  ComState x0;
  x0.c = Vec3(0.1, -0.05, 0.8);
  ExpectReachesLastStance(testing::PaperSquareG(0.5), x0);
}

TEST(ClosedLoop, MPC_018_InfeasibleStartStopsWithTheReason) {
  const auto stances = NestedBoxes(testing::OctahedronG(0.6));
  RecedingHorizon mpc(stances, LoopOptions(), Vec3(1.0, 0.0, 0.8));
  ComState x0;
  x0.c = Vec3(2.0, 0.0, 0.8);
  const ClosedLoopResult r = RunClosedLoop(mpc, kActions, x0);
  EXPECT_EQ(r.status, ClosedLoopStatus::kMpcFailed);
  EXPECT_NE(r.message.find("infeasible start"), std::string::npos) << r.message;
  ClosedLoopOptions bad;
  bad.mpc_period = 0.0123;
  EXPECT_EQ(RunClosedLoop(mpc, kActions, x0, bad).status, ClosedLoopStatus::kInvalidOptions);
  EXPECT_THROW(RunClosedLoop(mpc, {StanceAction::kInitial}, x0), std::invalid_argument);
}

}  // namespace
}  // namespace polystance::mpc
