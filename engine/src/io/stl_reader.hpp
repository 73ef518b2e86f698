// STL reader (binary and ASCII) for mesh obstacles (files.md: `mesh` from an STL `file`) and
// the robot's collision meshes in tests. Units as in the file (metres for the scenarios).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace owb {

struct StlMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< unique vertices (bit-identical ones merged)
  std::vector<std::array<int, 3>> triangles;  ///< indices into vertices, file order
};

/// Reads a binary or ASCII STL file. Binary: 80-byte header, uint32 count, 50 bytes per facet;
/// ASCII: "solid ... facet normal ... outer loop vertex x y z ×3 endloop endfacet ... endsolid".
/// A file starting with "solid" is read as ASCII unless its size matches the binary layout.
/// Returns false with *error naming the file and the place (binary: byte offset; ASCII: line)
/// on: a missing/unreadable file, a truncated file, a facet count that disagrees with the file
/// size, a non-finite coordinate, a malformed ASCII statement, or a mesh with no facet.
/// *out is cleared first; on failure its content is unspecified.
bool ReadStl(const std::string& path, StlMesh* out, std::string* error);

}  // namespace owb
