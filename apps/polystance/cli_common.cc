#include "cli_common.h"

#include <iostream>

#include "polystance/core/samples.h"

namespace polystance::cli {

std::vector<CommandSpec>& RegisteredCommands() {
  static std::vector<CommandSpec> commands;
  return commands;
}

bool RegisterCommand(CommandSpec spec) {
  RegisteredCommands().push_back(std::move(spec));
  return true;
}

void AddFormatOption(CLI::App& app, Format& format) {
  app.add_option("--format", format, "Output format on stdout")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Format>{{"json", Format::kJson}, {"text", Format::kText}},
                                          CLI::ignore_case))
      ->default_str("json");
}

std::optional<Scenario> LoadScenarioArgument(const std::string& argument) {
  ScenarioLoadResult result;
  const std::string prefix = "sample:";
  if (argument.rfind(prefix, 0) == 0) {
    const std::string name = argument.substr(prefix.size());
    std::string_view text;
    try {
      text = SampleScenarioText(name);
    } catch (const std::invalid_argument&) {
      std::string known;
      for (const auto& n : SampleScenarioNames()) known += (known.empty() ? "" : ", ") + n;
      std::cerr << "SCENARIO: no embedded sample called '" << name << "' (samples: " << known << ")\n";
      return std::nullopt;
    }
    result = LoadScenarioFromString(text);
  } else {
    result = LoadScenarioFromFile(argument);
  }
  if (!result.ok()) {
    std::cerr << result.ProblemReport();
    return std::nullopt;
  }
  return result.scenario;
}

std::optional<std::size_t> StanceArgument(const Scenario& scenario, const std::string& name) {
  if (auto index = scenario.FindStance(name)) return index;
  std::string known;
  for (const Stance& s : scenario.stances) known += (known.empty() ? "" : ", ") + s.name;
  std::cerr << "--stance: no stance called '" << name << "' (stances: " << known << ")\n";
  return std::nullopt;
}

void PrintJson(const nlohmann::json& document) { std::cout << document.dump(2) << "\n"; }

nlohmann::json PolytopeJson(const geometry::Polytope3d& p, double volume) {
  nlohmann::json vertices = nlohmann::json::array(), halfspaces = nlohmann::json::array(),
                 from_box = nlohmann::json::array();
  for (const auto& v : p.vertices) vertices.push_back({v.x, v.y, v.z});
  for (std::size_t k = 0; k < p.halfspaces.size(); ++k) {
    const auto& h = p.halfspaces[k];
    halfspaces.push_back({h.normal.x, h.normal.y, h.normal.z, h.offset});
    if (h.origin == geometry::HalfspaceOrigin::kBox) from_box.push_back(k);
  }
  return {{"vertices", vertices}, {"faces", p.faces}, {"halfspaces", halfspaces}, {"box_halfspaces", from_box},
          {"volume", volume}};
}

}  // namespace polystance::cli
