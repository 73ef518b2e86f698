#include "ddp/layer.hpp"

#include <algorithm>

namespace owb {

void PoseGrid::Build(const LayerPoses& poses, int n_headings) {
  k0_ = l0_ = std::numeric_limits<std::int32_t>::max();
  k1_ = l1_ = std::numeric_limits<std::int32_t>::min();
  nh_ = static_cast<std::size_t>(n_headings);
  bool any = false;
  for (const LatticePose& p : poses.lattice) {
    if (p.m < 0) continue;
    any = true;
    k0_ = std::min(k0_, p.k);
    k1_ = std::max(k1_, p.k);
    l0_ = std::min(l0_, p.l);
    l1_ = std::max(l1_, p.l);
  }
  if (!any) {
    k0_ = l0_ = 0;
    k1_ = l1_ = -1;
    cells_.clear();
    return;
  }
  ny_ = static_cast<std::size_t>(l1_ - l0_) + 1;
  cells_.assign(static_cast<std::size_t>(k1_ - k0_ + 1) * ny_ * nh_, -1);
  for (std::size_t i = 0; i < poses.lattice.size(); ++i) {
    const LatticePose& p = poses.lattice[i];
    if (p.m < 0) continue;
    cells_[(static_cast<std::size_t>(p.k - k0_) * ny_ + (p.l - l0_)) * nh_ + p.m] =
        static_cast<std::int32_t>(i);
  }
}

void Layer::Resize(int n_nodes) {
  const auto n = static_cast<std::size_t>(n_nodes);
  pose.resize(n);
  branch.resize(n);
  for (auto& v : q) v.resize(n);
  for (auto& v : qd) v.assign(n, 0.0);
  base_speed.assign(n, 0.0);
  base_rate.assign(n, 0.0);
  node_cost.resize(n);
  best.assign(n, kUnreachable);
  pred.assign(n, -1);
}

void Layer::ReleaseHeavy() {
  for (auto& v : q) std::vector<double>().swap(v);
  for (auto& v : qd) std::vector<double>().swap(v);
  std::vector<double>().swap(base_speed);
  std::vector<double>().swap(base_rate);
  std::vector<double>().swap(node_cost);
  std::vector<double>().swap(best);
}

}  // namespace owb
