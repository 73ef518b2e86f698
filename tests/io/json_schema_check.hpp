// A small JSON Schema validator for the subset the scenario schema uses (no C++ validator is
// packaged in Debian): type, const, enum, properties, required, additionalProperties (bool or
// schema), items, minItems, maxItems, minimum, maximum, exclusiveMinimum, oneOf, anyOf and
// local $ref ("#/$defs/..."). Annotations (description, default, title) are ignored; any
// other keyword is reported as unsupported, so the validator cannot silently skip a rule.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace owb::test {

class SchemaChecker {
 public:
  explicit SchemaChecker(nlohmann::json schema) : root_(std::move(schema)) {}
  /// Empty when `doc` is valid; otherwise one message per violation ("<path>: <rule>").
  [[nodiscard]] std::vector<std::string> Validate(const nlohmann::json& doc) const;

 private:
  void Check(const nlohmann::json& schema, const nlohmann::json& doc, const std::string& path,
             std::vector<std::string>* errors) const;
  const nlohmann::json& Resolve(const std::string& ref) const;
  nlohmann::json root_;
};

}  // namespace owb::test
