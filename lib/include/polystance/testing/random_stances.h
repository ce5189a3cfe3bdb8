#pragma once
/// \file Random one-stance scenarios for sweeps over contact sets, shared by tests, benchmarks and
/// property tests: 2–5 point or surface contacts with tilted normals, random friction, optional
/// normal-force bounds, k = 4…15 cone generators, a G of ±a along x and y plus a vertical pair,
/// in the CoM box [−2, 2]² × [0, 2] (after the sweep of bench/projection_bench.cc and the sets
/// of property_tests/stability_prop.cc).

#include <random>
#include <string>
#include <vector>

#include "polystance/core/scenario.h"

namespace polystance::testing {

/// Draws the scenario of one random stance "s" from `rng` (deterministic for a seeded rng).
inline Scenario RandomStanceScenario(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  Scenario s;
  s.name = "random";
  s.mass = 20 + 60 * unit(rng);
  s.friction_sides = 4 + static_cast<int>(12 * unit(rng));
  s.com_box = ComBox(Vec3(-2, -2, 0), Vec3(2, 2, 2));
  const double a = 0.6 * unit(rng);
  s.acceleration_polytope = AccelerationPolytope({Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0),
                                                  Vec3(0, 0, a * unit(rng)), Vec3(0, 0, -a * unit(rng))});
  Stance stance{"s", {}, StanceAction::kInitial, std::nullopt};
  const int contacts = 2 + static_cast<int>(4 * unit(rng));
  for (int c = 0; c < contacts; ++c) {
    // One draw per statement: the order of a call's arguments is unspecified, and GCC and clang
    // differ, so Vec3(u(rng), u(rng), …) gave each compiler other sets. This is the order GCC
    // used (last argument first), so the sets named in spec/ keep their numbers.
    const double normal_y = 0.8 * u(rng);
    const double normal_x = 0.8 * u(rng);
    const Vec3 normal(normal_x, normal_y, 1.0);
    const double position_z = 0.3 * unit(rng);
    const double position_y = 0.6 * u(rng);
    const double position_x = 0.6 * u(rng);
    const Vec3 position(position_x, position_y, position_z);
    NormalForceBounds bounds;
    if (unit(rng) < 0.3) bounds.max = 100 + 900 * unit(rng);
    if (unit(rng) < 0.1) bounds.min = 5 * unit(rng);
    const std::string name = "c" + std::to_string(c);
    const double mu = 0.2 + unit(rng);
    stance.contacts.push_back(unit(rng) < 0.5
                                  ? Contact::Point(name, position, FrameFromNormal(normal), mu, bounds)
                                  : Contact::Surface(name, position, FrameFromNormal(normal),
                                                     {0.02 + 0.1 * unit(rng), 0.02 + 0.06 * unit(rng)}, mu, bounds));
  }
  s.stances = {stance};
  return s;
}

/// `s` cut down for the exact paths: its first `contacts` contacts, `sides` cone generators, the
/// first `vertices` vertices of G; with `points_only` every surface becomes a point contact at its
/// centre (same frame, μ and bounds: one lifted coordinate per bounded contact in the CWC, not four).
inline Scenario TrimmedStance(Scenario s, std::size_t contacts, int sides, std::size_t vertices, bool points_only) {
  s.friction_sides = sides;
  auto& list = s.stances[0].contacts;
  if (list.size() > contacts) list.erase(list.begin() + static_cast<std::ptrdiff_t>(contacts), list.end());
  if (points_only)
    for (Contact& c : list)
      if (c.type() == ContactType::kSurface) c = Contact::Point(c.name(), c.position(), c.frame(), c.friction(), c.bounds());
  const auto& g = s.acceleration_polytope.vertices();
  if (g.size() > vertices)
    s.acceleration_polytope = AccelerationPolytope(std::vector<Vec3>(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(vertices)));
  return s;
}

/// `count` scenarios from a generator seeded with `seed`.
inline std::vector<Scenario> RandomStanceScenarios(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::vector<Scenario> out;
  out.reserve(static_cast<std::size_t>(count > 0 ? count : 0));
  for (int n = 0; n < count; ++n) out.push_back(RandomStanceScenario(rng));
  return out;
}

}  // namespace polystance::testing
