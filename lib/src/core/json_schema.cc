#include "polystance/core/json_schema.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace polystance {
namespace {

using nlohmann::json;

const std::set<std::string>& SupportedKeywords() {
  static const std::set<std::string> keywords = {
      "type", "properties", "required", "additionalProperties", "items", "minItems",
      "maxItems", "enum", "const", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
      "minLength", "$ref", "$defs", "allOf", "anyOf", "oneOf", "not", "$schema", "$id",
      "$comment", "title", "description", "default", "examples"};
  return keywords;
}

// JSON Schema types of an instance; an integer-valued number is also an "integer".
bool HasType(const json& instance, const std::string& type) {
  if (type == "object") return instance.is_object();
  if (type == "array") return instance.is_array();
  if (type == "string") return instance.is_string();
  if (type == "boolean") return instance.is_boolean();
  if (type == "null") return instance.is_null();
  if (type == "number") return instance.is_number();
  if (type == "integer") {
    if (instance.is_number_integer()) return true;
    if (!instance.is_number_float()) return false;
    const double v = instance.get<double>();
    return std::isfinite(v) && v == std::floor(v);
  }
  return false;
}

std::string Describe(const json& instance) {
  if (instance.is_object()) return "an object";
  if (instance.is_array()) return "an array";
  if (instance.is_string()) return "a string";
  if (instance.is_boolean()) return "a boolean";
  if (instance.is_null()) return "null";
  return "a number";
}

std::string Article(const std::string& type) {
  if (type == "object" || type == "array" || type == "integer") return "an " + type;
  if (type == "null") return "null";
  return "a " + type;
}

std::string FormatNumber(const json& value) {
  std::ostringstream out;
  out << value.get<double>();
  return out.str();
}

std::string JoinEnum(const json& values) {
  std::string joined;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) joined += (i + 1 == values.size()) ? " or " : ", ";
    joined += values[i].is_string() ? values[i].get<std::string>() : values[i].dump();
  }
  return joined;
}

constexpr int kMaxDepth = 64;  // deeper instances are reported, not recursed into

}  // namespace

std::string JsonPathMember(const std::string& parent, const std::string& member) {
  // An empty key is written "" so that every path names something (found by fuzzing).
  const std::string name = member.empty() ? "\"\"" : member;
  return parent == "(document)" || parent.empty() ? name : parent + "." + name;
}

std::string JsonPathIndex(const std::string& parent, std::size_t index) {
  return (parent.empty() ? std::string("(document)") : parent) + "[" + std::to_string(index) + "]";
}

JsonSchema::JsonSchema(json schema) : root_(std::move(schema)) { CheckSchema(root_, "#"); }

void JsonSchema::CheckSchema(const json& schema, const std::string& where) const {
  if (schema.is_boolean()) return;
  if (!schema.is_object()) throw std::invalid_argument(where + ": a schema must be an object");
  for (const auto& [key, value] : schema.items()) {
    if (!SupportedKeywords().count(key))
      throw std::invalid_argument(where + ": unsupported JSON Schema keyword '" + key + "'");
    const std::string at = where + "/" + key;
    if (key == "properties" || key == "$defs") {
      if (!value.is_object()) throw std::invalid_argument(at + ": must be an object");
      for (const auto& [name, sub] : value.items()) CheckSchema(sub, at + "/" + name);
    } else if (key == "items" || key == "not" || (key == "additionalProperties" && !value.is_boolean())) {
      CheckSchema(value, at);
    } else if (key == "allOf" || key == "anyOf" || key == "oneOf") {
      if (!value.is_array() || value.empty()) throw std::invalid_argument(at + ": must be a non-empty array");
      for (std::size_t i = 0; i < value.size(); ++i) CheckSchema(value[i], at + "/" + std::to_string(i));
    } else if (key == "$ref") {
      if (!value.is_string()) throw std::invalid_argument(at + ": must be a string");
      Resolve(schema);  // throws when the target does not exist
    } else if (key == "required" || key == "enum") {
      if (!value.is_array()) throw std::invalid_argument(at + ": must be an array");
    } else if (key == "type") {
      if (!value.is_string() && !value.is_array()) throw std::invalid_argument(at + ": must be a string or array");
    } else if (key == "minItems" || key == "maxItems" || key == "minLength") {
      if (!value.is_number_unsigned()) throw std::invalid_argument(at + ": must be a non-negative integer");
    } else if (key == "minimum" || key == "maximum" || key == "exclusiveMinimum" || key == "exclusiveMaximum") {
      if (!value.is_number()) throw std::invalid_argument(at + ": must be a number");
    }
  }
}

