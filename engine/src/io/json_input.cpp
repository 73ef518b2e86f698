#include "io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <set>

namespace owb::io {

void Fail(const std::string& path, const std::string& rule) {
  throw InputError(path.empty() ? rule : path + ": " + rule);
}

std::string Key(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string TypeName(const nlohmann::json& j) {
  if (j.is_number()) return "number";
  return j.type_name();
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

namespace {

// nlohmann prefixes every message with "[json.exception.<kind>.<id>] ".
std::string StripPrefix(const std::string& what) {
  const std::size_t close = what.find("] ");
  return (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
             ? what.substr(close + 2)
             : what;
}

// Line and column (1-based) of byte offset `pos` in text.
std::string LineColumn(const std::string& text, std::size_t pos) {
  std::size_t line = 1;
  std::size_t col = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// The parse callback keeps a stack of the containers being read, so that a duplicate key (which
// nlohmann would silently overwrite) can be reported with its JSON path.
struct Frame {
  bool is_array = false;
  std::size_t index = 0;  // arrays: the element being read
  std::string key;        // objects: the key being read
  std::set<std::string> keys;
};

std::string FramesPath(const std::vector<Frame>& frames) {
  std::string path;
  for (const Frame& f : frames) path = f.is_array ? Index(path, f.index) : Key(path, f.key);
  return path;
}

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& what) {
  std::vector<Frame> frames;
  auto element_done = [&frames] {
    if (!frames.empty() && frames.back().is_array) ++frames.back().index;
  };
  const nlohmann::json::parser_callback_t cb = [&](int /*depth*/, nlohmann::json::parse_event_t ev,
                                                   nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (ev) {
      case E::object_start:
      case E::array_start:
        frames.push_back(Frame{ev == E::array_start, 0, {}, {}});
        break;
      case E::object_end:
      case E::array_end:
        if (!frames.empty()) frames.pop_back();
        element_done();
        break;
      case E::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) Fail(FramesPath(frames), "duplicate key");
        break;
      }
      case E::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, cb);
  } catch (const nlohmann::json::parse_error& e) {
    Fail(what, StripPrefix(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // Number overflow carries the offending token but no position: find it in the text.
    const std::string msg = StripPrefix(e.what());
    const std::size_t q0 = msg.find('\'');
    const std::size_t q1 = msg.rfind('\'');
    std::string where;
    if (q0 != std::string::npos && q1 > q0) {
      const std::size_t pos = text.find(msg.substr(q0 + 1, q1 - q0 - 1));
      if (pos != std::string::npos) where = LineColumn(text, pos) + ": ";
    }
    Fail(what, where + msg);
  } catch (const nlohmann::json::exception& e) {
    Fail(what, StripPrefix(e.what()));
  }
}

bool Guarded(const std::function<void()>& read, const char* what, std::string* error) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    *error = e.what();
  } catch (const std::bad_alloc&) {
    *error = std::string("out of memory while reading the ") + what;
  } catch (const std::exception& e) {
    *error = std::string(what) + ": " + e.what();
  }
  return false;
}

bool ReadTextFile(const std::string& path, std::string* text) {
  // A directory opens as a stream on Linux and then throws from the first read.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  try {
    text->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception&) {
    return false;
  }
  return !in.bad();
}

Object::Object(const nlohmann::json& j, std::string path,
               std::initializer_list<const char*> allowed)
    : j_(j), path_(std::move(path)) {
  if (!j.is_object()) Fail(path_, "must be an object, not " + TypeName(j));
  for (const auto& [key, value] : j.items()) {
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&k = key](const char* a) { return k == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      Fail(Key(path_, key), "unknown key (allowed: " + list + ")");
    }
  }
}

bool Object::Has(const char* key) const { return j_.contains(key); }

const nlohmann::json& Object::Required(const char* key) const {
  if (!j_.contains(key)) Fail(PathOf(key), "missing required key");
  return j_.at(key);
}

double Object::Number(const char* key, double def) const {
  return Has(key) ? AsNumber(j_.at(key), PathOf(key)) : def;
}

double Object::RequiredNumber(const char* key) const {
  return AsNumber(Required(key), PathOf(key));
}

bool Object::Bool(const char* key, bool def) const {
  return Has(key) ? AsBool(j_.at(key), PathOf(key)) : def;
}

std::int64_t Object::Integer(const char* key, std::int64_t def) const {
  return Has(key) ? AsInteger(j_.at(key), PathOf(key)) : def;
}

std::string Object::String(const char* key, const std::string& def) const {
  return Has(key) ? AsString(j_.at(key), PathOf(key)) : def;
}

double Object::Positive(const char* key, double def) const {
  const double v = Number(key, def);
  if (!(v > 0.0)) Fail(PathOf(key), "must be > 0 (got " + Num(v) + ")");
  return v;
}

double Object::NonNegative(const char* key, double def) const {
  const double v = Number(key, def);
  if (!(v >= 0.0)) Fail(PathOf(key), "must be >= 0 (got " + Num(v) + ")");
  return v;
}

double Object::InRange(const char* key, double def, double lo, double hi) const {
  const double v = Number(key, def);
  if (!(v >= lo && v <= hi)) {
    Fail(PathOf(key), "must be in [" + Num(lo) + ", " + Num(hi) + "] (got " + Num(v) + ")");
  }
  return v;
}

double AsNumber(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) Fail(path, "must be a number, not " + TypeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) {
    Fail(path, "number out of range (|x| > " + Num(kMaxMagnitude) + ")");
  }
  return v;
}

