#pragma once
/// \file A JSON Schema (draft 2020-12) validator for the subset of keywords the project's schemas
/// use. A schema that uses any other keyword is rejected when loaded, so nothing is silently
/// ignored (SCN-001).

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polystance/core/types.h"

namespace polystance {

/// Supported: type (string or array), properties, required, additionalProperties (bool or
/// schema), items, minItems, maxItems, enum, const, minimum, maximum, exclusiveMinimum,
/// exclusiveMaximum, minLength, $ref ("#/$defs/NAME"), $defs, allOf, anyOf, oneOf, not, and the
/// annotations $schema, $id, $comment, title, description, default, examples.
class JsonSchema {
 public:
  /// Throws std::invalid_argument naming the schema path of an unsupported or malformed keyword.
  explicit JsonSchema(nlohmann::json schema);

  /// Every violation, in document order, as (JSON path of the instance, reason). Paths look like
  /// `stances[2].contacts[0].normal`; the document root is `(document)`.
  std::vector<InputProblem> Validate(const nlohmann::json& instance) const;

 private:
  void CheckSchema(const nlohmann::json& schema, const std::string& where) const;
  void ValidateNode(const nlohmann::json& schema, const nlohmann::json& instance,
                    const std::string& path, std::vector<InputProblem>& out, int depth) const;
  const nlohmann::json& Resolve(const nlohmann::json& schema) const;
  nlohmann::json root_;
};

/// `parent.member` / `parent[index]`, with the root written `(document)`.
std::string JsonPathMember(const std::string& parent, const std::string& member);
std::string JsonPathIndex(const std::string& parent, std::size_t index);

}  // namespace polystance
