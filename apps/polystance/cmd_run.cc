// `polystance run [SCENARIO] [--output DIR]`: the main job — the deepest pipeline that exists, on
// the embedded default scenario unless one is given (spec/cli.md CLI-003): load + validate +
// stance summary; the robust CoM polyhedron of every stance; the reduced-model closed loop (the
// point mass follows the polyhedron MPC, re-solved at 20 Hz, the FSM advancing through the
// stances); a terminal summary, the trajectory as JSON and CSV, and SVG plots.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.h"
#include "polystance/core/samples.h"
#include "polystance/core/scenario_summary.h"
#include "polystance/geometry/mesh_io.h"
#include "polystance/mpc/receding_horizon.h"
#include "polystance/stability/robust_polyhedron.h"
#include "svg_plot.h"

namespace polystance::cli {
namespace {

struct RunOptions {
  std::string scenario = "sample:" + std::string(kDefaultScenario);
  std::string output = "out/run";
  double precision = ProjectionOptions{}.precision;
  double max_time = 120.0;
};

bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

nlohmann::json Vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

// Robust polyhedra of every stance: a table on the terminal, polyhedra.json and one OFF mesh of
// the inner polyhedron per stance in `dir`.
std::vector<RobustPolyhedron> RunPolyhedra(const Scenario& scenario, double precision,
                                           const std::filesystem::path& dir, bool* written) {
  RobustPolyhedronOptions options;
  options.projection.precision = precision;
  std::vector<RobustPolyhedron> polyhedra;
  nlohmann::json all = nlohmann::json::array();
  std::printf("\nrobust CoM polyhedra (precision %g m^3):\n  %-22s %-18s %8s %10s %10s %9s %5s %9s\n", precision,
              "stance", "status", "vertices", "vol(I) m3", "gap m3", "Hausd. m", "LPs", "ms");
  for (std::size_t i = 0; i < scenario.stances.size(); ++i) {
    RobustPolyhedron r = ComputeRobustPolyhedron(scenario, i, options);
    const auto& p = r.projection;
    std::printf("  %-22s %-18s %8zu %10.5f %10.2e %9.2e %5d %9.2f\n", r.stance.c_str(), ToString(p.status),
                p.inner.vertices.size(), p.inner_volume, p.gap_volume, r.hausdorff, p.support_queries, r.time_ms);
    // Inner and outer, so that `polystance verify polyhedra.json SCENARIO` can certify the file.
    all.push_back({{"stance", r.stance}, {"status", ToString(p.status)},
                   {"inner", PolytopeJson(p.inner, p.inner_volume)},
                   {"outer", PolytopeJson(p.outer, p.outer_volume)},
                   {"gap", {{"volume", p.gap_volume}, {"hausdorff", r.hausdorff}}},
                   {"lp_solves", p.support_queries}, {"time_ms", r.time_ms}});
    std::string error;
    if (!p.inner.empty() &&
        !geometry::WriteMeshFile((dir / ("polyhedron_" + r.stance + ".off")).string(), p.inner, &error)) {
      *written = false;
    }
    polyhedra.push_back(std::move(r));
  }
  *written = *written && WriteFile(dir / "polyhedra.json", nlohmann::json{{"scenario", scenario.name},
                                                                         {"precision", precision},
                                                                         {"polyhedra", all}}.dump(2) + "\n");
  return polyhedra;
}

// The closed loop over the inner polyhedra; writes trajectory.{json,csv} and the SVG plots.
bool RunLoop(const Scenario& scenario, const std::vector<RobustPolyhedron>& polyhedra, double max_time,
             const std::filesystem::path& dir, mpc::ClosedLoopResult* result) {
  std::vector<mpc::StanceConstraints> stances;
  std::vector<StanceAction> actions;
  for (std::size_t i = 0; i < polyhedra.size(); ++i) {
    if (polyhedra[i].projection.inner.halfspaces.empty()) {
      std::printf("\nclosed loop not run: stance %s has no robust inner polyhedron (%s)\n",
                  polyhedra[i].stance.c_str(), ToString(polyhedra[i].status()));
      return true;
    }
    stances.push_back(mpc::StanceConstraintsFromPolytope(polyhedra[i].projection.inner, scenario.AccelerationPolytopeOf(i)));
    actions.push_back(scenario.stances[i].action);
  }
  mpc::MpcOptions options = mpc::MpcOptions::FromSettings(scenario.mpc);
  options.search = mpc::TimingSearch::kFast;
  options.formulation = mpc::QpFormulation::kCondensed;
  options.backend = mpc::QpBackend::kActiveSetLazy;
  options.start_tolerance = 2e-3;  // the scenario's start may sit on the inner approximation's face
  mpc::RecedingHorizon probe(stances, options, Vec3::Zero());
  const Vec3 final_target = scenario.mpc.target.value_or(probe.centres().back());
  mpc::RecedingHorizon driver(stances, options, final_target, mpc::TargetPolicy::kNextCentre);
  ComState x0;
  x0.c = driver.centres()[0];
  if (scenario.mpc.initial_state) x0 = *scenario.mpc.initial_state;
  mpc::ClosedLoopOptions loop;
  loop.max_time = max_time;
  *result = mpc::RunClosedLoop(driver, actions, x0, loop);
  std::printf("\nreduced-model closed loop (MPC at 20 Hz, control at 200 Hz, fast timing search):\n  %s\n",
              result->BriefReport().c_str());

  // Trajectory files.
  nlohmann::json samples = nlohmann::json::array();
  std::ostringstream csv;
  csv << "t,stance,cx,cy,cz,cdx,cdy,cdz,cddx,cddy,cddz,jx,jy,jz\n";
  for (const auto& s : result->samples) {
    samples.push_back({{"t", s.t}, {"stance", s.stance}, {"c", Vec(s.x.c)}, {"cd", Vec(s.x.cd)}, {"cdd", Vec(s.x.cdd)},
                       {"jerk", Vec(s.jerk)}});
    csv << s.t << "," << s.stance;
    for (const Vec3* v : {&s.x.c, &s.x.cd, &s.x.cdd, &s.jerk}) csv << "," << v->x() << "," << v->y() << "," << v->z();
    csv << "\n";
  }
  const nlohmann::json trajectory = {{"scenario", scenario.name}, {"status", mpc::ToString(result->status)},
                                     {"message", result->message}, {"switch_times", result->switch_times},
                                     {"mpc_cycles", result->mpc_cycles}, {"mpc_failures", result->mpc_failures},
                                     {"qp_solves", result->qp_solves}, {"max_mpc_ms", result->max_mpc_ms},
                                     {"mean_mpc_ms", result->mean_mpc_ms}, {"max_violation", result->max_violation},
                                     {"samples", samples}};
  bool ok = WriteFile(dir / "trajectory.json", trajectory.dump(1) + "\n") && WriteFile(dir / "trajectory.csv", csv.str());

  // Plots: the CoM path through the polyhedra from above and from the side; c, ċ, c̈ over time.
  for (const auto& [file, title, a, b, a_label, b_label] :
       {std::tuple{"path_top.svg", "CoM path over the inner polyhedra, top view", 0, 1, "x [m]", "y [m]"},
        std::tuple{"path_side.svg", "CoM path over the inner polyhedra, side view", 0, 2, "x [m]", "z [m]"}}) {
    PathPlot plot{title, a_label, b_label, {}, {}, {}};
    for (const auto& p : polyhedra) {
      std::vector<Point2> shadow;
      for (const auto& v : p.projection.inner.vertices) shadow.push_back({v[a], v[b]});
      plot.polygons.push_back(ConvexHull2(shadow));
      plot.polygon_labels.push_back(p.stance);
    }
    for (const auto& s : result->samples) plot.path.push_back({s.x.c[a], s.x.c[b]});
    ok = ok && WriteFile(dir / file, RenderSvg(plot));
  }
  TimePlot time_plot{"CoM position, velocity and acceleration (" + scenario.name + ")", {}, {}, result->switch_times};
  TimeSeries c{"c [m]", {}}, cd{"cd [m/s]", {}}, cdd{"cdd [m/s^2]", {}};
  for (const auto& s : result->samples) {
    time_plot.time.push_back(s.t);
    for (int k = 0; k < 3; ++k) {
      c.values[k].push_back(s.x.c[k]);
      cd.values[k].push_back(s.x.cd[k]);
      cdd.values[k].push_back(s.x.cdd[k]);
    }
  }
  time_plot.panels = {c, cd, cdd};
  return ok && WriteFile(dir / "com_vs_time.svg", RenderSvg(time_plot));
}

int RunMain(const RunOptions& options) {
  auto scenario = LoadScenarioArgument(options.scenario);
  if (!scenario) return kExitUsage;
  const std::filesystem::path dir(options.output);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    std::cerr << "--output: cannot create directory " << dir << ": " << error.message() << "\n";
    return kExitUsage;
  }
  const std::string description = DescribeScenario(*scenario);
  std::cout << description << std::flush;
  bool written = WriteFile(dir / "summary.txt", description) &&
                 WriteFile(dir / "summary.json", SummarizeScenario(*scenario).dump(2) + "\n") &&
                 WriteFile(dir / "scenario.json", ScenarioToJson(*scenario).dump(2) + "\n");
  const auto polyhedra = RunPolyhedra(*scenario, options.precision, dir, &written);
  mpc::ClosedLoopResult loop;
  written = written && RunLoop(*scenario, polyhedra, options.max_time, dir, &loop);
  if (!written) {
    std::cerr << "--output: cannot write into " << dir << "\n";
    return kExitUsage;
  }
  std::cout << "\noutputs written to " << std::filesystem::absolute(dir).string() << "/\n"
            << "  summary.txt, summary.json    the stances\n"
            << "  scenario.json                the scenario as loaded, normalised\n"
            << "  polyhedra.json, polyhedron_<stance>.off   robust CoM polyhedra (inner) per stance\n"
            << "  trajectory.json, trajectory.csv           the closed-loop CoM trajectory at 200 Hz\n"
            << "  path_top.svg, path_side.svg, com_vs_time.svg   plots\n";
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"run", "Run the pipeline on a scenario (default: the embedded default scenario)", [](CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  app.add_option("SCENARIO", options->scenario, "Scenario JSON file or sample:NAME")->capture_default_str();
  app.add_option("--output", options->output, "Directory for the outputs")->capture_default_str();
  app.add_option("--precision", options->precision, "Polyhedron precision: vol(outer) - vol(inner) [m^3]")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--max-time", options->max_time, "Closed loop: give up after this simulated time [s]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  return std::function<int()>([options] { return RunMain(*options); });
}});

}  // namespace
}  // namespace polystance::cli
