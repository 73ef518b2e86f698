// Every input the fuzzers found (tests/data/fuzz_regressions/<target>/), replayed through the
// same entry point as its fuzz target (tests/fuzz/), with the behaviour of the fix asserted.
//
// fuzz_occupancy_map: a PGM header claiming 5e7 pixels over a few bytes of raster made the
// reader allocate and zero the whole raster (200 MB, 12 s under ASan) before it found the file
// truncated; now it fails as truncated without allocating for pixels the file cannot hold.
//
// fuzz_occupancy_map_yaml: an image name of NUL bytes and "map.pgm" is cut at the first NUL when
// the file is opened, which names the YAML's folder: reading a directory threw std::ios_failure
// out of the reader (a crash in the fuzzer, an internal error through the C API) instead of the
// reader's InputError. The same held for any directory named as an image, a mesh or a scenario.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/json_input.hpp"
#include "io/occupancy_map.hpp"
#include "io/scenario_reader.hpp"
#include "io/stl_reader.hpp"

namespace owb {
namespace {

const std::filesystem::path kRegressions =
    std::filesystem::path(OWB_SOURCE_DIR) / "tests/data/fuzz_regressions";

long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST(FuzzRegressions, OccupancyMapHugeHeaderFailsTruncatedWithoutAllocating) {
  const std::filesystem::path dir = kRegressions / "fuzz_occupancy_map";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    // The fuzz target's fixed YAML, pointing at the regression image.
    const std::string yaml = testing::TempDir() + "owb_fuzz_regression.yaml";
    std::ofstream(yaml) << "image: " << entry.path().string()
                        << "\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n";
    const long before_kb = PeakRssKb();
    try {
      (void)io::LoadOccupancyMapYaml(yaml);
      ADD_FAILURE() << "accepted";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("image data truncated"), std::string::npos) << e.what();
    }
    // The claimed raster is 5e7 pixels (200 MB as int): well below that means no allocation.
    EXPECT_LT(PeakRssKb() - before_kb, 32 * 1024)
        << "peak RSS grew by " << PeakRssKb() - before_kb << " kB";
    ++cases;
  }
  EXPECT_EQ(cases, 2);
}

// A fresh directory under the test's temporary folder.
std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FuzzRegressions, OccupancyMapImageNameWithNulIsAnInputError) {
  const std::filesystem::path dir = FreshDir("owb_fuzz_nul");
  const std::filesystem::path yaml = dir / "map.yaml";
  std::filesystem::copy_file(kRegressions / "fuzz_occupancy_map_yaml/image_name_with_nul.yaml",
                             yaml);
  try {
    (void)io::LoadOccupancyMapYaml(yaml.string());
    ADD_FAILURE() << "accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("image: cannot read"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegressions, DirectoriesAreRefusedByEveryReader) {
  const std::filesystem::path dir = FreshDir("owb_fuzz_dirs");
  std::filesystem::create_directories(dir / "image.pgm");
  std::filesystem::create_directories(dir / "rock.stl");
  std::ofstream(dir / "map.yaml") << "image: image.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  EXPECT_THROW((void)io::LoadOccupancyMapYaml((dir / "map.yaml").string()), io::InputError);
  EXPECT_THROW((void)io::LoadOccupancyMapYaml(dir.string()), io::InputError);

  StlMesh mesh;
  std::string error;
  EXPECT_FALSE(ReadStl((dir / "rock.stl").string(), &mesh, &error));
  EXPECT_NE(error.find("rock.stl"), std::string::npos) << error;

  const std::string scenario = R"({"format": "optiwb-scenario/1", "name": "dir",
    "task": {"waypoints": [
      {"t": 0, "p": [1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0], "q3": 0},
      {"t": 1, "p": [1.1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0], "q3": 0}]},
    "environment": {"obstacles": [{"id": "rock", "shape": "mesh", "file": "rock.stl"}]}})";
  Problem p;
  error.clear();
  EXPECT_FALSE(ReadScenarioString(scenario, dir.string(), &p, &error));
  EXPECT_NE(error.find("rock.stl"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(ReadScenarioFile(dir.string(), &p, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace owb
