// `polystance mpc SCENARIO [--horizon K] [--lookahead N] [--dt S] [--search mintim|exhaustive|fast]
// [--start-stance N0]` (DESIGN.md §8, spec/mpc.md): one MPC cycle over the robust inner
// polyhedra of the scenario's stances, from the scenario's initial state (or the centre of stance
// N0) toward its target (or the centre of the last stance of the window).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "polystance/mpc/mpc_solver.h"
#include "polystance/mpc/receding_horizon.h"
#include "polystance/stability/robust_polyhedron.h"

namespace polystance::cli {
namespace {

struct MpcCliOptions {
  std::string scenario;
  std::optional<int> horizon, lookahead;
  std::optional<double> dt;
  std::string search = "fast";
  int start_stance = 0;
  Format format = Format::kJson;
};

nlohmann::json Vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

int RunMpc(const MpcCliOptions& o) {
  auto scenario = LoadScenarioArgument(o.scenario);
  if (!scenario) return kExitUsage;
  mpc::MpcOptions options = mpc::MpcOptions::FromSettings(scenario->mpc);
  if (o.horizon) options.horizon = *o.horizon;
  if (o.lookahead) options.lookahead = *o.lookahead;
  if (o.dt) options.dt = *o.dt;
  if (!mpc::ParseTimingSearch(o.search, &options.search)) {
    std::cerr << "--search: must be mintim, exhaustive or fast, got " << o.search << "\n";
    return kExitUsage;
  }
  options.formulation = mpc::QpFormulation::kCondensed;
  options.backend = mpc::QpBackend::kActiveSetLazy;
  std::string why;
  if (!options.Validate(&why)) {
    std::cerr << "--" << why << "\n";
    return kExitUsage;
  }
  const int num_stances = static_cast<int>(scenario->stances.size());
  if (o.start_stance < 0 || o.start_stance >= num_stances) {
    std::cerr << "--start-stance: " << o.start_stance << " outside 0.." << num_stances - 1 << "\n";
    return kExitUsage;
  }
  nlohmann::json out;
  // Stance polyhedra: the certified inner approximation of each stance (stability module).
  std::vector<mpc::StanceConstraints> stances;
  double polyhedra_ms = 0.0;
  for (int i = 0; i < num_stances; ++i) {
    const RobustPolyhedron p = ComputeRobustPolyhedron(*scenario, static_cast<std::size_t>(i));
    polyhedra_ms += p.time_ms;
    const geometry::Polytope3d& inner = p.projection.inner;
    if (inner.empty() || inner.halfspaces.empty()) {
      out = {{"status", "infeasible"},
             {"message", "stance " + scenario->stances[i].name + ": no robust inner polyhedron (" +
                             std::string(ToString(p.status())) + ")"},
             {"timings", nlohmann::json::array()}, {"cost", nullptr}, {"qp_solves", 0}, {"time_ms", 0.0},
             {"polyhedra_ms", polyhedra_ms}, {"trajectory", nlohmann::json::array()}};
      if (o.format == Format::kJson) PrintJson(out);
      else std::cout << out["status"].get<std::string>() << ": " << out["message"].get<std::string>() << "\n";
      return kExitOk;
    }
    mpc::StanceConstraints s = mpc::StanceConstraintsFromPolytope(inner, scenario->AccelerationPolytopeOf(i));
    stances.push_back(std::move(s));
  }
  const Vec3 final_target = scenario->mpc.target.value_or(Vec3::Zero());
  mpc::RecedingHorizon driver(stances, options, final_target,
                              scenario->mpc.target ? mpc::TargetPolicy::kWindowCentre : mpc::TargetPolicy::kWindowCentre);
  ComState x0;
  if (scenario->mpc.initial_state && o.start_stance == 0) {
    x0 = *scenario->mpc.initial_state;
  } else {
    x0.c = driver.centres()[o.start_stance];
  }
  // Without a scenario target, aim at the centre of the last stance in the window.
  const Vec3 target = scenario->mpc.target
                          ? driver.TargetFor(o.start_stance)
                          : driver.centres()[std::min(o.start_stance + options.lookahead, num_stances - 1)];
  const mpc::MpcResult& r = driver.solver().Solve(x0, o.start_stance, target);
  nlohmann::json trajectory = nlohmann::json::array();
  for (const mpc::TrajectoryPoint& p : r.trajectory) {
    trajectory.push_back({{"t", p.t}, {"c", Vec(p.c)}, {"cd", Vec(p.cd)}, {"cdd", Vec(p.cdd)}, {"jerk", Vec(p.jerk)},
                          {"stance", p.stance}});
  }
  nlohmann::json timings = nlohmann::json::array();
  for (int j = 0; j < r.timings.size; ++j) timings.push_back(r.timings.tau[j]);
  out = {{"status", mpc::ToString(r.status)},
         {"search", mpc::ToString(r.search)},
         {"timings", timings},
         {"cost", r.status == mpc::MpcStatus::kOk ? nlohmann::json(r.cost) : nlohmann::json(nullptr)},
         {"qp_solves", r.qp_solves},
         {"qp_infeasible", r.qp_infeasible},
         {"time_ms", r.time_ms},
         {"polyhedra_ms", polyhedra_ms},
         {"start_stance", o.start_stance},
         {"target", Vec(target)},
         {"trajectory", trajectory}};
  if (!r.message.empty()) out["message"] = r.message;
  if (o.format == Format::kJson) {
    PrintJson(out);
  } else {
    std::cout << r.BriefReport() << "\n";
  }
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"mpc", "One polyhedron-MPC cycle with optimal transition timings", [](CLI::App& app) {
  auto o = std::make_shared<MpcCliOptions>();
  app.add_option("SCENARIO", o->scenario, "Scenario JSON file or sample:NAME")->required();
  app.add_option("--horizon", o->horizon, "K steps (default: the scenario's)");
  app.add_option("--lookahead", o->lookahead, "N stance switches ahead (default: the scenario's)");
  app.add_option("--dt", o->dt, "Step [s] (default: the scenario's)");
  app.add_option("--search", o->search, "mintim | exhaustive | fast")
      ->check(CLI::IsMember({"mintim", "exhaustive", "fast"}))->capture_default_str();
  app.add_option("--start-stance", o->start_stance, "Index N0 of the current stance")->capture_default_str();
  AddFormatOption(app, o->format);
  return std::function<int()>([o] { return RunMpc(*o); });
}});

}  // namespace
}  // namespace polystance::cli
