// Occupancy maps of files.md `occupancy_map` (ROS map_server conventions, see the header).
#include "io/occupancy_map.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "io/json_input.hpp"

namespace owb::io {
namespace {

struct Thresholds {
  double occupied = 0.65;  // ROS map_server defaults
  double free = 0.196;
};

void CheckThresholds(const Thresholds& th, const std::string& where) {
  if (!(th.free >= 0.0 && th.free < th.occupied && th.occupied <= 1.0)) {
    Fail(where, "needs 0 <= free_thresh < occupied_thresh <= 1 (got free_thresh " + Num(th.free) +
                    ", occupied_thresh " + Num(th.occupied) + ")");
  }
}

void CheckGridSize(long long width, long long height, const std::string& where) {
  if (width < 1 || height < 1) Fail(where, "width and height must be >= 1");
  if (width * height > kMaxGridCells) {
    Fail(where, "map too large (" + std::to_string(width * height) + " cells, at most " +
                    std::to_string(kMaxGridCells) + ")");
  }
}

std::string Dirname(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string() : file.substr(0, slash + 1);
}

std::string Trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// --- The map_server YAML: a flat mapping of scalars and flow lists, one key per line. ---

struct YamlValue {
  std::string text;  // scalar text, or the inside of [ ... ]
  bool is_list = false;
  int line = 0;
};

std::map<std::string, YamlValue> ParseFlatYaml(const std::string& text, const std::string& file) {
  std::map<std::string, YamlValue> out;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string where = file + ": line " + std::to_string(line);
    // A '#' starts a comment unless it is inside quotes.
    std::string s;
    char quote = 0;
    for (char c : raw) {
      if (quote == 0 && c == '#') break;
      if (c == '"' || c == '\'') quote = (quote == c) ? 0 : (quote == 0 ? c : quote);
      s += c;
    }
    if (!raw.empty() && (raw[0] == ' ' || raw[0] == '\t') && !Trim(s).empty()) {
      Fail(where, "nested YAML is not a map_server map file (expected 'key: value')");
    }
    s = Trim(s);
    if (s.empty() || s == "---") continue;
    const std::size_t colon = s.find(':');
    if (colon == std::string::npos || colon == 0) Fail(where, "expected 'key: value'");
    const std::string key = Trim(s.substr(0, colon));
    std::string value = Trim(s.substr(colon + 1));
    YamlValue v;
    v.line = line;
    if (!value.empty() && value.front() == '[') {
      if (value.back() != ']') Fail(where, key + ": unterminated list");
      v.is_list = true;
      value = value.substr(1, value.size() - 2);
    } else if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
               value.back() == value.front()) {
      value = value.substr(1, value.size() - 2);
    }
    v.text = value;
    if (!out.emplace(key, v).second) Fail(where, key + ": duplicate key");
  }
  return out;
}

double YamlNumber(const std::string& text, const std::string& where, const std::string& key) {
  const std::string t = Trim(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v) ||
      std::abs(v) > kMaxMagnitude) {
    Fail(where, key + ": not a number ('" + t + "')");
  }
  return v;
}

// --- PGM (netpbm): P5 binary or P2 ASCII, grey, maxval 1..65535. ---

struct PgmImage {
  long long width = 0;
  long long height = 0;
  long long maxval = 0;
  std::vector<int> pixels;  // row-major, row 0 at the top
};

class PgmParser {
 public:
  PgmParser(const std::string& data, std::string file) : d_(data), file_(std::move(file)) {}

