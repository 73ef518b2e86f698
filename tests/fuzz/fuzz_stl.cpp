// libFuzzer target: the STL reader (io/stl_reader.hpp) on arbitrary bytes, binary or ASCII. It
// must never crash, read out of bounds or allocate from an unchecked facet count; on success
// every triangle indexes a finite vertex, on failure the message is not empty.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "io/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = owb::fuzz::WriteScratch("mesh.stl", data, size);
  owb::StlMesh mesh;
  std::string error;
  if (!owb::ReadStl(path, &mesh, &error)) {
    if (error.empty()) {
      std::fprintf(stderr, "ReadStl refused the input without a message\n");
      std::abort();
    }
    return 0;
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) {
      std::fprintf(stderr, "ReadStl accepted a non-finite vertex\n");
      std::abort();
    }
  }
  for (const auto& t : mesh.triangles) {
    for (int k : t) {
      if (k < 0 || k >= n) {
        std::fprintf(stderr, "ReadStl returned vertex index %d of %d\n", k, n);
        std::abort();
      }
    }
  }
  return 0;
}
