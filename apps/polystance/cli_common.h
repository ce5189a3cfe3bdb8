#pragma once
// The command-line front end: subcommand registry, exit codes, shared argument handling.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "polystance/core/scenario_io.h"
#include "polystance/geometry/polytope_3.h"

namespace polystance::cli {

// DESIGN.md §8: 2 for usage or input errors, never for a mathematical outcome.
inline constexpr int kExitOk = 0;
inline constexpr int kExitNegative = 1;  // e.g. `verify`: the result is not certified
inline constexpr int kExitUsage = 2;

/// A subcommand's setup: declares its options on `app` and returns the action to run.
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandSpec {
  std::string name;
  std::string description;
  CommandSetup setup;
};

/// Called from a static initializer in each cmd_*.cc; returns true.
bool RegisterCommand(CommandSpec spec);
std::vector<CommandSpec>& RegisteredCommands();

/// Output format shared by all subcommands (`--format json|text`, default json).
enum class Format { kJson, kText };
void AddFormatOption(CLI::App& app, Format& format);

/// Loads SCENARIO: a file path, or `sample:NAME` for an embedded sample. On failure prints one
/// line per problem to stderr and returns nullopt (the caller exits with kExitUsage).
std::optional<Scenario> LoadScenarioArgument(const std::string& argument);

/// The index of stance `name` in `scenario`; otherwise prints `--stance: no stance called …` with
/// the known names on stderr and returns nullopt (the caller exits with kExitUsage).
std::optional<std::size_t> StanceArgument(const Scenario& scenario, const std::string& name);

/// A polytope as JSON (DESIGN.md §8): vertices, faces, halfspaces [nx, ny, nz, b] (nᵀc ≤ b),
/// box_halfspaces (indices of the CoM-box faces) and volume — what `verify` reads back.
nlohmann::json PolytopeJson(const geometry::Polytope3d& polytope, double volume);

/// Prints `document` to stdout, pretty, with a trailing newline.
void PrintJson(const nlohmann::json& document);

}  // namespace polystance::cli