  PgmImage Parse() {
    if (d_.size() < 2 || d_[0] != 'P' || (d_[1] != '5' && d_[1] != '2')) {
      Fail(file_ + ": byte 0", "not a PGM image (expected magic P5 or P2)");
    }
    const bool binary = d_[1] == '5';
    pos_ = 2;
    PgmImage img;
    img.width = HeaderInt("width");
    img.height = HeaderInt("height");
    img.maxval = HeaderInt("maxval");
    CheckGridSize(img.width, img.height, file_);
    if (img.maxval < 1 || img.maxval > 65535) {
      Fail(file_, "maxval must be in [1, 65535] (got " + std::to_string(img.maxval) + ")");
    }
    const std::size_t n = static_cast<std::size_t>(img.width * img.height);
    // The raster is allocated only for what the file can hold: a 20-byte header claiming 5e7
    // pixels must fail as truncated, not first allocate and zero 200 MB (found by fuzzing).
    if (binary) {
      // Exactly one whitespace byte separates the header from the raster.
      if (pos_ >= d_.size() || !IsSpace(d_[pos_])) At(pos_, "expected whitespace after maxval");
      ++pos_;
      const std::size_t bpp = img.maxval > 255 ? 2 : 1;
      if (d_.size() - pos_ < n * bpp) {
        At(d_.size(), "image data truncated (expected " + std::to_string(n * bpp) +
                          " bytes of raster, got " + std::to_string(d_.size() - pos_) + ")");
      }
      img.pixels.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto b0 = static_cast<unsigned char>(d_[pos_ + i * bpp]);
        img.pixels[i] =
            bpp == 1 ? b0 : (b0 << 8) | static_cast<unsigned char>(d_[pos_ + i * bpp + 1]);
        if (img.pixels[i] > img.maxval) {
          At(pos_ + i * bpp, "pixel value " + std::to_string(img.pixels[i]) + " > maxval");
        }
      }
    } else {
      // ASCII: every pixel but the last takes at least two bytes (a digit and a separator).
      img.pixels.reserve(std::min(n, (d_.size() - pos_) / 2 + 1));
      for (std::size_t i = 0; i < n; ++i) {
        SkipSpaceAndComments();
        if (pos_ >= d_.size()) {
          At(pos_, "image data truncated (expected " + std::to_string(n) + " pixels, got " +
                       std::to_string(i) + ")");
        }
        const std::size_t start = pos_;
        const long long v = ReadInt("pixel");
        if (v > img.maxval) At(start, "pixel value " + std::to_string(v) + " > maxval");
        img.pixels.push_back(static_cast<int>(v));
      }
    }
    return img;
  }

 private:
  static bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  [[noreturn]] void At(std::size_t byte, const std::string& rule) const {
    Fail(file_ + ": byte " + std::to_string(byte), rule);
  }

  void SkipSpaceAndComments() {
    while (pos_ < d_.size()) {
      if (IsSpace(d_[pos_])) {
        ++pos_;
      } else if (d_[pos_] == '#') {
        while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  long long ReadInt(const char* what) {
    const std::size_t start = pos_;
    long long v = 0;
    while (pos_ < d_.size() && d_[pos_] >= '0' && d_[pos_] <= '9') {
      v = v * 10 + (d_[pos_] - '0');
      if (v > 1'000'000'000) At(start, std::string(what) + " too large");
      ++pos_;
    }
    if (pos_ == start) At(start, std::string("expected a number (") + what + ")");
    if (pos_ < d_.size() && !IsSpace(d_[pos_]) && d_[pos_] != '#') {
      At(pos_, std::string("unexpected character in ") + what);
    }
    return v;
  }

  long long HeaderInt(const char* what) {
    SkipSpaceAndComments();
    if (pos_ >= d_.size()) At(pos_, std::string("header truncated (missing ") + what + ")");
    return ReadInt(what);
  }

  const std::string& d_;
  std::string file_;
  std::size_t pos_ = 0;
};

}  // namespace

long long ForbiddenCellCount(const ForbiddenGrid& grid) {
  long long n = 0;
  for (std::uint8_t f : grid.forbidden) n += f != 0;
  return n;
}

ForbiddenGrid LoadOccupancyMapYaml(const std::string& yaml_file) {
  std::string text;
  if (!ReadTextFile(yaml_file, &text)) Fail(yaml_file, "cannot read the file");
  const std::map<std::string, YamlValue> kv = ParseFlatYaml(text, yaml_file);
  auto where = [&](const YamlValue& v) { return yaml_file + ": line " + std::to_string(v.line); };
  for (const auto& [key, v] : kv) {
    static const char* const kKnown[] = {"image",           "resolution",  "origin", "negate",
                                         "occupied_thresh", "free_thresh", "mode"};
    bool known = false;
    for (const char* k : kKnown) known = known || key == k;
    if (!known) Fail(where(v), key + ": unknown key of a map_server map file");
  }
  for (const char* required : {"image", "resolution", "origin"}) {
    if (!kv.count(required))
      Fail(yaml_file, std::string("missing required key '") + required + "'");
  }
  ForbiddenGrid grid;
  grid.source = yaml_file;
  const YamlValue& res = kv.at("resolution");
  grid.resolution = YamlNumber(res.text, where(res), "resolution");
  if (!(grid.resolution > 0.0)) Fail(where(res), "resolution: must be > 0");

  const YamlValue& origin = kv.at("origin");
  std::vector<double> o;
  if (origin.is_list) {
    std::istringstream items(origin.text);
    std::string item;
    while (std::getline(items, item, ',')) o.push_back(YamlNumber(item, where(origin), "origin"));
  }
  if (o.size() != 3) Fail(where(origin), "origin: must be a list [x, y, yaw]");
  if (std::abs(o[2]) > 1e-9) {
    Fail(where(origin),
         "origin: yaw must be 0 (got " + Num(o[2]) + "); rotated maps are not supported");
  }
  grid.origin_x = o[0];
  grid.origin_y = o[1];

  Thresholds th;
  if (kv.count("occupied_thresh")) {
    th.occupied = YamlNumber(kv.at("occupied_thresh").text, where(kv.at("occupied_thresh")),
                             "occupied_thresh");
  }
  if (kv.count("free_thresh")) {
    th.free = YamlNumber(kv.at("free_thresh").text, where(kv.at("free_thresh")), "free_thresh");
  }
  CheckThresholds(th, yaml_file);
  bool negate = false;
  if (kv.count("negate")) {
    const std::string n = Trim(kv.at("negate").text);
    if (n == "1" || n == "true") {
      negate = true;
    } else if (n != "0" && n != "false") {
      Fail(where(kv.at("negate")), "negate: must be 0 or 1 (got '" + n + "')");
    }
  }
  if (kv.count("mode")) {
    const std::string m = Trim(kv.at("mode").text);
    if (m != "trinary" && m != "scale") {
      Fail(where(kv.at("mode")), "mode: must be trinary or scale (got '" + m + "')");
    }
  }

  const YamlValue& image_key = kv.at("image");
  if (image_key.text.find('\0') != std::string::npos) {
    Fail(where(image_key), "image: must be a file name without NUL bytes");
  }
  const std::string image = (!image_key.text.empty() && image_key.text[0] == '/')
                                ? image_key.text
                                : Dirname(yaml_file) + image_key.text;
  const std::size_t dot = image.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : image.substr(dot);
  if (ext != ".pgm" && ext != ".PGM") {
    Fail(where(image_key),
         "image: only PGM images (P5, P2) are supported (got '" + image_key.text + "')");
  }
  std::string data;
  if (!ReadTextFile(image, &data)) Fail(where(image_key), "image: cannot read '" + image + "'");
  const PgmImage img = PgmParser(data, image).Parse();

  grid.width = static_cast<int>(img.width);
  grid.height = static_cast<int>(img.height);
  grid.forbidden.assign(img.pixels.size(), 0);
  const double maxval = static_cast<double>(img.maxval);
  for (long long row = 0; row < img.height; ++row) {
    const long long iy = img.height - 1 - row;  // row 0 is the top
    for (long long ix = 0; ix < img.width; ++ix) {
      const double v = img.pixels[static_cast<std::size_t>(row * img.width + ix)];
      const double p = negate ? v / maxval : (maxval - v) / maxval;
      grid.forbidden[static_cast<std::size_t>(iy * img.width + ix)] = p >= th.free ? 1 : 0;
    }
  }
  return grid;
}

ForbiddenGrid ReadInlineGrid(const nlohmann::json& j, const std::string& path) {
  const Object o(
      j, path,
      {"resolution", "origin", "width", "height", "data", "occupied_thresh", "free_thresh"});
  ForbiddenGrid grid;
  grid.source = "inline";
  (void)o.Required("resolution");
  grid.resolution = o.Positive("resolution", 0.0);
  const std::vector<double> origin = AsNumbers(o.Required("origin"), o.PathOf("origin"), 3);
  if (std::abs(origin[2]) > 1e-9) {
    Fail(Index(o.PathOf("origin"), 2), "yaw must be 0 (got " + Num(origin[2]) + ")");
  }
  grid.origin_x = origin[0];
  grid.origin_y = origin[1];
  const std::int64_t width = AsInteger(o.Required("width"), o.PathOf("width"));
  const std::int64_t height = AsInteger(o.Required("height"), o.PathOf("height"));
  CheckGridSize(width, height, path);
  Thresholds th;
  th.occupied = o.Number("occupied_thresh", th.occupied);
  th.free = o.Number("free_thresh", th.free);
  CheckThresholds(th, path);
  const std::size_t n = static_cast<std::size_t>(width * height);
  const nlohmann::json& data = AsArray(o.Required("data"), o.PathOf("data"), n, n);
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.forbidden.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t v = AsInteger(data[i], Index(o.PathOf("data"), i));
    if (v < -1 || v > 100) {
      Fail(Index(o.PathOf("data"), i),
           "must be -1 (unknown) or in [0, 100] (got " + std::to_string(v) + ")");
    }
    // Row-major from the bottom row: element i is cell (i mod width, i div width).
    grid.forbidden[i] = (v < 0 || static_cast<double>(v) / 100.0 >= th.free) ? 1 : 0;
  }
  return grid;
}

}  // namespace owb::io
