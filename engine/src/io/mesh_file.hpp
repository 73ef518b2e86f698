// Mesh obstacles from files (files.md `mesh` with `file`): the vertices of an STL file (binary
// or ASCII), in the mesh's own frame; the obstacle is their convex hull.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace owb::io {

/// The distinct vertices of the STL file `file`. Throws InputError "<json_path>: <file>: ..."
/// (with the byte or line where the file is malformed).
std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& file,
                                              const std::string& json_path);

}  // namespace owb::io
