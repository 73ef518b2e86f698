// STL reader (files.md: mesh obstacles from an STL `file`). Binary: 80-byte header, uint32
// little-endian facet count, then per facet 12 float32 (normal, 3 vertices) + uint16 attribute.
// ASCII: solid / facet normal / outer loop / vertex ×3 / endloop / endfacet / endsolid.
#include "io/stl_reader.hpp"

#include "io/json_input.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <tuple>

namespace owb {
namespace {

constexpr std::size_t kHeader = 80;
constexpr std::size_t kFacet = 50;

using Key = std::tuple<double, double, double>;

int VertexIndex(const Eigen::Vector3d& v, std::map<Key, int>* index, StlMesh* out) {
  const Key k{v.x(), v.y(), v.z()};
  const auto [it, inserted] = index->emplace(k, static_cast<int>(out->vertices.size()));
  if (inserted) out->vertices.push_back(v);
  return it->second;
}

float ReadFloat(const unsigned char* p) {
  std::uint32_t u = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                    (static_cast<std::uint32_t>(p[2]) << 16) |
                    (static_cast<std::uint32_t>(p[3]) << 24);
  float f = 0.0f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

bool Fail(std::string* error, const std::string& msg) {
  if (error != nullptr) *error = msg;
  return false;
}

bool ReadBinary(const std::string& path, const std::string& bytes, StlMesh* out,
                std::string* error) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < kHeader + 4) {
    return Fail(error, path + ": truncated binary STL: " + std::to_string(bytes.size()) +
                           " bytes, the header and facet count need 84 (byte offset " +
                           std::to_string(bytes.size()) + ")");
  }
  const std::uint32_t count =
      static_cast<std::uint32_t>(data[80]) | (static_cast<std::uint32_t>(data[81]) << 8) |
      (static_cast<std::uint32_t>(data[82]) << 16) | (static_cast<std::uint32_t>(data[83]) << 24);
  const std::size_t expected = kHeader + 4 + kFacet * static_cast<std::size_t>(count);
  if (bytes.size() < expected) {
    const std::size_t complete = (bytes.size() - kHeader - 4) / kFacet;
    return Fail(error, path + ": truncated binary STL: the header announces " +
                           std::to_string(count) + " facets (" + std::to_string(expected) +
                           " bytes) but the file has " + std::to_string(bytes.size()) +
                           " bytes; facet " + std::to_string(complete) + " is cut at byte offset " +
                           std::to_string(kHeader + 4 + kFacet * complete));
  }
  if (bytes.size() > expected) {
    return Fail(error, path + ": bad facet count in binary STL: the header announces " +
                           std::to_string(count) + " facets (" + std::to_string(expected) +
                           " bytes) but the file has " + std::to_string(bytes.size()) +
                           " bytes (extra data from byte offset " + std::to_string(expected) + ")");
  }
  if (count == 0) return Fail(error, path + ": empty mesh: the binary STL has no facet");
  std::map<Key, int> index;
  out->triangles.reserve(count);
  for (std::uint32_t f = 0; f < count; ++f) {
    const std::size_t base = kHeader + 4 + kFacet * f;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) {
        const std::size_t off =
            base + 12 + 12 * static_cast<std::size_t>(k) + 4 * static_cast<std::size_t>(c);
        const float x = ReadFloat(data + off);
        if (!std::isfinite(x)) {
          return Fail(error, path + ": non-finite coordinate in facet " + std::to_string(f) +
                                 " at byte offset " + std::to_string(off));
        }
        v[c] = static_cast<double>(x);
      }
      tri[k] = VertexIndex(v, &index, out);
    }
    out->triangles.push_back(tri);
  }
  return true;
}

