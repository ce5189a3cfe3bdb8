// `polystance run [SCENARIO] [--output DIR]`: the main job — the deepest pipeline that exists, on
// the embedded default scenario unless one is given. Now: load + validate + stance summary.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "polystance/core/samples.h"
#include "polystance/core/scenario_summary.h"

namespace polystance::cli {
namespace {

struct RunOptions {
  std::string scenario = "sample:" + std::string(kDefaultScenario);
  std::string output = "out/run";
};

bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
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
  std::cout << description;
  const bool written = WriteFile(dir / "summary.txt", description) &&
                       WriteFile(dir / "summary.json", SummarizeScenario(*scenario).dump(2) + "\n") &&
                       WriteFile(dir / "scenario.json", ScenarioToJson(*scenario).dump(2) + "\n");
  if (!written) {
    std::cerr << "--output: cannot write into " << dir << "\n";
    return kExitUsage;
  }
  std::cout << "\noutputs written to " << std::filesystem::absolute(dir).string()
            << "/ (summary.txt, summary.json, scenario.json: the scenario as loaded, normalised)\n";
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"run", "Run the pipeline on a scenario (default: the embedded default scenario)", [](CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  app.add_option("SCENARIO", options->scenario, "Scenario JSON file or sample:NAME")->capture_default_str();
  app.add_option("--output", options->output, "Directory for the outputs")->capture_default_str();
  return std::function<int()>([options] { return RunMain(*options); });
}});

}  // namespace
}  // namespace polystance::cli
