// `polystance samples [NAME]`: list the embedded sample scenarios, or print one.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "polystance/core/samples.h"

namespace polystance::cli {
namespace {

const bool kRegistered = RegisterCommand({"samples", "List the embedded sample scenarios, or print one as JSON", [](CLI::App& app) {
  auto name = std::make_shared<std::string>();
  app.add_option("NAME", *name, "Sample to print");
  return std::function<int()>([name] {
    if (name->empty()) {
      for (const auto& n : SampleScenarioNames()) std::cout << n << "\n";
      return kExitOk;
    }
    try {
      std::cout << SampleScenarioText(*name);
    } catch (const std::invalid_argument& e) {
      std::cerr << "NAME: " << e.what() << "\n";
      return kExitUsage;
    }
    return kExitOk;
  });
}});

}  // namespace
}  // namespace polystance::cli
