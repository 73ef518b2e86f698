#include "ddp/node_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/collision_model.hpp"
#include "forbidden/forbidden_map.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb {

struct NodeCheckData::Impl {
  explicit Impl(const CollisionModel& model) : collision(model) {}
  CollisionData collision;
};

NodeCheckData::NodeCheckData() = default;
NodeCheckData::~NodeCheckData() = default;
NodeCheckData::NodeCheckData(NodeCheckData&&) noexcept = default;
NodeCheckData& NodeCheckData::operator=(NodeCheckData&&) noexcept = default;

std::int64_t NodeCheckData::narrow_phase_calls() const {
  return impl ? impl->collision.counters.narrow_phase_calls : 0;
}

void NodeCheckData::ResetCounters() {
  if (impl) impl->collision.counters = CollisionCounters{};
}

struct NodeChecks::Impl {
  Impl(const Problem& p)
      : collision(p.robot, p.environment, p.planner),
        forbidden(p.environment.forbidden),
        envelope(p.robot.envelope),
        footprint(p.planner.footprint),
        motion(p.planner.base_motion),
        forbidden_on(p.planner.constraints.forbidden_areas),
        environment_on(p.planner.constraints.environment_collision) {}
  CollisionModel collision;
  ForbiddenMap forbidden;
  Envelope envelope;
  Footprint footprint;
  BaseMotion motion;
  bool forbidden_on;
  bool environment_on;
};

NodeChecks::NodeChecks(const Problem& problem) : impl_(std::make_unique<Impl>(problem)) {
  shadow_active_ = impl_->collision.ShadowActive();
}

NodeChecks::~NodeChecks() = default;

NodeCheckData NodeChecks::MakeData() const {
  NodeCheckData d;
  d.impl = std::make_unique<NodeCheckData::Impl>(impl_->collision);
  return d;
}

PoseVerdict NodeChecks::CheckPoseStatic(double x, double y, double h, NodeCheckData& data) const {
  PoseVerdict v;
  if (impl_->forbidden_on && !impl_->forbidden.empty()) {
    v.forbidden = impl_->forbidden.PoseForbidden(impl_->footprint, impl_->envelope, x, y, h);
    if (v.forbidden) return v;  // its nodes are counted under forbidden_area
  }
  if (impl_->environment_on) {
    v.environment_hit =
        !impl_->collision.RoverEnvironmentFree(BasePose(x, y, h), &data.impl->collision);
  }
  return v;
}

bool NodeChecks::PoseShadowHit(double x, double y, double h, NodeCheckData& data) const {
  return shadow_active_ &&
         !impl_->collision.RoverShadowFree(BasePose(x, y, h), &data.impl->collision);
}

bool NodeChecks::SelfCollides(const std::array<Eigen::Vector3d, 6>& p_B,
                              NodeCheckData& data) const {
  return !impl_->collision.SelfCollisionFree(p_B, &data.impl->collision);
}

bool NodeChecks::ArmEnvironmentCollides(const std::array<Eigen::Vector3d, 6>& p_W,
                                        NodeCheckData& data) const {
  return !impl_->collision.ArmEnvironmentFree(p_W, &data.impl->collision);
}

bool NodeChecks::ArmShadows(const std::array<Eigen::Vector3d, 6>& p_W, NodeCheckData& data) const {
  return !impl_->collision.ArmShadowFree(p_W, &data.impl->collision);
}

double NodeChecks::PathCheckLength(double x, double y) const {
  if (impl_->forbidden.empty()) return std::numeric_limits<double>::infinity();
  // Every point of a path (segment or arc) is within its length of its end; a rectangle
  // footprint adds the envelope's reach and the sweep's inflation. Generous on purpose (the
  // factor 1.5, the millimetre): this only decides whether the exact test runs.
  double reach = 1e-3;
  if (impl_->footprint == Footprint::kRectangle) {
    const Envelope& e = impl_->envelope;
    const double ex = std::max(std::abs(e.x_min), std::abs(e.x_max));
    const double ey = std::max(std::abs(e.y_min), std::abs(e.y_max));
    reach += std::hypot(ex, ey) + 4.0 * kSweepInflation;
  }
  return (impl_->forbidden.ClearRadius(x, y) - reach) / 1.5;
}

bool NodeChecks::PathForbidden(double x0, double y0, double h0, double x1, double y1,
                               double h1) const {
  if (impl_->forbidden.empty()) return false;
  BasePath path;
  path.from = {x0, y0, h0};
  path.to = {x1, y1, h1};
  path.motion = impl_->motion;
  return impl_->forbidden.PathForbidden(path, impl_->footprint, impl_->envelope);
}

}  // namespace owb
