// The FCL side of the collision model: convex-hull meshes of the obstacles. Internal to
// engine/src/collision/ (the only code that includes FCL, linked PRIVATE to owb_engine).
#pragma once

#include <fcl/geometry/shape/convex.h>

#include <memory>
#include <vector>

#include "collision/collision_model.hpp"

namespace owb {

struct CollisionModelImpl {
  /// One convex hull per mesh obstacle, vertices in W, no faces: FCL's support function then
  /// scans every vertex, which is exactly the hull of the point set (no hull to compute).
  std::vector<std::shared_ptr<const fcl::Convexd>> meshes;
};

}  // namespace owb
