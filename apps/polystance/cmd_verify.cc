// `polystance verify RESULT.json SCENARIO` (DESIGN.md §8, spec/cli.md CLI-020): re-checks a
// result file of `polystance polyhedron` in exact arithmetic — each inner vertex robust, each outer
// halfspace valid, inner ⊆ outer; an `empty` result by an exact Farkas certificate — and says what
// fails. Exit 0 when certified, 1 when not, 2 for usage or input errors (the field named).
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.h"
#include "polystance/stability_exact/polyhedron_verifier.h"

namespace polystance::cli {
namespace {

struct VerifyOptions {
  std::string result;
  std::string scenario;
  bool witnesses = false;
  Format format = Format::kJson;
};

// One polyhedron of the file, as read.
struct Claim {
  std::string stance;
  std::size_t stance_index = 0;
  ProjectionStatus status = ProjectionStatus::kNotRun;
  std::vector<Vec3> vertices;
  std::vector<OuterHalfspace> halfspaces;
};

// Input errors carry the JSON path of the field and the reason.
struct InputError {
  std::string what;
};

[[noreturn]] void Bad(const std::string& path, const std::string& reason) { throw InputError{path + ": " + reason}; }

const nlohmann::json& Member(const nlohmann::json& object, const std::string& path, const char* key) {
  if (!object.is_object()) Bad(path, "must be an object");
  const auto it = object.find(key);
  if (it == object.end()) Bad(path + "." + key, "is missing");
  return *it;
}

double Finite(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number()) Bad(path, "must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) Bad(path, "must be finite");
  return x;
}

// An array of arrays of `width` finite numbers.
std::vector<std::vector<double>> Rows(const nlohmann::json& value, const std::string& path, std::size_t width) {
  if (!value.is_array()) Bad(path, "must be an array");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (!value[i].is_array() || value[i].size() != width)
      Bad(at, "must be an array of " + std::to_string(width) + " numbers");
    std::vector<double> row;
    for (std::size_t k = 0; k < width; ++k) row.push_back(Finite(value[i][k], at + "[" + std::to_string(k) + "]"));
    rows.push_back(row);
  }
  return rows;
}

ProjectionStatus StatusNamed(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) Bad(path, "must be a string");
  const std::string name = value.get<std::string>();
  for (ProjectionStatus s : {ProjectionStatus::kOk, ProjectionStatus::kIterationLimit, ProjectionStatus::kEmpty,
                             ProjectionStatus::kDegenerate, ProjectionStatus::kNumericalFailure,
                             ProjectionStatus::kInvalidOptions, ProjectionStatus::kNotRun})
    if (name == ToString(s)) return s;
  Bad(path, "'" + name + "' is not a polyhedron status");
}

Claim ReadClaim(const nlohmann::json& object, const std::string& path, const Scenario& scenario) {
  Claim c;
  const nlohmann::json& stance = Member(object, path, "stance");
  if (!stance.is_string()) Bad(path + ".stance", "must be a string");
  c.stance = stance.get<std::string>();
  bool found = false;
  for (std::size_t i = 0; i < scenario.stances.size() && !found; ++i)
    if (scenario.stances[i].name == c.stance) c.stance_index = i, found = true;
  if (!found) Bad(path + ".stance", "no stance called '" + c.stance + "' in scenario '" + scenario.name + "'");
  c.status = StatusNamed(Member(object, path, "status"), path + ".status");
  const std::string inner = path + ".inner", outer = path + ".outer";
  for (const auto& v : Rows(Member(Member(object, path, "inner"), inner, "vertices"), inner + ".vertices", 3))
    c.vertices.emplace_back(v[0], v[1], v[2]);
  const nlohmann::json& outer_object = Member(object, path, "outer");
  for (const auto& h : Rows(Member(outer_object, outer, "halfspaces"), outer + ".halfspaces", 4))
    c.halfspaces.push_back({Vec3(h[0], h[1], h[2]), h[3], false});
  const nlohmann::json& from_box = Member(outer_object, outer, "box_halfspaces");
  if (!from_box.is_array()) Bad(outer + ".box_halfspaces", "must be an array");
  for (std::size_t i = 0; i < from_box.size(); ++i) {
    const std::string at = outer + ".box_halfspaces[" + std::to_string(i) + "]";
    if (!from_box[i].is_number_integer() || from_box[i].get<long long>() < 0 ||
        from_box[i].get<long long>() >= static_cast<long long>(c.halfspaces.size()))
      Bad(at, "must be an index into outer.halfspaces (0.." + std::to_string(c.halfspaces.size()) + ")");
    c.halfspaces[from_box[i].get<std::size_t>()].from_box = true;
  }
  for (std::size_t i = 0; i < c.halfspaces.size(); ++i)
    if (c.halfspaces[i].normal.isZero(0.0)) Bad(outer + ".halfspaces[" + std::to_string(i) + "]", "has a zero normal");
  return c;
}

// A single-stance object, or {"scenario", "polyhedra": […]} for all stances.
std::vector<Claim> ReadClaims(const nlohmann::json& document, const Scenario& scenario) {
  if (!document.is_object()) Bad("(document)", "must be a JSON object");
  std::vector<Claim> claims;
  if (document.contains("polyhedra")) {
    const nlohmann::json& name = Member(document, "(document)", "scenario");
    if (!name.is_string()) Bad("scenario", "must be a string");
    if (name.get<std::string>() != scenario.name)
      Bad("scenario", "the file is for scenario '" + name.get<std::string>() + "', not '" + scenario.name + "'");
    const nlohmann::json& all = document["polyhedra"];
    if (!all.is_array() || all.empty()) Bad("polyhedra", "must be a non-empty array");
    for (std::size_t i = 0; i < all.size(); ++i)
      claims.push_back(ReadClaim(all[i], "polyhedra[" + std::to_string(i) + "]", scenario));
  } else {
    claims.push_back(ReadClaim(document, "(document)", scenario));
  }
  return claims;
}

