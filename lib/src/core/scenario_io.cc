// Scenario files: parse → JSON Schema → semantic checks → Scenario (spec/core.md SCN-*).
#include "polystance/core/scenario_io.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/embedded_text.h"
#include "polystance/core/json_schema.h"

namespace polystance {
namespace {

using nlohmann::json;

constexpr int kMaxNesting = 32;             // scenario files nest 6 levels; deeper is garbage
constexpr double kRotationTolerance = 1e-9; // SCN-009

// Rejects pathologically nested text before the parser sees it (bounded memory and stack).
std::optional<InputProblem> CheckNesting(std::string_view text) {
  int depth = 0, line = 1;
  bool in_string = false, escaped = false;
  for (char ch : text) {
    if (ch == '\n') ++line;
    if (in_string) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    else if (ch == '[' || ch == '{') {
      if (++depth > kMaxNesting)
        return InputProblem{"(document)", "nested more than " + std::to_string(kMaxNesting) +
                                              " levels deep (line " + std::to_string(line) + ")"};
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

std::string LineColumn(std::string_view text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// SCN-003: NaN or ±inf anywhere (e.g. 1e999 overflows to inf when parsed).
void FindNonFinite(const json& node, const std::string& path, std::vector<InputProblem>& out) {
  if (node.is_number_float() && !std::isfinite(node.get<double>())) {
    out.push_back({path, "must be a finite number"});
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) FindNonFinite(node[i], JsonPathIndex(path, i), out);
  } else if (node.is_object()) {
    for (const auto& [key, value] : node.items()) FindNonFinite(value, JsonPathMember(path, key), out);
  }
}

const JsonSchema& ScenarioSchema() {
  static const JsonSchema schema(json::parse(ScenarioSchemaText()));
  return schema;
}

Vec3 ReadVec3(const json& node) { return Vec3(node[0].get<double>(), node[1].get<double>(), node[2].get<double>()); }

json WriteVec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// Builds the model from a schema-valid document, collecting every semantic problem.
class SemanticReader {
 public:
  explicit SemanticReader(std::vector<InputProblem>& problems) : problems_(problems) {}

  std::optional<Scenario> Read(const json& doc) {
    Scenario s;
    s.name = doc.value("name", std::string());
    s.mass = doc["mass"].get<double>();
    if (doc.contains("gravity")) s.gravity = ReadVec3(doc["gravity"]);
    s.friction_sides = doc.value("friction_sides", 8);
    ReadComBox(doc["com_box"], s);
    if (auto g = ReadPolytope(doc["acceleration_polytope"], "acceleration_polytope")) s.acceleration_polytope = *g;
    ReadStances(doc["stances"], s);
    if (doc.contains("mpc")) ReadMpc(doc["mpc"], s.mpc);
    if (!problems_.empty()) return std::nullopt;
    return s;
  }

 private:
  void Problem(std::string path, std::string reason) { problems_.push_back({std::move(path), std::move(reason)}); }

  void ReadComBox(const json& node, Scenario& s) {
    const Vec3 min = ReadVec3(node["min"]), max = ReadVec3(node["max"]);
    static const char* kAxis[] = {"x", "y", "z"};
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      if (!(min[i] < max[i])) {
        std::ostringstream why;
        why << "must be > com_box.min componentwise (" << kAxis[i] << ": max " << max[i] << " <= min " << min[i] << ")";
        Problem("com_box.max", why.str());
        ok = false;
      }
    }
    if (ok) s.com_box = ComBox(min, max);
  }

  std::optional<AccelerationPolytope> ReadPolytope(const json& node, const std::string& path) {
    std::vector<Vec3> vertices;
    for (const auto& v : node["vertices"]) vertices.push_back(ReadVec3(v));
    (void)path;  // the schema already guarantees ≥ 1 finite vertex
    return AccelerationPolytope(std::move(vertices));
  }

  std::optional<Contact> ReadContact(const json& node, const std::string& path) {
    const std::size_t before = problems_.size();
    const std::string name = node["name"].get<std::string>();
    const std::string type = node["type"].get<std::string>();
    const Vec3 position = ReadVec3(node["position"]);
    const double friction = node["friction"].get<double>();
    NormalForceBounds bounds;
    bounds.min = node.value("fmin", 0.0);
    if (node.contains("fmax")) {
      bounds.max = node["fmax"].get<double>();
      if (!(bounds.max > bounds.min)) {
        std::ostringstream why;
        why << "must be > fmin (fmax " << bounds.max << " <= fmin " << bounds.min << ")";
        Problem(JsonPathMember(path, "fmax"), why.str());
      }
    }
    Mat3 frame = Mat3::Identity();
    const bool has_normal = node.contains("normal"), has_rotation = node.contains("rotation");
    if (has_normal == has_rotation) {
      Problem(path, has_normal ? "give either normal or rotation, not both" : "needs a normal or a rotation");
    } else if (has_normal) {
      const Vec3 normal = ReadVec3(node["normal"]);
      if (!(normal.norm() > 1e-12)) Problem(JsonPathMember(path, "normal"), "must be a non-zero 3-vector");
      else frame = FrameFromNormal(normal);
    } else {
      const json& rows = node["rotation"];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) frame(r, c) = rows[r][c].get<double>();
      const double orthonormality = (frame.transpose() * frame - Mat3::Identity()).cwiseAbs().maxCoeff();
      if (orthonormality > kRotationTolerance) {
        std::ostringstream why;
        why << "must be orthonormal within 1e-9 (max |RᵀR − I| = " << orthonormality << ")";
        Problem(JsonPathMember(path, "rotation"), why.str());
      } else if (std::abs(frame.determinant() - 1.0) > kRotationTolerance) {
        Problem(JsonPathMember(path, "rotation"), "must have determinant +1 (a reflection was given)");
      }
    }
    const bool is_surface = type == "surface";
    Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
    if (node.contains("half_extents")) {
      if (!is_surface) Problem(JsonPathMember(path, "half_extents"), "only allowed for a surface contact");
      half_extents = Eigen::Vector2d(node["half_extents"][0].get<double>(), node["half_extents"][1].get<double>());
    } else if (is_surface) {
      Problem(JsonPathMember(path, "half_extents"), "is required for a surface contact");
    }
    if (problems_.size() != before) return std::nullopt;
    if (type == "point") return Contact::Point(name, position, frame, friction, bounds);
    if (type == "bilateral") return Contact::Bilateral(name, position, frame, friction, bounds);
    return Contact::Surface(name, position, frame, half_extents, friction, bounds);
  }

  void ReadStances(const json& list, Scenario& s) {
    std::map<std::string, std::size_t> stance_names;
    bool all_contacts_ok = true;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& node = list[i];
      const std::string path = JsonPathIndex("stances", i);
      Stance stance;
      stance.name = node["name"].get<std::string>();
      if (auto [it, inserted] = stance_names.emplace(stance.name, i); !inserted)
        Problem(JsonPathMember(path, "name"), "duplicate stance name \"" + stance.name + "\" (also stances[" +
                                                  std::to_string(it->second) + "])");
      const std::string action = node["action"].get<std::string>();
      stance.action = action == "initial" ? StanceAction::kInitial
                      : action == "add"   ? StanceAction::kAdd
                                          : StanceAction::kRemove;
      if (i == 0 && stance.action != StanceAction::kInitial)
        Problem(JsonPathMember(path, "action"), "the first stance must be \"initial\"");
      if (i > 0 && stance.action == StanceAction::kInitial)
        Problem(JsonPathMember(path, "action"), "only the first stance can be \"initial\"; use \"add\" or \"remove\"");
      std::map<std::string, std::size_t> contact_names;
      const json& contacts = node["contacts"];
      for (std::size_t j = 0; j < contacts.size(); ++j) {
        const std::string contact_path = JsonPathIndex(JsonPathMember(path, "contacts"), j);
        const std::string contact_name = contacts[j]["name"].get<std::string>();
        if (auto [it, inserted] = contact_names.emplace(contact_name, j); !inserted)
          Problem(JsonPathMember(contact_path, "name"), "duplicate contact name \"" + contact_name +
                                                            "\" in this stance (also contacts[" + std::to_string(it->second) + "])");
        if (auto contact = ReadContact(contacts[j], contact_path)) stance.contacts.push_back(*contact);
        else all_contacts_ok = false;
      }
      if (node.contains("acceleration_polytope"))
        stance.acceleration_polytope = ReadPolytope(node["acceleration_polytope"], JsonPathMember(path, "acceleration_polytope"));
      s.stances.push_back(std::move(stance));
    }
    if (all_contacts_ok)
      for (std::size_t i = 1; i < s.stances.size(); ++i) CheckTransition(s.stances[i - 1], s.stances[i], i);
  }

  // SCN-017: add = previous + one new contact; remove = previous − one; the others unchanged.
  void CheckTransition(const Stance& previous, const Stance& next, std::size_t i) {
    if (next.action == StanceAction::kInitial) return;  // already reported
    const std::string path = JsonPathMember(JsonPathIndex("stances", i), "contacts");
    const std::string prev_name = "stances[" + std::to_string(i - 1) + "]";
    const bool add = next.action == StanceAction::kAdd;
    const std::size_t expected = add ? previous.contacts.size() + 1 : previous.contacts.size() - 1;
    if (next.contacts.size() != expected) {
      Problem(path, std::string("an \"") + ToString(next.action) + "\" stance must have exactly one contact " +
                        (add ? "more" : "fewer") + " than " + prev_name + " (got " + std::to_string(next.contacts.size()) +
                        ", " + prev_name + " has " + std::to_string(previous.contacts.size()) + ")");
      return;
    }
    const Stance& larger = add ? next : previous;
    const Stance& smaller = add ? previous : next;
    for (const Contact& contact : smaller.contacts) {
      const Contact* match = larger.FindContact(contact.name());
      if (!match) {
        Problem(path, "contact \"" + contact.name() + "\" " + (add ? "of " + prev_name + " is missing"
                                                                   : "is not in " + prev_name) +
                          "; a stance changes exactly one contact");
      } else if (!(*match == contact)) {
        Problem(path, "contact \"" + contact.name() + "\" differs from the one in " + prev_name +
                          "; a moved contact needs a remove stance, then an add stance");
      }
    }
  }

  void ReadMpc(const json& node, MpcSettings& mpc) {
    mpc.dt = node.value("dt", mpc.dt);
    mpc.horizon = node.value("horizon", mpc.horizon);
    mpc.lookahead = node.value("lookahead", mpc.lookahead);
    if (node.contains("weights")) {
      mpc.state_weight = node["weights"].value("state", mpc.state_weight);
      mpc.jerk_weight = node["weights"].value("jerk", mpc.jerk_weight);
    }
    if (node.contains("initial_state")) {
      const json& st = node["initial_state"];
      ComState state;
      state.c = ReadVec3(st["c"]);
      if (st.contains("cd")) state.cd = ReadVec3(st["cd"]);
      if (st.contains("cdd")) state.cdd = ReadVec3(st["cdd"]);
      mpc.initial_state = state;
    }
    if (node.contains("target")) mpc.target = ReadVec3(node["target"]);
  }

  std::vector<InputProblem>& problems_;
};

// Builds the DOM through nlohmann's SAX interface while tracking the JSON path, so that a number
// overflow (1e999) or a duplicate key is reported at its path instead of as a bare parse error.
class PathTrackingParser : public nlohmann::json_sax<json> {
 public:
  bool null() override { return Value(json(nullptr)); }
  bool boolean(bool v) override { return Value(json(v)); }
  bool number_integer(number_integer_t v) override { return Value(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return Value(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return Value(json(v)); }
  bool string(string_t& v) override { return Value(json(v)); }
  bool binary(binary_t& v) override { return Value(json(v)); }
  bool start_object(std::size_t) override { return Open(json::object()); }
  bool start_array(std::size_t) override { return Open(json::array()); }
  bool end_object() override { return Close(); }
  bool end_array() override { return Close(); }
  bool key(string_t& k) override {
    Frame& top = stack_.back();
    if (!top.keys.insert(k).second) {
      problems_.push_back({JsonPathMember(top.path, k), "duplicate key \"" + k + "\" in one object"});
    }
    top.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    if (auto colon = what.rfind(": "); colon != std::string::npos) what = what.substr(colon + 2);
    if (ex.id == 406) problems_.push_back({ChildPath(), "must be a finite number"});  // overflow
    else problems_.push_back({"(document)", "not valid JSON at byte " + std::to_string(position == 0 ? 0 : position - 1) + ": " + what});
    return false;
  }
  const std::vector<InputProblem>& problems() const { return problems_; }
  json Release() { return std::move(root_); }

 private:
  struct Frame {
    json* container;
    std::string path;
    std::string key;
    std::set<std::string> keys;
  };
  std::string ChildPath() const {
    if (stack_.empty()) return "(document)";
    const Frame& top = stack_.back();
    return top.container->is_object() ? JsonPathMember(top.path, top.key) : JsonPathIndex(top.path, top.container->size());
  }
  json* Insert(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = stack_.back();
    if (top.container->is_object()) {
      json& slot = (*top.container)[top.key];
      slot = std::move(value);
      return &slot;
    }
    top.container->push_back(std::move(value));
    return &top.container->back();
  }
  bool Value(json value) {
    Insert(std::move(value));
    return true;
  }
  bool Open(json empty) {
    std::string path = ChildPath();
    json* container = Insert(std::move(empty));
    stack_.push_back({container, std::move(path), {}, {}});
    return true;
  }
  bool Close() {
    stack_.pop_back();
    return true;
  }
  json root_;
  std::vector<Frame> stack_;
  std::vector<InputProblem> problems_;
};

ScenarioLoadResult Failure(ScenarioLoadStatus status, std::vector<InputProblem> problems) {
  ScenarioLoadResult result;
  result.status = status;
  result.problems = std::move(problems);
  return result;
}

}  // namespace

std::string_view ScenarioSchemaText() { return internal::kScenarioSchemaText; }

std::string ScenarioLoadResult::ProblemReport() const {
  std::string report;
  for (const auto& p : problems) report += p.ToString() + "\n";
  return report;
}

ScenarioLoadResult LoadScenarioFromJson(const json& document) {
  std::vector<InputProblem> problems;
  FindNonFinite(document, "(document)", problems);
  auto schema_problems = ScenarioSchema().Validate(document);
  problems.insert(problems.end(), schema_problems.begin(), schema_problems.end());
  if (!problems.empty()) return Failure(ScenarioLoadStatus::kInvalidInput, std::move(problems));
  auto scenario = SemanticReader(problems).Read(document);
  if (!scenario) return Failure(ScenarioLoadStatus::kInvalidInput, std::move(problems));
  ScenarioLoadResult result;
  result.status = ScenarioLoadStatus::kOk;
  result.scenario = std::move(scenario);
  return result;
}

ScenarioLoadResult LoadScenarioFromString(std::string_view text) {
  if (auto nesting = CheckNesting(text)) return Failure(ScenarioLoadStatus::kInvalidInput, {*nesting});
  PathTrackingParser parser;
  json document;
  if (!json::sax_parse(text.begin(), text.end(), &parser, json::input_format_t::json, /*strict=*/true,
                       /*ignore_comments=*/false)) {
    std::vector<InputProblem> problems = parser.problems();
    if (problems.empty()) problems.push_back({"(document)", "not valid JSON"});
    for (auto& p : problems)
      if (p.path == "(document)" && p.reason.rfind("not valid JSON at byte ", 0) == 0) {
        const std::size_t byte = std::stoul(p.reason.substr(23));
        p.reason = "not valid JSON at " + LineColumn(text, byte) + p.reason.substr(p.reason.find(':'));
      }
    return Failure(ScenarioLoadStatus::kInvalidInput, std::move(problems));
  }
  if (!parser.problems().empty()) return Failure(ScenarioLoadStatus::kInvalidInput, parser.problems());
  document = parser.Release();
  return LoadScenarioFromJson(document);
}

ScenarioLoadResult LoadScenarioFromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Failure(ScenarioLoadStatus::kIoError, {{path, "cannot open the file"}});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Failure(ScenarioLoadStatus::kIoError, {{path, "cannot read the file"}});
  return LoadScenarioFromString(text.str());
}

json ScenarioToJson(const Scenario& s) {
  json doc;
  if (!s.name.empty()) doc["name"] = s.name;
  doc["mass"] = s.mass;
  doc["gravity"] = WriteVec3(s.gravity);
  doc["friction_sides"] = s.friction_sides;
  doc["com_box"] = {{"min", WriteVec3(s.com_box.min())}, {"max", WriteVec3(s.com_box.max())}};
  auto polytope = [](const AccelerationPolytope& g) {
    json vertices = json::array();
    for (const Vec3& v : g.vertices()) vertices.push_back(WriteVec3(v));
    return json{{"vertices", vertices}};
  };
  doc["acceleration_polytope"] = polytope(s.acceleration_polytope);
  json stances = json::array();
  for (const Stance& stance : s.stances) {
    json contacts = json::array();
    for (const Contact& c : stance.contacts) {
      json contact{{"name", c.name()}, {"type", ToString(c.type())}, {"position", WriteVec3(c.position())},
                   {"friction", c.friction()}, {"fmin", c.bounds().min}};
      json rows = json::array();
      for (int r = 0; r < 3; ++r) rows.push_back(WriteVec3(c.frame().row(r).transpose()));
      contact["rotation"] = rows;
      if (c.type() == ContactType::kSurface) contact["half_extents"] = {c.half_extents().x(), c.half_extents().y()};
      if (std::isfinite(c.bounds().max)) contact["fmax"] = c.bounds().max;
      contacts.push_back(contact);
    }
    json entry{{"name", stance.name}, {"action", ToString(stance.action)}, {"contacts", contacts}};
    if (stance.acceleration_polytope) entry["acceleration_polytope"] = polytope(*stance.acceleration_polytope);
    stances.push_back(entry);
  }
  doc["stances"] = stances;
  json mpc{{"dt", s.mpc.dt}, {"horizon", s.mpc.horizon}, {"lookahead", s.mpc.lookahead},
           {"weights", {{"state", s.mpc.state_weight}, {"jerk", s.mpc.jerk_weight}}}};
  if (s.mpc.initial_state)
    mpc["initial_state"] = {{"c", WriteVec3(s.mpc.initial_state->c)}, {"cd", WriteVec3(s.mpc.initial_state->cd)},
                            {"cdd", WriteVec3(s.mpc.initial_state->cdd)}};
  if (s.mpc.target) mpc["target"] = WriteVec3(*s.mpc.target);
  doc["mpc"] = mpc;
  return doc;
}

const char* ToString(ScenarioLoadStatus status) {
  switch (status) {
    case ScenarioLoadStatus::kNotRun: return "not_run";
    case ScenarioLoadStatus::kOk: return "ok";
    case ScenarioLoadStatus::kInvalidInput: return "invalid_input";
    case ScenarioLoadStatus::kIoError: return "io_error";
  }
  return "unknown";
}

}  // namespace polystance
