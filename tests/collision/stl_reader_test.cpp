// STL reader (io/stl_reader.hpp): binary and ASCII files, the iiwa meshes, and every error with
// its place (byte offset / line).
#include "io/stl_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace owb {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "owb_stl_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void PutU32(std::string* s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s->push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
void PutF(std::string* s, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  PutU32(s, u);
}

/// A binary tetrahedron (4 facets) with header text `header`.
std::string BinaryTetra(const std::string& header, std::uint32_t announced = 4) {
  std::string s(80, ' ');
  std::memcpy(s.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  PutU32(&s, announced);
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& tri : f) {
    for (int k = 0; k < 3; ++k) PutF(&s, 0.0f);
    for (const int i : tri) {
      for (int k = 0; k < 3; ++k) PutF(&s, v[i][k]);
    }
    s.push_back('\0');
    s.push_back('\0');
  }
  return s;
}

const char* kAsciiTetra = R"(solid tetra
  facet normal 0 0 -1
    outer loop
      vertex 0 0 0
      vertex 0 1 0
      vertex 1 0 0
    endloop
  endfacet
  facet normal 0 -1 0
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 0 1
    endloop
  endfacet
endsolid tetra
)";

TEST(StlReader, BinaryTetrahedron) {
  const std::string path = TempPath("tetra.stl");
  Write(path, BinaryTetra("binary"));
  StlMesh m;
  std::string err;
  ASSERT_TRUE(ReadStl(path, &m, &err)) << err;
  EXPECT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.vertices[m.triangles[3][2]], Eigen::Vector3d(0, 0, 1));
}

TEST(StlReader, BinaryWhoseHeaderStartsWithSolid) {
  const std::string path = TempPath("solid_binary.stl");
  Write(path, BinaryTetra("solid but binary"));
  StlMesh m;
  std::string err;
  ASSERT_TRUE(ReadStl(path, &m, &err)) << err;
  EXPECT_EQ(m.triangles.size(), 4u);
}

TEST(StlReader, Ascii) {
  const std::string path = TempPath("ascii.stl");
  Write(path, kAsciiTetra);
  StlMesh m;
  std::string err;
  ASSERT_TRUE(ReadStl(path, &m, &err)) << err;
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(StlReader, IiwaCollisionMeshes) {
  for (int i = 0; i <= 7; ++i) {
    StlMesh m;
    std::string err;
    const std::string path =
        OWB_SOURCE_DIR "/engine/data/iiwa14/collision/link_" + std::to_string(i) + ".stl";
    ASSERT_TRUE(ReadStl(path, &m, &err)) << err;
    EXPECT_GT(m.vertices.size(), 50u) << path;
    EXPECT_GT(m.triangles.size(), 50u) << path;
  }
}

std::string ErrorOf(const std::string& name, const std::string& bytes) {
  const std::string path = TempPath(name);
  Write(path, bytes);
  StlMesh m;
  std::string err;
  EXPECT_FALSE(ReadStl(path, &m, &err)) << name;
  EXPECT_NE(err.find(path), std::string::npos) << err;
  return err;
}

TEST(StlReader, BrokenFiles) {
  std::string err = ErrorOf("truncated.stl", BinaryTetra("x").substr(0, 84 + 50 * 2 + 17));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  EXPECT_NE(err.find("byte offset 184"), std::string::npos) << err;

  err = ErrorOf("count.stl", BinaryTetra("x", 3));
  EXPECT_NE(err.find("bad facet count"), std::string::npos) << err;

  std::string nan = BinaryTetra("x");
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 84 + 50 + 12 + 4, &q, 4);  // facet 1, vertex 0, y
  err = ErrorOf("nan.stl", nan);
  EXPECT_NE(err.find("non-finite"), std::string::npos) << err;
  EXPECT_NE(err.find("byte offset 150"), std::string::npos) << err;

  err = ErrorOf("empty_binary.stl", BinaryTetra("x", 0).substr(0, 84));
  EXPECT_NE(err.find("empty mesh"), std::string::npos) << err;

  err = ErrorOf("short.stl", std::string(40, 'x'));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;

  std::string bad = kAsciiTetra;
  bad.replace(bad.find("vertex 0 1 0"), 12, "vertex 0 nan 0");
  err = ErrorOf("ascii_nan.stl", bad);
  EXPECT_NE(err.find(":5:"), std::string::npos) << err;

  bad = kAsciiTetra;
  bad.replace(bad.find("vertex 1 0 0"), 12, "vertex 1 0");
  err = ErrorOf("ascii_short.stl", bad);
  EXPECT_NE(err.find(":6:"), std::string::npos) << err;

  err = ErrorOf("ascii_trunc.stl",
                std::string(kAsciiTetra).substr(0, std::string(kAsciiTetra).find("    endloop")));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;

  err = ErrorOf("ascii_empty.stl", "solid nothing\nendsolid nothing\n");
  EXPECT_NE(err.find("empty mesh"), std::string::npos) << err;

  StlMesh m;
  EXPECT_FALSE(ReadStl(TempPath("does_not_exist.stl"), &m, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos);
  // A directory: an error, not the stream's exception.
  std::filesystem::create_directories(TempPath("a_directory.stl"));
  EXPECT_FALSE(ReadStl(TempPath("a_directory.stl"), &m, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
}

}  // namespace
}  // namespace owb
