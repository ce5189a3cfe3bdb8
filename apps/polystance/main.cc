// polystance: multi-contact CoM planning with robust-equilibrium guarantees (DESIGN.md §8).
#include <iostream>

#include "cli_common.h"

int main(int argc, char** argv) {
  using namespace polystance::cli;
  CLI::App app{"polystance: robust stability polyhedra, polyhedron MPC with optimal contact timings, "
               "whole-body simulation.\nSCENARIO is a scenario JSON file, or sample:NAME for an embedded sample."};
  app.set_version_flag("--version", std::string("polystance ") + POLYSTANCE_VERSION);
  app.require_subcommand(1);
  std::function<int()> action;
  for (const CommandSpec& spec : RegisteredCommands()) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    auto run = spec.setup(*sub);
    sub->final_callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  try {
    return action ? action() : kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
