// libFuzzer target: the occupancy-map reader (io/occupancy_map.hpp), both of its parsers.
// An input starting with 'P' is a PGM image (P5/P2 magic), read through a fixed map_server YAML;
// any other input is the YAML file, beside a fixed valid 4x3 P2 image named map.pgm. The reader
// must throw only InputError (with a message) and, on success, return a grid whose cell array
// matches width x height.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "io/json_input.hpp"
#include "io/occupancy_map.hpp"

namespace {

constexpr char kYaml[] = "image: image.pgm\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n";
constexpr char kPgm[] = "P2\n4 3\n255\n0 255 128 200\n255 255 0 0\n10 20 30 40\n";

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  owb::fuzz::WriteScratch("map.pgm", kPgm, sizeof kPgm - 1);
  owb::fuzz::WriteScratch("fixed.yaml", kYaml, sizeof kYaml - 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string yaml;
  if (size > 0 && data[0] == 'P') {
    owb::fuzz::WriteScratch("image.pgm", data, size);
    yaml = owb::fuzz::ScratchDir() + "/fixed.yaml";
  } else {
    yaml = owb::fuzz::WriteScratch("map.yaml", data, size);
  }
  try {
    const owb::ForbiddenGrid grid = owb::io::LoadOccupancyMapYaml(yaml);
    if (grid.width <= 0 || grid.height <= 0 ||
        grid.forbidden.size() !=
            static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height)) {
      std::fprintf(stderr, "LoadOccupancyMapYaml returned %d x %d with %zu cells\n", grid.width,
                   grid.height, grid.forbidden.size());
      std::abort();
    }
  } catch (const owb::io::InputError& e) {
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "LoadOccupancyMapYaml threw an InputError without a message\n");
      std::abort();
    }
  }
  return 0;
}
