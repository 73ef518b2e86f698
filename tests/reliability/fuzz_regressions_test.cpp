// Every input the fuzzers found (tests/data/fuzz_regressions/<target>/), replayed through the
// same entry point as its fuzz target (tests/fuzz/), with the behaviour of the fix asserted.
//
// fuzz_occupancy_map: a PGM header claiming 5e7 pixels over a few bytes of raster made the
// reader allocate and zero the whole raster (200 MB, 12 s under ASan) before it found the file
// truncated; now it fails as truncated without allocating for pixels the file cannot hold.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/json_input.hpp"
#include "io/occupancy_map.hpp"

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

}  // namespace
}  // namespace owb
