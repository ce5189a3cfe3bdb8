#pragma once
/// \file Human- and machine-readable summaries of a scenario's stances.

#include <string>

#include <nlohmann/json.hpp>

#include "polystance/core/scenario.h"

namespace polystance {

/// Per stance: action, the contact added or removed, contacts by type, unilateral point count,
/// G's vertex count and affine dimension (SUM-001).
nlohmann::json SummarizeScenario(const Scenario& scenario);
/// The same as a terminal table.
std::string DescribeScenario(const Scenario& scenario);

}  // namespace polystance
