// robot.md "Simplified collision bodies of the arm": over ≥ 1000 random arm configurations,
// every vertex of every iiwa_stack collision mesh (link_0..7, placed by the URDF link frames
// of the independent chain in tests/kernels/urdf_chain.hpp) lies inside the UNION of the arm's
// simplified bodies spanned between the skeleton points of kern::ForwardSkeleton. Reports the
// worst margin per link (negative = inside by that much).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

#include "collision/collision_model.hpp"
#include "io/stl_reader.hpp"
#include "kernels/arm_kinematics.hpp"
#include "kernels/distance.hpp"
#include "kernels/urdf_chain.hpp"
#include "robot/robot_model.hpp"

namespace owb {
namespace {

TEST(MeshContainment, EveryLinkVertexInsideTheUnionOfArmBodies) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const test::UrdfChain chain =
      test::LoadUrdfChain(OWB_SOURCE_DIR "/engine/data/iiwa14/iiwa14.xacro");
  std::array<StlMesh, 8> meshes;
  for (int i = 0; i < 8; ++i) {
    std::string err;
    ASSERT_TRUE(
        ReadStl(OWB_SOURCE_DIR "/engine/data/iiwa14/collision/link_" + std::to_string(i) + ".stl",
                &meshes[i], &err))
        << err;
  }
  std::vector<const Body*> arm;
  for (const Body& b : robot.bodies) {
    if (b.attachment == Attachment::kArm) arm.push_back(&b);
  }
  ASSERT_EQ(arm.size(), 7u);
  const kern::SrsArm geometry = robot.Arm();
  std::mt19937_64 gen(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<double, 8> worst{};
  worst.fill(-1e9);
  std::array<int, 8> worst_config{};
  constexpr int kConfigs = 1000;
  for (int it = 0; it < kConfigs; ++it) {
    kern::ArmQ q;
    for (int j = 0; j < kern::kArmDof; ++j) {
      q[j] = robot.joints[j].q_min + u(gen) * (robot.joints[j].q_max - robot.joints[j].q_min);
    }
    kern::ArmSkeleton s;
    kern::ForwardSkeleton(geometry, q, &s);
    ArmPoints p;
    SkeletonPoints(s, robot.tool_length, Eigen::Isometry3d::Identity(), &p);  // in M = link_0
    std::array<Eigen::Isometry3d, 8> links;
    Eigen::Isometry3d ee;
    chain.Frames(q, &links, &ee);
    // The URDF flange must be our F (the chains agree), else the test would be meaningless.
    ASSERT_LT((ee.translation() - p[static_cast<int>(ArmPoint::kFlange)]).norm(), 1e-9);
    for (int i = 0; i < 8; ++i) {
      for (const Eigen::Vector3d& v : meshes[i].vertices) {
        const Eigen::Vector3d x = links[i] * v;
        double inside = 1e9;  // signed distance to the union = min over bodies
        for (const Body* b : arm) {
          const Eigen::Vector3d& a = p[static_cast<int>(b->from)];
          const Eigen::Vector3d& c =
              b->shape == ShapeKind::kSphere ? a : p[static_cast<int>(b->to)];
          inside = std::min(inside, kern::PointSegmentDistance(x, a, c, nullptr) - b->radius);
        }
        if (inside > worst[i]) {
          worst[i] = inside;
          worst_config[i] = it;
        }
      }
    }
  }
  double overall = -1e9;
  for (int i = 0; i < 8; ++i) {
    std::printf("link_%d: worst vertex margin %+.4f m (config %d; negative = inside)\n", i,
                worst[i], worst_config[i]);
    overall = std::max(overall, worst[i]);
    EXPECT_LE(worst[i], 0.0) << "link_" << i << " sticks out of the union by " << worst[i]
                             << " m (config " << worst_config[i] << ")";
  }
  std::printf("worst over all links: %+.4f m\n", overall);
}

}  // namespace
}  // namespace owb
