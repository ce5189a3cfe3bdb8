// `polystance robust SCENARIO --stance NAME --com X,Y,Z` (DESIGN.md §8, spec/stability.md STB-010):
// robust or not, the margin, and the evidence — witness forces with their Newton–Euler residual,
// or an infeasibility certificate with its gap — both recomputed from the scenario data; with
// `--exact-cones`, also the exact-cone oracle's forces (spec/cone_oracle.md, spec/cli.md).
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.h"
#include "polystance/cone_oracle/exact_cone_oracle.h"
#include "polystance/stability/robust_lp.h"

namespace polystance::cli {
namespace {

struct RobustOptions {
  std::string scenario;
  std::string stance;
  std::string com;
  bool no_margin = false;
  bool exact_cones = false;
  Format format = Format::kJson;
};

// "X,Y,Z": exactly three finite numbers separated by commas (spaces allowed).
std::optional<Vec3> ParseCom(const std::string& text) {
  Vec3 c;
  std::size_t start = 0;
  for (int a = 0; a < 3; ++a) {
    const std::size_t end = a < 2 ? text.find(',', start) : text.size();
    if (end == std::string::npos) return std::nullopt;
    const std::string item = text.substr(start, end - start);
    std::size_t used = 0;
    double value;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used != item.size() || !std::isfinite(value)) return std::nullopt;
    c[a] = value;
    start = end + 1;
  }
  return c;
}

nlohmann::json ToJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

int RunRobust(const RobustOptions& options) {
  auto scenario = LoadScenarioArgument(options.scenario);
  if (!scenario) return kExitUsage;
  const auto index = scenario->FindStance(options.stance);
  if (!index) {
    std::string known;
    for (const Stance& s : scenario->stances) known += (known.empty() ? "" : ", ") + s.name;
    std::cerr << "--stance: no stance called '" << options.stance << "' (stances: " << known << ")\n";
    return kExitUsage;
  }
  const auto com = ParseCom(options.com);
  if (!com) {
    std::cerr << "--com: expected three finite numbers X,Y,Z, got '" << options.com << "'\n";
    return kExitUsage;
  }
  const Stance& stance = scenario->stances[*index];
  const auto start = std::chrono::steady_clock::now();
  RobustLp lp(RobustModel(*scenario, stance));
  const RobustnessResult result = lp.Check(*com, !options.no_margin);
  const double time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::optional<ExactConeResult> exact;
  if (options.exact_cones) exact = FindExactConeForces(lp.model(), *com);

  // Which contact each unilateral point comes from (MOD-002 order).
  std::vector<std::pair<std::string, int>> origin;
  for (const Contact& contact : stance.contacts) {
    const int count = static_cast<int>(contact.UnilateralPoints().size());
    for (int k = 0; k < count; ++k) origin.emplace_back(contact.name(), k);
  }
  const RobustModel& model = lp.model();
  // Per vertex of G its acceleration and the force on every unilateral point.
  auto vertex_forces = [&](const RobustWitness& witness) {
    nlohmann::json vertices = nlohmann::json::array();
    for (std::size_t j = 0; j < model.num_vertices(); ++j) {
      nlohmann::json forces = nlohmann::json::array();
      for (std::size_t i = 0; i < model.num_points(); ++i)
        forces.push_back({{"contact", origin[i].first},
                          {"point", origin[i].second},
                          {"position", ToJson(model.points()[i].position)},
                          {"force", ToJson(witness.forces[j][i])}});
      vertices.push_back({{"acceleration", ToJson(model.accelerations()[j])}, {"forces", forces}});
    }
    return vertices;
  };
  nlohmann::json out;
  out["robust"] = result.robust;
  out["stance"] = stance.name;
  out["com"] = ToJson(*com);
  if (options.no_margin) {
    out["margin"] = nullptr;
  } else {
    out["margin"] = std::isfinite(result.margin) ? nlohmann::json(result.margin) : nlohmann::json(nullptr);
    out["margin_status"] = ToString(result.margin_status);
  }
  out["lp_status"] = ToString(result.lp_status);
  out["message"] = result.message;
  out["iterations"] = result.iterations;
  out["time_ms"] = time_ms;
  if (result.witness) {
    out["witness"] = {{"newton_euler_residual", result.witness_check.newton_euler_residual},
                      {"cone_violation", result.witness_check.cone_violation},
                      {"vertices", vertex_forces(*result.witness)}};
  }
  if (exact) {
    out["exact_cones"] = {{"status", ToString(exact->status)},
                          {"message", exact->message},
                          {"newton_euler_residual", exact->check.newton_euler_residual},
                          {"cone_violation", exact->check.cone_violation},
                          {"iterations", exact->iterations},
                          {"time_ms", exact->time_ms},
                          {"forces", vertex_forces(exact->forces)}};
  }
  if (result.certificate) {
    nlohmann::json multipliers = nlohmann::json::array();
    for (std::size_t j = 0; j < model.num_vertices(); ++j) {
      const auto& m = result.certificate->multipliers[j];
      multipliers.push_back({{"acceleration", ToJson(model.accelerations()[j])},
                             {"force", ToJson(Vec3(m.head<3>()))},
                             {"moment", ToJson(Vec3(m.tail<3>()))}});
    }
    out["certificate"] = {{"gap", result.certificate_check.gap},
                          {"relative_gap", result.certificate_check.relative_gap},
                          {"valid", result.certificate_check.valid(0.0)},
                          {"multipliers", multipliers}};
  }
  if (options.format == Format::kText) {
    std::cout << (result.robust ? "robust" : "not robust") << ": stance " << stance.name << ", com "
              << com->transpose() << "\n";
    if (!options.no_margin) std::cout << "margin: " << result.margin << "\n";
    if (result.witness)
      std::cout << "witness: Newton-Euler residual " << result.witness_check.newton_euler_residual
                << ", cone violation " << result.witness_check.cone_violation << "\n";
    if (result.certificate)
      std::cout << "certificate: gap " << result.certificate_check.gap << " (relative "
                << result.certificate_check.relative_gap << ")\n";
    if (!result.witness && !result.certificate) std::cout << result.message << "\n";
    if (exact) std::cout << exact->BriefReport() << "\n";
  } else {
    PrintJson(out);
  }
  return kExitOk;
}

const bool kRegistered = RegisterCommand(
    {"robust", "Is a CoM position in robust equilibrium for a stance? Witness forces or a certificate",
     [](CLI::App& app) {
       auto options = std::make_shared<RobustOptions>();
       app.add_option("SCENARIO", options->scenario, "Scenario JSON file or sample:NAME")->required();
       app.add_option("--stance", options->stance, "Stance name")->required();
       app.add_option("--com", options->com, "CoM position X,Y,Z [m]")->required();
       app.add_flag("--no-margin", options->no_margin, "Skip the margin LP");
       app.add_flag("--exact-cones", options->exact_cones,
                    "Also search forces in the exact (circular) friction cones (Ceres; found is a proof)");
       AddFormatOption(app, options->format);
       return std::function<int()>([options] { return RunRobust(*options); });
     }});

}  // namespace
}  // namespace polystance::cli
