#pragma once
/// \file Reading and writing scenario files (DESIGN.md §8): JSON text → schema validation →
/// semantic checks → Scenario, or the list of every problem found; never a partial result.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "polystance/core/scenario.h"

namespace polystance {

enum class ScenarioLoadStatus { kNotRun, kOk, kInvalidInput, kIoError };

struct ScenarioLoadResult {
  ScenarioLoadStatus status = ScenarioLoadStatus::kNotRun;
  std::optional<Scenario> scenario;      ///< set iff status == kOk
  std::vector<InputProblem> problems;    ///< non-empty iff status != kOk (SCN-019)
  bool ok() const { return status == ScenarioLoadStatus::kOk; }
  /// One line per problem, `path: reason`.
  std::string ProblemReport() const;
};

/// Parses, validates against spec/scenario.schema.json (embedded) and checks the semantics.
ScenarioLoadResult LoadScenarioFromString(std::string_view json_text);
/// As above; a missing or unreadable file gives kIoError naming the path.
ScenarioLoadResult LoadScenarioFromFile(const std::string& path);
/// From an already parsed document (used by the two above and by tests).
ScenarioLoadResult LoadScenarioFromJson(const nlohmann::json& document);

/// The scenario as a JSON document that loads back to an equal Scenario (SCN-020). Contacts are
/// written with their full `rotation`; infinite fmax is omitted.
nlohmann::json ScenarioToJson(const Scenario& scenario);

/// The JSON Schema of scenario files, as shipped in spec/scenario.schema.json.
std::string_view ScenarioSchemaText();

const char* ToString(ScenarioLoadStatus status);

}  // namespace polystance
