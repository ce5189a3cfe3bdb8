// The reduced-model closed loop on the real scenarios (spec/mpc.md MPC-018) with the robust inner
// polyhedra of the stability module.
#include <gtest/gtest.h>

#include <cstdio>

#include "polystance/core/scenario_io.h"
#include "polystance/mpc/receding_horizon.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance::mpc {
namespace {

struct Plan {
  std::vector<StanceConstraints> stances;
  std::vector<StanceAction> actions;
  Scenario scenario;
};

Plan LoadPlan(const std::string& name) {
  Plan plan;
  const ScenarioLoadResult loaded =
      LoadScenarioFromFile(std::string(POLYSTANCE_SOURCE_DIR) + "/scenarios/" + name + ".json");
  EXPECT_TRUE(loaded.ok()) << loaded.ProblemReport();
  if (!loaded.ok()) return plan;
  plan.scenario = *loaded.scenario;
  for (std::size_t i = 0; i < plan.scenario.stances.size(); ++i) {
    const RobustPolyhedron p = ComputeRobustPolyhedron(plan.scenario, i);
    const auto& inner = p.projection.inner;
    EXPECT_FALSE(inner.halfspaces.empty()) << name << " stance " << i;
    if (inner.halfspaces.empty()) return plan;
    StanceConstraints s = StanceConstraintsFromPolytope(inner, plan.scenario.AccelerationPolytopeOf(i));
    plan.stances.push_back(std::move(s));
    plan.actions.push_back(plan.scenario.stances[i].action);
  }
  return plan;
}

void ExpectClosedLoopReachesTheEnd(const std::string& name, TargetPolicy policy) {
  const Plan plan = LoadPlan(name);
  ASSERT_FALSE(plan.stances.empty());
  MpcOptions o = MpcOptions::FromSettings(plan.scenario.mpc);
  o.search = TimingSearch::kFast;
  o.formulation = QpFormulation::kCondensed;
  o.backend = QpBackend::kActiveSetLazy;
  o.start_tolerance = 2e-3;
  RecedingHorizon probe(plan.stances, o, Vec3::Zero());
  const Vec3 final_target = plan.scenario.mpc.target.value_or(probe.centres().back());
  RecedingHorizon mpc(plan.stances, o, final_target, policy);
  ComState x0;
  x0.c = mpc.centres()[0];
  if (plan.scenario.mpc.initial_state) x0 = *plan.scenario.mpc.initial_state;
  ClosedLoopOptions loop;
  loop.max_time = 120.0;
  const ClosedLoopResult r = RunClosedLoop(mpc, plan.actions, x0, loop);
  std::printf("%s (%s): %s\n", name.c_str(), ToString(policy).c_str(), r.BriefReport().c_str());
  EXPECT_EQ(r.status, ClosedLoopStatus::kReachedLastStance) << r.BriefReport();
  EXPECT_EQ(static_cast<int>(r.switch_times.size()), static_cast<int>(plan.stances.size()) - 1);
  EXPECT_LT(r.max_violation, 2e-3) << r.BriefReport();
}

TEST(ClosedLoopScenarios, MPC_017_MPC_018_RidgeReachesTheLastStance) {
  ExpectClosedLoopReachesTheEnd("ridge", TargetPolicy::kNextCentre);
}
TEST(ClosedLoopScenarios, MPC_017_MPC_018_StairsHandrailReachesTheLastStance) {
  ExpectClosedLoopReachesTheEnd("stairs_handrail", TargetPolicy::kNextCentre);
}

}  // namespace
}  // namespace polystance::mpc
