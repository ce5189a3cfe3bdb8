#include "polystance/core/samples.h"

#include <stdexcept>

#include "core/embedded_text.h"

namespace polystance {

std::vector<std::string> SampleScenarioNames() {
  std::vector<std::string> names;
  for (const auto& sample : internal::EmbeddedSamples()) names.emplace_back(sample.name);
  return names;
}

std::string_view SampleScenarioText(std::string_view name) {
  for (const auto& sample : internal::EmbeddedSamples())
    if (sample.name == name) return sample.text;
  throw std::invalid_argument("sample scenario '" + std::string(name) + "' does not exist");
}

}  // namespace polystance
