// `polystance validate SCENARIO`: load, check, print a summary (exit 0) or the problems (exit 2).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "polystance/core/scenario_summary.h"

namespace polystance::cli {
namespace {

struct ValidateOptions {
  std::string scenario;
  Format format = Format::kJson;
};

int RunValidate(const ValidateOptions& options) {
  auto scenario = LoadScenarioArgument(options.scenario);
  if (!scenario) return kExitUsage;
  if (options.format == Format::kText) {
    std::cout << "valid: " << options.scenario << "\n" << DescribeScenario(*scenario);
  } else {
    nlohmann::json out = SummarizeScenario(*scenario);
    out["valid"] = true;
    PrintJson(out);
  }
  return kExitOk;
}

const bool kRegistered = RegisterCommand({"validate", "Check a scenario file and summarise its stances", [](CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  app.add_option("SCENARIO", options->scenario, "Scenario JSON file or sample:NAME")->required();
  AddFormatOption(app, options->format);
  return std::function<int()>([options] { return RunValidate(*options); });
}});

}  // namespace
}  // namespace polystance::cli
