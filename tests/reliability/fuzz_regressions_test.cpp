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
//
// fuzz_capi_json: a waypoint at x = 999669000 m (inside the reader's 1e9 magnitude limit) on a
// 0.1 m lattice: EnumerateCandidates converted a cell index of 1e10 to int32 before clamping it
// to the region (undefined behaviour, reported by UBSan; only the fuzz preset's clang build
// detects it, where the input is replayed as a seed). The decided outcome is tested here: no
// candidate for that waypoint, and the plan is infeasible at waypoint 1 with the reason.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ddp/lattice.hpp"
#include "io/json_input.hpp"
#include "io/occupancy_map.hpp"
#include "io/scenario_reader.hpp"
#include "io/stl_reader.hpp"
#include "planner/planner.hpp"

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
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;  // returned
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
    // Refused for the NUL itself (a name cut at the NUL would name another file).
    EXPECT_NE(std::string(e.what()).find("image: must be a file name without NUL bytes"),
              std::string::npos)
        << e.what();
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

TEST(FuzzRegressions, WaypointFarOutsideTheRegionHasNoCandidateAndIsInfeasible) {
  std::ifstream in(kRegressions / "fuzz_capi_json/waypoint_1e9_m_fine_lattice.json",
                   std::ios::binary);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioString(json, "", &p, &error)) << error;
  ASSERT_EQ(p.task.waypoints[1].p.x(), 999669000.0);
  const Lattice lattice = MakeLattice(p);
  std::vector<LatticePose> poses;
  EnumerateCandidates(p, lattice, 1, &poses);
  EXPECT_TRUE(poses.empty());
  EnumerateCandidates(p, lattice, 0, &poses);
  for (const LatticePose& pose : poses) {
    EXPECT_GE(pose.k, lattice.k_min);
    EXPECT_LE(pose.k, lattice.k_max);
    EXPECT_GE(pose.l, lattice.l_min);
    EXPECT_LE(pose.l, lattice.l_max);
  }
  PlanControls controls;
  controls.threads = 1;
  const PlanResult r = Plan(p, controls);
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_FALSE(r.has_ddp);
  EXPECT_LE(r.diagnostics.first_dead_waypoint, 1) << r.message;
  EXPECT_GE(r.diagnostics.first_dead_waypoint, 0) << r.message;
}

}  // namespace
}  // namespace owb
