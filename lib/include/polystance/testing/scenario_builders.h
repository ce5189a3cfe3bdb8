#pragma once
/// \file Scenarios built in code for tests, properties and benchmarks (header-only).

#include <string>

#include "polystance/core/samples.h"
#include "polystance/core/scenario_io.h"

namespace polystance::testing {

/// The embedded sample `name`, loaded (it is valid by SCN-021).
inline Scenario Sample(const std::string& name) { return *LoadScenarioFromString(SampleScenarioText(name)).scenario; }

/// The analytic case of spec/projection.md RPH-001: a flat horizontal square [−h, h]² at z = 0 of
/// four point contacts with friction μ, G = conv{±a e_x, ±a e_y}, mass 58 kg, the given CoM box.
inline Scenario FlatSquare(double h, double mu, double a, const Vec3& box_min, const Vec3& box_max) {
  Scenario s;
  s.name = "flat";
  s.mass = 58.0;
  s.com_box = ComBox(box_min, box_max);
  s.acceleration_polytope = AccelerationPolytope({Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)});
  Stance stance{"square", {}, StanceAction::kInitial, std::nullopt};
  int i = 0;
  for (const auto& [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}})
    stance.contacts.push_back(Contact::Point("c" + std::to_string(i++), Vec3(x, y, 0), Mat3::Identity(), mu));
  s.stances = {stance};
  return s;
}

}  // namespace polystance::testing