bool ReadAscii(const std::string& path, const std::string& text, StlMesh* out, std::string* error) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  int state = 0;  // 0 before solid, 1 in solid, 2 in facet, 3 in loop, 4 after endloop
  int loop_vertices = 0;
  std::array<int, 3> tri{};
  std::map<Key, int> index;
  bool ended = false;
  auto where = [&]() { return path + ":" + std::to_string(line_no) + ": "; };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (ended) return Fail(error, where() + "text after endsolid");
    if (state == 0) {
      if (word != "solid") return Fail(error, where() + "expected 'solid', got '" + word + "'");
      state = 1;
    } else if (state == 1) {
      if (word == "endsolid") {
        ended = true;
      } else if (word == "facet") {
        std::string nw;
        double n[3];
        if (!(ls >> nw) || nw != "normal" || !(ls >> n[0] >> n[1] >> n[2])) {
          return Fail(error, where() + "expected 'facet normal nx ny nz'");
        }
        state = 2;
      } else {
        return Fail(error, where() + "expected 'facet' or 'endsolid', got '" + word + "'");
      }
    } else if (state == 2) {
      std::string lw;
      if (word != "outer" || !(ls >> lw) || lw != "loop") {
        return Fail(error, where() + "expected 'outer loop'");
      }
      state = 3;
      loop_vertices = 0;
    } else if (state == 3) {
      if (word == "vertex") {
        if (loop_vertices == 3) return Fail(error, where() + "more than 3 vertices in a facet");
        std::string tok[3];
        if (!(ls >> tok[0] >> tok[1] >> tok[2])) {
          return Fail(error, where() + "expected 'vertex x y z' with three numbers");
        }
        Eigen::Vector3d v;
        for (int c = 0; c < 3; ++c) {
          char* end = nullptr;
          v[c] = std::strtod(tok[c].c_str(), &end);
          if (end == tok[c].c_str() || *end != '\0') {
            return Fail(error, where() + "bad number '" + tok[c] + "'");
          }
          if (!std::isfinite(v[c])) {
            return Fail(error, where() + "non-finite coordinate '" + tok[c] + "'");
          }
        }
        tri[loop_vertices++] = VertexIndex(v, &index, out);
      } else if (word == "endloop") {
        if (loop_vertices != 3) {
          return Fail(error,
                      where() + "a facet needs 3 vertices, got " + std::to_string(loop_vertices));
        }
        state = 4;
      } else {
        return Fail(error, where() + "expected 'vertex' or 'endloop', got '" + word + "'");
      }
    } else if (state == 4) {
      if (word != "endfacet") return Fail(error, where() + "expected 'endfacet'");
      out->triangles.push_back(tri);
      state = 1;
    }
  }
  if (!ended) {
    return Fail(error, path + ":" + std::to_string(line_no) +
                           ": truncated ASCII STL: end of file before 'endsolid'");
  }
  if (out->triangles.empty()) return Fail(error, path + ": empty mesh: the ASCII STL has no facet");
  return true;
}

}  // namespace

bool ReadStl(const std::string& path, StlMesh* out, std::string* error) {
  out->vertices.clear();
  out->triangles.clear();
  std::string bytes;
  if (!io::ReadTextFile(path, &bytes)) return Fail(error, path + ": cannot open the file");
  if (bytes.empty()) return Fail(error, path + ": empty file");
  // Binary files may start with "solid" too; a size that matches the binary layout decides.
  bool ascii = bytes.compare(0, 5, "solid") == 0;
  if (ascii && bytes.size() >= kHeader + 4) {
    const auto* d = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint32_t count =
        static_cast<std::uint32_t>(d[80]) | (static_cast<std::uint32_t>(d[81]) << 8) |
        (static_cast<std::uint32_t>(d[82]) << 16) | (static_cast<std::uint32_t>(d[83]) << 24);
    if (kHeader + 4 + kFacet * static_cast<std::size_t>(count) == bytes.size()) ascii = false;
  }
  return ascii ? ReadAscii(path, bytes, out, error) : ReadBinary(path, bytes, out, error);
}

}  // namespace owb