nlohmann::json FailureJson(const std::string& stance, const VerificationFailure& f) {
  nlohmann::json j = {{"stance", stance}, {"kind", ToString(f.kind)}, {"excess", f.excess},
                      {"excess_value", f.excess_value}, {"detail", f.detail},
                      {"beyond_force_bound", f.beyond_force_bound}};
  j["vertex"] = f.vertex >= 0 ? nlohmann::json(f.vertex) : nlohmann::json(nullptr);
  j["halfspace"] = f.halfspace >= 0 ? nlohmann::json(f.halfspace) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json WitnessJson(const PolyhedronVerification& v) {
  nlohmann::json all = nlohmann::json::array();
  for (const VertexEvidence& e : v.vertex_evidence)
    all.push_back({{"vertex", e.vertex}, {"forces", e.forces},
                   {"newton_euler_residual", e.check.newton_euler_residual},
                   {"cone_violation", e.check.cone_violation}});
  return all;
}

int RunVerify(const VerifyOptions& o) {
  auto scenario = LoadScenarioArgument(o.scenario);
  if (!scenario) return kExitUsage;
  std::ifstream in(o.result);
  if (!in) {
    std::cerr << "RESULT: cannot open '" << o.result << "'\n";
    return kExitUsage;
  }
  std::vector<Claim> claims;
  try {
    const nlohmann::json document = nlohmann::json::parse(in);
    claims = ReadClaims(document, *scenario);
  } catch (const nlohmann::json::parse_error& e) {
    std::cerr << "RESULT: '" << o.result << "' is not valid JSON: " << e.what() << "\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "RESULT: " << e.what << "\n";
    return kExitUsage;
  }
  const auto start = std::chrono::steady_clock::now();
  VerifierOptions options;
  options.keep_evidence = o.witnesses;
  bool certified = true;
  int vertices = 0, halfspaces = 0, pairs = 0, fast = 0, fallbacks = 0, exact_lps = 0, box_implied = 0;
  nlohmann::json failures = nlohmann::json::array(), polyhedra = nlohmann::json::array();
  for (const Claim& c : claims) {
    const RobustModel model(*scenario, scenario->stances[c.stance_index]);
    const PolyhedronVerification v = VerifyClaim(model, c.status, c.vertices, c.halfspaces, options);
    certified = certified && v.certified;
    vertices += v.checked_vertices;
    halfspaces += v.checked_halfspaces;
    pairs += v.containment_pairs;
    fast += v.fast_certified;
    fallbacks += v.fallbacks;
    exact_lps += v.exact_lps;
    box_implied += v.box_implied_halfspaces;
    for (const auto& f : v.failures) failures.push_back(FailureJson(c.stance, f));
    if (v.failures.empty() && !v.certified) {  // a status that claims nothing
      VerificationFailure none;  // FailureJson's fields, with a kind the verifier has no enum for
      none.excess = "0";
      none.detail = v.message;
      nlohmann::json j = FailureJson(c.stance, none);
      j["kind"] = "nothing_to_verify";
      failures.push_back(std::move(j));
    }
    nlohmann::json p = {{"stance", c.stance}, {"status", ToString(c.status)}, {"certified", v.certified},
                        {"message", v.message}};
    if (!v.emptiness_gap.empty()) p["emptiness_gap"] = v.emptiness_gap;
    if (v.nonemptiness_checked) p["nonempty_point"] = v.nonempty_point;
    if (o.witnesses) p["witnesses"] = WitnessJson(v);
    polyhedra.push_back(p);
    if (o.format == Format::kText) std::cout << c.stance << ": " << v.BriefReport() << "\n";
  }
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (o.format == Format::kJson) {
    PrintJson({{"certified", certified},
               {"failures", failures},
               {"checked", {{"inner_vertices", vertices}, {"outer_halfspaces", halfspaces}, {"containment_pairs", pairs}}},
               {"exact_lps", exact_lps},
               {"fast_certified", fast},
               {"fallbacks", fallbacks},
               {"box_implied_halfspaces", box_implied},
               {"polyhedra", polyhedra},
               {"time_ms", time_ms}});
  } else {
    std::cout << (certified ? "certified" : "NOT certified") << ": " << failures.size() << " failure(s)\n";
    for (const auto& f : failures) std::cout << "  " << f["stance"].get<std::string>() << ": " << f["detail"].get<std::string>() << "\n";
  }
  return certified ? kExitOk : kExitNegative;
}

const bool kRegistered = RegisterCommand({"verify", "Re-check a polyhedron result file in exact arithmetic", [](CLI::App& app) {
  auto o = std::make_shared<VerifyOptions>();
  app.add_option("RESULT", o->result, "Result JSON of `polystance polyhedron` (one stance or all)")->required();
  app.add_option("SCENARIO", o->scenario, "Scenario JSON file or sample:NAME the result was computed for")->required();
  app.add_flag("--witnesses", o->witnesses, "Also print the exact witness forces of every inner vertex");
  AddFormatOption(app, o->format);
  return std::function<int()>([o] { return RunVerify(*o); });
}});

}  // namespace
}  // namespace polystance::cli
