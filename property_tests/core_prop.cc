// Properties of the scenario loader over random scenarios (spec/core.md SCN-019, SCN-020).
// RC_PARAMS sets the seed and the number of cases (ci/ pins the seed).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "polystance/core/scenario_io.h"

namespace polystance {
namespace {

using nlohmann::json;

// A double in [lo, hi] on a grid of 1e-3, so that printed counterexamples stay readable.
rc::Gen<double> GenDouble(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1001), [lo, hi](int i) { return lo + (hi - lo) * i / 1000.0; });
}

rc::Gen<json> GenVec3(double lo, double hi) {
  return rc::gen::map(rc::gen::tuple(GenDouble(lo, hi), GenDouble(lo, hi), GenDouble(lo, hi)),
                      [](const std::tuple<double, double, double>& v) {
                        return json::array({std::get<0>(v), std::get<1>(v), std::get<2>(v)});
                      });
}

rc::Gen<json> GenContact(std::string name) {
  return rc::gen::exec([name] {
    const int type = *rc::gen::inRange(0, 3);
    json c = {{"name", name}, {"type", type == 0 ? "point" : type == 1 ? "surface" : "bilateral"},
              {"position", *GenVec3(-2, 2)}, {"friction", *GenDouble(0, 2)}};
    json normal = *GenVec3(-1, 1);
    if (std::hypot(normal[0].get<double>(), normal[1].get<double>(), normal[2].get<double>()) < 1e-3) normal = {0, 0, 1};
    c["normal"] = normal;
    if (type == 1) c["half_extents"] = {*GenDouble(0.01, 0.3), *GenDouble(0.01, 0.3)};
    const double fmin = *GenDouble(0, 50);
    c["fmin"] = fmin;
    if (*rc::gen::arbitrary<bool>()) c["fmax"] = fmin + *GenDouble(0.5, 500);
    return c;
  });
}

// A valid scenario: a first stance, then add/remove stances changing one contact each.
rc::Gen<json> GenScenario() {
  return rc::gen::exec([] {
    json doc = {{"name", "random"}, {"mass", *GenDouble(0.5, 100)}, {"friction_sides", *rc::gen::inRange(3, 17)},
                {"com_box", {{"min", {-1, -1, 0}}, {"max", {1, 1, 2}}}}};
    json vertices = json::array();
    const int v = *rc::gen::inRange(1, 7);
    for (int i = 0; i < v; ++i) vertices.push_back(*GenVec3(-1, 1));
    doc["acceleration_polytope"] = {{"vertices", vertices}};
    json contacts = json::array();
    int next = 0;
    const int initial = *rc::gen::inRange(1, 4);
    for (int i = 0; i < initial; ++i) contacts.push_back(*GenContact("c" + std::to_string(next++)));
    json stances = json::array({{{"name", "s0"}, {"action", "initial"}, {"contacts", contacts}}});
    const int more = *rc::gen::inRange(0, 6);
    for (int s = 1; s <= more; ++s) {
      const bool remove = contacts.size() > 1 && *rc::gen::arbitrary<bool>();
      if (remove) contacts.erase(contacts.begin() + *rc::gen::inRange<int>(0, static_cast<int>(contacts.size())));
      else contacts.push_back(*GenContact("c" + std::to_string(next++)));
      stances.push_back({{"name", "s" + std::to_string(s)}, {"action", remove ? "remove" : "add"}, {"contacts", contacts}});
    }
    doc["stances"] = stances;
    return doc;
  });
}

// Replaces one randomly chosen node of `doc` (walking down from the root) by `replacement`.
void Mutate(json& doc, const std::vector<int>& choices, const json& replacement) {
  json* node = &doc;
  for (int choice : choices) {
    if ((!node->is_object() && !node->is_array()) || node->empty()) break;
    auto it = node->begin();
    std::advance(it, choice % static_cast<int>(node->size()));
    node = &*it;
  }
  *node = replacement;
}

RC_GTEST_PROP(ScenarioProperties, SCN_020_RandomValidScenariosRoundTrip, ()) {
  const json doc = *GenScenario();
  const auto loaded = LoadScenarioFromString(doc.dump());
  RC_ASSERT(loaded.ok());
  const auto again = LoadScenarioFromString(ScenarioToJson(*loaded.scenario).dump());
  RC_ASSERT(again.ok());
  RC_ASSERT(*again.scenario == *loaded.scenario);
}

RC_GTEST_PROP(ScenarioProperties, SCN_019_MutatedScenariosLoadOrReportNeverBoth, ()) {
  json doc = *GenScenario();
  const auto path = *rc::gen::container<std::vector<int>>(4, rc::gen::inRange(0, 8));
  const json replacement = *rc::gen::element<json>(json(nullptr), json(-1.0), json(0), json("text"), json::array(),
                                                  json::object(), json(1e300), json(true), json::array({1, 2}));
  Mutate(doc, path, replacement);
  const auto result = LoadScenarioFromString(doc.dump());
  RC_ASSERT(result.ok() == result.scenario.has_value());
  RC_ASSERT(result.ok() == result.problems.empty());
  for (const auto& p : result.problems) {
    RC_ASSERT(!p.path.empty());
    RC_ASSERT(!p.reason.empty());
  }
}

}  // namespace
}  // namespace polystance
