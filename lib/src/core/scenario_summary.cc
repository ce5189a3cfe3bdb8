#include "polystance/core/scenario_summary.h"

#include <iomanip>
#include <sstream>

namespace polystance {
namespace {

// The contact that stance i added or removed relative to stance i − 1 (empty for the first).
std::string ChangedContact(const Scenario& s, std::size_t i) {
  if (i == 0) return "";
  const Stance& prev = s.stances[i - 1];
  const Stance& next = s.stances[i];
  const Stance& larger = next.contacts.size() > prev.contacts.size() ? next : prev;
  const Stance& smaller = &larger == &next ? prev : next;
  for (const Contact& c : larger.contacts)
    if (!smaller.FindContact(c.name())) return c.name();
  return "";
}

std::string Vec(const Vec3& v) {
  std::ostringstream out;
  out << std::setprecision(4) << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

}  // namespace

nlohmann::json SummarizeScenario(const Scenario& s) {
  nlohmann::json stances = nlohmann::json::array();
  for (std::size_t i = 0; i < s.stances.size(); ++i) {
    const Stance& stance = s.stances[i];
    nlohmann::json by_type = {{"point", 0}, {"surface", 0}, {"bilateral", 0}};
    nlohmann::json names = nlohmann::json::array();
    for (const Contact& c : stance.contacts) {
      by_type[ToString(c.type())] = by_type[ToString(c.type())].get<int>() + 1;
      names.push_back(c.name());
    }
    const AccelerationPolytope& g = s.AccelerationPolytopeOf(i);
    stances.push_back({{"index", i},
                       {"name", stance.name},
                       {"action", ToString(stance.action)},
                       {"changed_contact", ChangedContact(s, i)},
                       {"contacts", names},
                       {"contacts_by_type", by_type},
                       {"unilateral_points", stance.UnilateralPoints().size()},
                       {"acceleration_vertices", g.vertices().size()},
                       {"acceleration_dimension", g.AffineDimension()},
                       {"acceleration_override", stance.acceleration_polytope.has_value()}});
  }
  return {{"name", s.name},
          {"mass", s.mass},
          {"gravity", {s.gravity.x(), s.gravity.y(), s.gravity.z()}},
          {"friction_sides", s.friction_sides},
          {"com_box", {{"min", {s.com_box.min().x(), s.com_box.min().y(), s.com_box.min().z()}},
                       {"max", {s.com_box.max().x(), s.com_box.max().y(), s.com_box.max().z()}}}},
          {"mpc", {{"dt", s.mpc.dt}, {"horizon", s.mpc.horizon}, {"lookahead", s.mpc.lookahead},
                   {"state_weight", s.mpc.state_weight}, {"jerk_weight", s.mpc.jerk_weight}}},
          {"stances", stances}};
}

std::string DescribeScenario(const Scenario& s) {
  std::ostringstream out;
  out << "scenario " << (s.name.empty() ? "(unnamed)" : s.name) << ": mass " << s.mass << " kg, gravity "
      << Vec(s.gravity) << " m/s², " << s.friction_sides << "-sided friction cones\n"
      << "CoM box " << Vec(s.com_box.min()) << " .. " << Vec(s.com_box.max()) << " m; G has "
      << s.acceleration_polytope.vertices().size() << " vertices (dimension "
      << s.acceleration_polytope.AffineDimension() << ")\n"
      << "MPC: dt " << s.mpc.dt << " s, horizon " << s.mpc.horizon << ", lookahead " << s.mpc.lookahead
      << ", weights state " << s.mpc.state_weight << " jerk " << s.mpc.jerk_weight << "\n"
      << s.stances.size() << " stances:\n";
  for (std::size_t i = 0; i < s.stances.size(); ++i) {
    const Stance& stance = s.stances[i];
    const std::string changed = ChangedContact(s, i);
    std::string action = ToString(stance.action);
    if (!changed.empty()) action += " " + changed;
    out << "  " << std::setw(2) << i << "  " << std::left << std::setw(22) << stance.name << std::setw(20) << action
        << std::right;
    std::string contacts;
    for (const Contact& c : stance.contacts) contacts += (contacts.empty() ? "" : ", ") + c.name() + "[" + ToString(c.type()) + "]";
    out << stance.UnilateralPoints().size() << " points: " << contacts;
    if (stance.acceleration_polytope)
      out << "; own G (" << stance.acceleration_polytope->vertices().size() << " vertices)";
    out << "\n";
  }
  return out.str();
}

}  // namespace polystance
