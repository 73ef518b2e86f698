// Signed distances with witness points for the smoothing stage (problem.md §6): every pair of
// CollisionModel::Pairs(), conventions and gradients in collision_model.hpp.
#include <limits>

#include "collision/collision_model.hpp"
#include "collision/fcl_impl.hpp"

namespace owb {

using collision_detail::Shape;
using collision_detail::ShapeType;

void CollisionModel::Distances(std::span<const CollisionPair> pairs, const Eigen::Isometry3d& X_WB,
                               const ArmPoints& p_W, double cutoff, CollisionData* data,
                               std::span<PairDistance> out) const {
  CollisionCounters& c = data->counters;
  for (std::size_t k = 0; k < pairs.size() && k < out.size(); ++k) {
    const CollisionPair& pair = pairs[k];
    PairDistance& r = out[k];
    const Shape sa = BodyShapeW(pair.a, X_WB, p_W);
    double bound = 0.0;
    Shape sb;
    if (pair.kind == PairKind::kGround) {
      bound = sa.lo.z();
    } else {
      sb = pair.kind == PairKind::kSelf ? BodyShapeW(pair.b, X_WB, p_W) : obstacles_[pair.b];
      bound = collision_detail::AabbDistance(sa, sb);
    }
    if (bound >= cutoff) {
      ++c.broad_phase_rejections;
      r = PairDistance{};
      r.distance = bound;
      r.normal_W.setZero();
      continue;
    }
    ++c.narrow_phase_calls;
    kern::Witness w;
    if (pair.kind == PairKind::kGround) {
      collision_detail::GroundWitness(sa, &w);
    } else {
      collision_detail::ShapeWitness(sa, sb, *impl_, &c.fcl_calls, &w);
    }
    r.distance = w.distance;
    r.p_a_W = w.p_a;
    r.p_b_W = w.p_b;
    r.normal_W = w.normal;
    r.s_a = bodies_[pair.a].arm ? w.s : 0.0;
    r.s_b = (pair.kind == PairKind::kSelf && bodies_[pair.b].arm) ? w.t : 0.0;
  }
}

void CollisionModel::SignedDistances(const Eigen::Isometry3d& X_WB, const ArmPoints& p_W,
                                     double cutoff, CollisionData* data,
                                     std::span<PairDistance> out) const {
  Distances(pairs_, X_WB, p_W, cutoff, data, out);
}

bool CollisionModel::PairUsesFcl(int pair) const {
  const CollisionPair& cp = pairs_[static_cast<std::size_t>(pair)];
  if (cp.kind == PairKind::kGround) return false;  // analytic for every shape
  const auto type_of_body = [&](int body) {
    const BodyGeom& b = bodies_[static_cast<std::size_t>(body)];
    if (!b.arm) return b.shape_B.type;
    return b.cylinder ? ShapeType::kCylinder : ShapeType::kCapsule;
  };
  const ShapeType a = type_of_body(cp.a);
  const ShapeType b = cp.kind == PairKind::kSelf ? type_of_body(cp.b)
                                                 : obstacles_[static_cast<std::size_t>(cp.b)].type;
  return collision_detail::WitnessUsesFcl(a, b);
}

void CollisionModel::PairSignedDistance(int pair, const Eigen::Isometry3d& X_WB,
                                        const ArmPoints& p_W, CollisionData* data,
                                        PairDistance* out) const {
  Distances(std::span<const CollisionPair>(&pairs_[static_cast<std::size_t>(pair)], 1), X_WB, p_W,
            std::numeric_limits<double>::infinity(), data, std::span<PairDistance>(out, 1));
}

void CollisionModel::ShadowSignedDistance(int body, const Eigen::Isometry3d& X_WB,
                                          const ArmPoints& p_W, CollisionData* data,
                                          PairDistance* out) const {
  const Shape shape = BodyShapeW(body, X_WB, p_W);
  Shape ray;
  ray.type = collision_detail::ShapeType::kCapsule;
  ray.cap = {ray_a_, ray_b_, 0.0};
  collision_detail::ComputeAabb(&ray);
  CollisionCounters& c = data->counters;
  ++c.narrow_phase_calls;
  kern::Witness w;
  collision_detail::ShapeWitness(shape, ray, *impl_, &c.fcl_calls, &w);
  out->distance = w.distance;
  out->p_a_W = w.p_a;
  out->p_b_W = w.p_b;
  out->normal_W = w.normal;
  out->s_a = bodies_[body].arm ? w.s : 0.0;
  out->s_b = 0.0;
}

}  // namespace owb
