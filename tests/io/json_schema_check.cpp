#include "io/json_schema_check.hpp"

#include <cmath>
#include <string>

namespace owb::test {
namespace {

bool HasType(const nlohmann::json& doc, const std::string& type) {
  if (type == "object") return doc.is_object();
  if (type == "array") return doc.is_array();
  if (type == "string") return doc.is_string();
  if (type == "boolean") return doc.is_boolean();
  if (type == "null") return doc.is_null();
  if (type == "number") return doc.is_number();
  if (type == "integer") {
    return doc.is_number_integer() ||
           (doc.is_number_float() && std::floor(doc.get<double>()) == doc.get<double>());
  }
  return false;
}

// The JSON pointer of a member: path + "/" + name, built in place.
std::string Child(const std::string& path, const std::string& name) {
  std::string out;
  out.reserve(path.size() + 1 + name.size());
  out += path;
  out += '/';
  out += name;
  return out;
}

}  // namespace

const nlohmann::json& SchemaChecker::Resolve(const std::string& ref) const {
  if (ref.rfind("#/", 0) != 0) throw std::runtime_error("unsupported $ref " + ref);
  return root_.at(nlohmann::json::json_pointer(ref.substr(1)));
}

std::vector<std::string> SchemaChecker::Validate(const nlohmann::json& doc) const {
  std::vector<std::string> errors;
  Check(root_, doc, "", &errors);
  return errors;
}

void SchemaChecker::Check(const nlohmann::json& s, const nlohmann::json& doc,
                          const std::string& path, std::vector<std::string>* errors) const {
  const std::string where = path.empty() ? "(root)" : path;
  auto fail = [&](const std::string& rule) { errors->push_back(where + ": " + rule); };
  for (const auto& [key, value] : s.items()) {
    if (key == "$ref") {
      Check(Resolve(value.get<std::string>()), doc, path, errors);
    } else if (key == "type") {
      bool ok = false;
      if (value.is_array()) {
        for (const auto& t : value) ok = ok || HasType(doc, t.get<std::string>());
      } else {
        ok = HasType(doc, value.get<std::string>());
      }
      if (!ok) fail("type must be " + value.dump());
    } else if (key == "const") {
      if (doc != value) fail("must be " + value.dump());
    } else if (key == "enum") {
      bool found = false;
      for (const auto& e : value) found = found || doc == e;
      if (!found) fail("must be one of " + value.dump());
    } else if (key == "properties") {
      if (!doc.is_object()) continue;
      for (const auto& [name, sub] : value.items()) {
        if (doc.contains(name)) Check(sub, doc.at(name), Child(path, name), errors);
      }
    } else if (key == "required") {
      if (!doc.is_object()) continue;
      for (const auto& name : value) {
        if (!doc.contains(name.get<std::string>())) fail("missing " + name.dump());
      }
    } else if (key == "additionalProperties") {
      if (!doc.is_object()) continue;
      const nlohmann::json empty = nlohmann::json::object();
      const nlohmann::json& props = s.contains("properties") ? s.at("properties") : empty;
      for (const auto& [name, sub] : doc.items()) {
        if (props.contains(name)) continue;
        if (value.is_boolean()) {
          if (!value.get<bool>()) fail("unknown property \"" + name + "\"");
        } else {
          Check(value, sub, Child(path, name), errors);
        }
      }
    } else if (key == "items") {
      if (!doc.is_array()) continue;
      for (std::size_t i = 0; i < doc.size(); ++i) {
        Check(value, doc[i], path + "/" + std::to_string(i), errors);
      }
    } else if (key == "minItems") {
      if (doc.is_array() && doc.size() < value.get<std::size_t>()) fail("too few items");
    } else if (key == "maxItems") {
      if (doc.is_array() && doc.size() > value.get<std::size_t>()) fail("too many items");
    } else if (key == "minimum") {
      if (doc.is_number() && doc.get<double>() < value.get<double>()) fail("below minimum");
    } else if (key == "maximum") {
      if (doc.is_number() && doc.get<double>() > value.get<double>()) fail("above maximum");
    } else if (key == "exclusiveMinimum") {
      if (doc.is_number() && !(doc.get<double>() > value.get<double>())) {
        fail("must exceed " + value.dump());
      }
    } else if (key == "oneOf" || key == "anyOf") {
      int matches = 0;
      for (const auto& sub : value) {
        std::vector<std::string> sub_errors;
        Check(sub, doc, path, &sub_errors);
        matches += sub_errors.empty();
      }
      if (key == "oneOf" ? matches != 1 : matches == 0) {
        fail(key + ": " + std::to_string(matches) + " alternatives match");
      }
    } else if (key == "description" || key == "default" || key == "title" || key == "$schema" ||
               key == "$id" || key == "$defs") {
      // annotations
    } else {
      fail("unsupported schema keyword " + key);
    }
  }
}

}  // namespace owb::test
