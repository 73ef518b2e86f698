#include "io/mesh_file.hpp"

#include "io/json_input.hpp"
#include "io/stl_reader.hpp"

namespace owb::io {

std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& file,
                                              const std::string& json_path) {
  const std::size_t dot = file.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : file.substr(dot);
  if (ext != ".stl" && ext != ".STL") {
    Fail(json_path, file + ": only STL meshes (binary or ASCII) are supported");
  }
  StlMesh mesh;
  std::string error;
  if (!ReadStl(file, &mesh, &error)) Fail(json_path, error);
  return mesh.vertices;
}

}  // namespace owb::io
