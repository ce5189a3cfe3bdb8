#pragma once
/// \file The sample scenarios shipped in scenarios/, embedded in the library (SCN-021).

#include <string>
#include <string_view>
#include <vector>

namespace polystance {

/// Names of the embedded samples (file stems of scenarios/*.json), sorted.
std::vector<std::string> SampleScenarioNames();
/// The JSON text of sample `name`; throws std::invalid_argument for an unknown name.
std::string_view SampleScenarioText(std::string_view name);
/// The scenario the main job runs when none is given.
inline constexpr std::string_view kDefaultScenario = "stairs_handrail";

}  // namespace polystance
