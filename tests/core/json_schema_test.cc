// The JSON Schema validator (spec/core.md SCN-001).
#include <gtest/gtest.h>

#include <stdexcept>

#include "polystance/core/json_schema.h"
#include "polystance/core/scenario_io.h"

namespace polystance {
namespace {

using nlohmann::json;

bool HasProblem(const std::vector<InputProblem>& problems, const std::string& path, const std::string& reason_part) {
  for (const auto& p : problems)
    if (p.path == path && p.reason.find(reason_part) != std::string::npos) return true;
  return false;
}

TEST(JsonSchema, SCN_001_RejectsUnsupportedKeywords) {
  EXPECT_THROW(JsonSchema(json{{"type", "object"}, {"patternProperties", json::object()}}), std::invalid_argument);
  EXPECT_THROW(JsonSchema(json{{"$ref", "#/$defs/missing"}}), std::invalid_argument);
  EXPECT_THROW(JsonSchema(json{{"properties", {{"a", {{"format", "email"}}}}}}), std::invalid_argument);
  EXPECT_NO_THROW(JsonSchema(json::parse(ScenarioSchemaText())));
}

TEST(JsonSchema, SCN_001_KeywordsAndPaths) {
  const JsonSchema schema(json::parse(R"({
    "type": "object", "required": ["a", "list"], "additionalProperties": false,
    "properties": {
      "a": {"type": "integer", "minimum": 1, "maximum": 5},
      "b": {"enum": ["x", "y"]},
      "list": {"type": "array", "minItems": 1, "maxItems": 2, "items": {"$ref": "#/$defs/pos"}},
      "c": {"anyOf": [{"type": "string"}, {"type": "number", "exclusiveMinimum": 0}]},
      "d": {"oneOf": [{"type": "number"}, {"type": "integer"}]},
      "e": {"not": {"const": 3}},
      "s": {"type": "string", "minLength": 1}
    },
    "$defs": {"pos": {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 10}}
  })"));
  EXPECT_TRUE(schema.Validate(json::parse(R"({"a": 2, "list": [1.5], "c": "s", "d": 1.5, "e": 4})")).empty());
  const auto problems = schema.Validate(json::parse(
      R"({"a": 7, "b": "z", "list": [0, 11, 3], "c": -1, "d": 2, "e": 3, "s": "", "extra": true})"));
  EXPECT_TRUE(HasProblem(problems, "a", "must be <= 5"));
  EXPECT_TRUE(HasProblem(problems, "b", "must be one of x or y"));
  EXPECT_TRUE(HasProblem(problems, "list", "must have at most 2 items"));
  EXPECT_TRUE(HasProblem(problems, "list[0]", "must be > 0"));
  EXPECT_TRUE(HasProblem(problems, "list[1]", "must be < 10"));
  EXPECT_TRUE(HasProblem(problems, "c", "matches none"));
  EXPECT_TRUE(HasProblem(problems, "d", "more than one"));
  EXPECT_TRUE(HasProblem(problems, "e", "not allowed"));
  EXPECT_TRUE(HasProblem(problems, "s", "non-empty"));
  EXPECT_TRUE(HasProblem(problems, "extra", "unknown field"));
  EXPECT_EQ(problems.size(), 10u);
  const auto missing = schema.Validate(json::parse(R"({"a": 1.0})"));  // 1.0 is an integer
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], (InputProblem{"list", "is required"}));
  EXPECT_TRUE(HasProblem(schema.Validate(json::array()), "(document)", "must be an object (got an array)"));
}

}  // namespace
}  // namespace polystance