const json& JsonSchema::Resolve(const json& schema) const {
  if (!schema.is_object() || !schema.contains("$ref")) return schema;
  const std::string ref = schema["$ref"].get<std::string>();
  const std::string prefix = "#/$defs/";
  if (ref.rfind(prefix, 0) != 0) throw std::invalid_argument("$ref '" + ref + "': only #/$defs/NAME is supported");
  const std::string name = ref.substr(prefix.size());
  if (!root_.contains("$defs") || !root_["$defs"].contains(name))
    throw std::invalid_argument("$ref '" + ref + "': no such definition");
  return root_["$defs"][name];
}

std::vector<InputProblem> JsonSchema::Validate(const json& instance) const {
  std::vector<InputProblem> problems;
  ValidateNode(root_, instance, "(document)", problems, 0);
  return problems;
}

void JsonSchema::ValidateNode(const json& schema_in, const json& instance, const std::string& path,
                              std::vector<InputProblem>& out, int depth) const {
  if (depth > kMaxDepth) {
    out.push_back({path, "nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)"});
    return;
  }
  if (schema_in.is_boolean()) {
    if (!schema_in.get<bool>()) out.push_back({path, "is not allowed here"});
    return;
  }
  const json& schema = Resolve(schema_in);
  if (&schema != &schema_in) {
    ValidateNode(schema, instance, path, out, depth + 1);
    // Sibling keywords of $ref are validated too (draft 2020-12).
  }

  if (auto it = schema_in.find("type"); it != schema_in.end()) {
    std::vector<std::string> types;
    if (it->is_string()) types.push_back(it->get<std::string>());
    else for (const auto& t : *it) types.push_back(t.get<std::string>());
    const bool ok = std::any_of(types.begin(), types.end(), [&](const std::string& t) { return HasType(instance, t); });
    if (!ok) {
      std::string expected;
      for (std::size_t i = 0; i < types.size(); ++i) expected += (i ? " or " : "") + Article(types[i]);
      out.push_back({path, "must be " + expected + " (got " + Describe(instance) + ")"});
      return;  // the remaining keywords would only repeat the type mismatch
    }
  }
  if (auto it = schema_in.find("enum"); it != schema_in.end()) {
    if (std::find(it->begin(), it->end(), instance) == it->end())
      out.push_back({path, "must be one of " + JoinEnum(*it)});
  }
  if (auto it = schema_in.find("const"); it != schema_in.end() && *it != instance)
    out.push_back({path, "must be " + it->dump()});

  if (instance.is_number()) {
    const double v = instance.get<double>();
    if (auto it = schema_in.find("minimum"); it != schema_in.end() && !(v >= it->get<double>()))
      out.push_back({path, "must be >= " + FormatNumber(*it)});
    if (auto it = schema_in.find("exclusiveMinimum"); it != schema_in.end() && !(v > it->get<double>()))
      out.push_back({path, "must be > " + FormatNumber(*it)});
    if (auto it = schema_in.find("maximum"); it != schema_in.end() && !(v <= it->get<double>()))
      out.push_back({path, "must be <= " + FormatNumber(*it)});
    if (auto it = schema_in.find("exclusiveMaximum"); it != schema_in.end() && !(v < it->get<double>()))
      out.push_back({path, "must be < " + FormatNumber(*it)});
  }
  if (instance.is_string()) {
    if (auto it = schema_in.find("minLength"); it != schema_in.end() &&
        instance.get_ref<const std::string&>().size() < it->get<std::size_t>())
      out.push_back({path, it->get<std::size_t>() == 1 ? "must be a non-empty string"
                                                         : "must have at least " + it->dump() + " characters"});
  }
  if (instance.is_array()) {
    const std::size_t n = instance.size();
    const auto min_it = schema_in.find("minItems");
    const auto max_it = schema_in.find("maxItems");
    const bool has_min = min_it != schema_in.end(), has_max = max_it != schema_in.end();
    const std::size_t lo = has_min ? min_it->get<std::size_t>() : 0;
    const std::size_t hi = has_max ? max_it->get<std::size_t>() : 0;
    if (has_min && has_max && lo == hi && n != lo) {
      out.push_back({path, "must have exactly " + std::to_string(lo) + " items (got " + std::to_string(n) + ")"});
    } else {
      if (has_min && n < lo)
        out.push_back({path, lo == 1 ? "must not be empty"
                                     : "must have at least " + std::to_string(lo) + " items (got " + std::to_string(n) + ")"});
      if (has_max && n > hi)
        out.push_back({path, "must have at most " + std::to_string(hi) + " items (got " + std::to_string(n) + ")"});
    }
    if (auto it = schema_in.find("items"); it != schema_in.end()) {
      const std::size_t limit = has_max ? std::min(n, hi) : n;  // do not flood on oversized arrays
      for (std::size_t i = 0; i < limit; ++i) ValidateNode(*it, instance[i], JsonPathIndex(path, i), out, depth + 1);
    }
  }
  if (instance.is_object()) {
    if (auto it = schema_in.find("required"); it != schema_in.end()) {
      for (const auto& name : *it)
        if (!instance.contains(name.get<std::string>()))
          out.push_back({JsonPathMember(path, name.get<std::string>()), "is required"});
    }
    const auto props = schema_in.find("properties");
    const auto additional = schema_in.find("additionalProperties");
    for (const auto& [key, value] : instance.items()) {
      const std::string child = JsonPathMember(path, key);
      if (props != schema_in.end() && props->contains(key)) {
        ValidateNode((*props)[key], value, child, out, depth + 1);
      } else if (additional != schema_in.end()) {
        if (additional->is_boolean()) {
          if (!additional->get<bool>()) out.push_back({child, "unknown field"});
        } else {
          ValidateNode(*additional, value, child, out, depth + 1);
        }
      }
    }
  }
  if (auto it = schema_in.find("allOf"); it != schema_in.end())
    for (const auto& sub : *it) ValidateNode(sub, instance, path, out, depth + 1);
  auto count_matches = [&](const json& list) {
    int matches = 0;
    for (const auto& sub : list) {
      std::vector<InputProblem> scratch;
      ValidateNode(sub, instance, path, scratch, depth + 1);
      if (scratch.empty()) ++matches;
    }
    return matches;
  };
  if (auto it = schema_in.find("anyOf"); it != schema_in.end() && count_matches(*it) == 0)
    out.push_back({path, "matches none of the allowed forms"});
  if (auto it = schema_in.find("oneOf"); it != schema_in.end()) {
    const int matches = count_matches(*it);
    if (matches != 1)
      out.push_back({path, matches == 0 ? "matches none of the allowed forms" : "matches more than one of the exclusive forms"});
  }
  if (auto it = schema_in.find("not"); it != schema_in.end()) {
    std::vector<InputProblem> scratch;
    ValidateNode(*it, instance, path, scratch, depth + 1);
    if (scratch.empty()) out.push_back({path, "matches a form that is not allowed"});
  }
}

}  // namespace polystance
