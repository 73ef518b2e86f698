// Checked access to a parsed JSON document for the scenario reader: every value is read through
// these helpers, so that each error names the JSON path and the rule broken
// (problem.md §7, "task.waypoints[3].quat_wxyz: not a unit quaternion (norm 0.71)").
// Errors are raised as InputError and caught at the reader's boundary (ReadScenarioString): the
// reader itself never throws.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace owb::io {

/// A bad-input error; what() is the whole message ("<path>: <rule>").
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws InputError("<path>: <rule>") (just "<rule>" when the path is empty).
[[noreturn]] void Fail(const std::string& path, const std::string& rule);

/// Every number must satisfy |x| ≤ kMaxMagnitude (catches absurd and overflowing values).
inline constexpr double kMaxMagnitude = 1e9;
/// A quaternion with |‖q‖ - 1| ≤ kQuatTolerance is normalised silently; beyond, an error.
inline constexpr double kQuatTolerance = 1e-6;

/// "a.b" from "a" and "b" ("b" when the parent is the root).
std::string Key(const std::string& path, const std::string& key);
/// "a[3]".
std::string Index(const std::string& path, std::size_t i);
/// The JSON type name of j as the messages use it ("object", "array", "string", "number", ...).
std::string TypeName(const nlohmann::json& j);
/// A number formatted for messages (%.6g).
std::string Num(double v);

/// Parses text as JSON: rejects duplicate keys (with their path) and reports syntax errors and
/// number overflow with line and column. `what` prefixes the message (may be empty).
nlohmann::json ParseJson(const std::string& text, const std::string& what);

/// The readers' no-throw boundary: runs `read` and turns every exception into false with
/// *error set (`what` names the document in messages about internal failures).
bool Guarded(const std::function<void()>& read, const char* what, std::string* error);

/// The whole file as bytes; false when it cannot be opened or read.
bool ReadTextFile(const std::string& path, std::string* text);

/// One JSON object with its path. Keys must be among `allowed` (else "unknown key").
class Object {
 public:
  Object(const nlohmann::json& j, std::string path, std::initializer_list<const char*> allowed);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool Has(const char* key) const;
  /// The value at key; error "missing required key" when absent.
  [[nodiscard]] const nlohmann::json& Required(const char* key) const;
  [[nodiscard]] std::string PathOf(const char* key) const { return Key(path_, key); }

  [[nodiscard]] double Number(const char* key, double def) const;
  [[nodiscard]] double RequiredNumber(const char* key) const;
  [[nodiscard]] bool Bool(const char* key, bool def) const;
  [[nodiscard]] std::int64_t Integer(const char* key, std::int64_t def) const;
  [[nodiscard]] std::string String(const char* key, const std::string& def) const;

  /// Numbers with a rule: > 0, ≥ 0, within [lo, hi].
  [[nodiscard]] double Positive(const char* key, double def) const;
  [[nodiscard]] double NonNegative(const char* key, double def) const;
  [[nodiscard]] double InRange(const char* key, double def, double lo, double hi) const;

  [[nodiscard]] const nlohmann::json& json() const { return j_; }

 private:
  const nlohmann::json& j_;
  std::string path_;
};

double AsNumber(const nlohmann::json& j, const std::string& path);
bool AsBool(const nlohmann::json& j, const std::string& path);
std::int64_t AsInteger(const nlohmann::json& j, const std::string& path);
std::string AsString(const nlohmann::json& j, const std::string& path);
/// A file name: a non-empty string without NUL bytes (the file system would read a name cut at
/// the first NUL, i.e. another file).
std::string AsFileName(const nlohmann::json& j, const std::string& path);
/// An array (error otherwise), size within [min_size, max_size].
const nlohmann::json& AsArray(const nlohmann::json& j, const std::string& path,
                              std::size_t min_size = 0, std::size_t max_size = SIZE_MAX);
/// A fixed-size array of numbers.
std::vector<double> AsNumbers(const nlohmann::json& j, const std::string& path, std::size_t n);
Eigen::Vector3d AsVec3(const nlohmann::json& j, const std::string& path);
Eigen::Vector2d AsVec2(const nlohmann::json& j, const std::string& path);
/// [w, x, y, z], unit within kQuatTolerance (then normalised).
Eigen::Quaterniond AsQuatWxyz(const nlohmann::json& j, const std::string& path);
/// One of `names` (error lists them); returns the index.
int AsEnum(const nlohmann::json& j, const std::string& path,
           std::initializer_list<const char*> names);

}  // namespace owb::io