bool AsBool(const nlohmann::json& j, const std::string& path) {
  if (!j.is_boolean()) Fail(path, "must be a boolean, not " + TypeName(j));
  return j.get<bool>();
}

std::int64_t AsInteger(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number_integer()) {
    Fail(path, "must be an integer, not " + (j.is_number() ? "a fractional number" : TypeName(j)));
  }
  if (j.is_number_unsigned() &&
      j.get<std::uint64_t>() > static_cast<std::uint64_t>(kMaxMagnitude)) {
    Fail(path, "number out of range (|x| > " + Num(kMaxMagnitude) + ")");
  }
  const std::int64_t v = j.get<std::int64_t>();
  if (std::abs(static_cast<double>(v)) > kMaxMagnitude) {
    Fail(path, "number out of range (|x| > " + Num(kMaxMagnitude) + ")");
  }
  return v;
}

std::string AsString(const nlohmann::json& j, const std::string& path) {
  if (!j.is_string()) Fail(path, "must be a string, not " + TypeName(j));
  return j.get<std::string>();
}

std::string AsFileName(const nlohmann::json& j, const std::string& path) {
  std::string s = AsString(j, path);
  if (s.empty()) Fail(path, "must be a file name, not an empty string");
  if (s.find('\0') != std::string::npos) Fail(path, "must be a file name without NUL bytes");
  return s;
}

const nlohmann::json& AsArray(const nlohmann::json& j, const std::string& path,
                              std::size_t min_size, std::size_t max_size) {
  if (!j.is_array()) Fail(path, "must be an array, not " + TypeName(j));
  if (min_size == max_size && j.size() != min_size) {
    Fail(path, "must have exactly " + std::to_string(min_size) + " elements (got " +
                   std::to_string(j.size()) + ")");
  }
  if (j.size() < min_size) {
    Fail(path, "must have at least " + std::to_string(min_size) + " elements (got " +
                   std::to_string(j.size()) + ")");
  }
  if (j.size() > max_size) {
    Fail(path, "must have at most " + std::to_string(max_size) + " elements (got " +
                   std::to_string(j.size()) + ")");
  }
  return j;
}

std::vector<double> AsNumbers(const nlohmann::json& j, const std::string& path, std::size_t n) {
  AsArray(j, path, n, n);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = AsNumber(j[i], Index(path, i));
  return v;
}

Eigen::Vector3d AsVec3(const nlohmann::json& j, const std::string& path) {
  const std::vector<double> v = AsNumbers(j, path, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d AsVec2(const nlohmann::json& j, const std::string& path) {
  const std::vector<double> v = AsNumbers(j, path, 2);
  return {v[0], v[1]};
}

Eigen::Quaterniond AsQuatWxyz(const nlohmann::json& j, const std::string& path) {
  const std::vector<double> v = AsNumbers(j, path, 4);
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= kQuatTolerance)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "not a unit quaternion (norm %.8g, tolerance 1e-06)", norm);
    Fail(path, buf);
  }
  q.normalize();
  return q;
}

int AsEnum(const nlohmann::json& j, const std::string& path,
           std::initializer_list<const char*> names) {
  const std::string s = AsString(j, path);
  int i = 0;
  std::string list;
  for (const char* n : names) {
    if (s == n) return i;
    list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
    ++i;
  }
  Fail(path, "must be one of " + list + " (got \"" + s + "\")");
}

}  // namespace owb::io
