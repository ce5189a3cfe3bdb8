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

/// FlatSquare(h, 0.7, 0, box) with G = {0}, mass m, gravity (0, 0, −g) and normal-force bounds
/// fmin = f0, fmax = W/2 − f0 on every corner (W = m g): P is the vertical prism over
/// |c_x| + |c_y| ≤ h (1 − 4 f0 / W) (CWC-006). With W, f0 powers of two the LP data are exact.
inline Scenario BoundedSquare(double h, double f0, const Vec3& box_min, const Vec3& box_max, double mass = 58.0,
                              double g = 9.81) {
  Scenario s = FlatSquare(h, 0.7, 0.0, box_min, box_max);
  s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
  s.mass = mass;
  s.gravity = Vec3(0, 0, -g);
  const double weight = mass * g;
  for (auto& c : s.stances[0].contacts)
    c = Contact::Point(c.name(), c.position(), Mat3::Identity(), 0.7, NormalForceBounds{f0, weight / 2 - f0});
  return s;
}

/// The polyhedron fuzzer's finding of FUZ-002 / STB-011 (input
/// fuzz/corpus/polyhedron/regression_static_pure_normal_force.bin): G = {0}, mass 11 kg, the box
/// [−0.5, 0.5]² × [0, 1], k = 3, three point contacts with normal +z: c0 at (5/128, 1/64, 3/128)
/// and c2 at the origin frictionless, c1 at (0, 15/64, 1/8) with μ = 0.75. P ∩ box is the prism
/// over the triangle c0 c1 c2: c1 carries a vertical force only through generator weights whose
/// tangential parts cancel, a combination whose z-moment is exactly 0.
inline Scenario StaticThreePoints() {
  Scenario s;
  s.name = "static_three_points";
  s.mass = 11.0;
  s.friction_sides = 3;
  s.com_box = ComBox(Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0));
  s.acceleration_polytope = AccelerationPolytope({Vec3::Zero()});
  Stance stance{"three", {}, StanceAction::kInitial, std::nullopt};
  stance.contacts.push_back(Contact::Point("c0", Vec3(0.0390625, 0.015625, 0.0234375), Mat3::Identity(), 0.0));
  stance.contacts.push_back(Contact::Point("c1", Vec3(0.0, 0.234375, 0.125), Mat3::Identity(), 0.75));
  stance.contacts.push_back(Contact::Point("c2", Vec3::Zero(), Mat3::Identity(), 0.0));
  s.stances = {stance};
  return s;
}

}  // namespace polystance::testing
