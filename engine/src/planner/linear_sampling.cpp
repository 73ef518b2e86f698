#include "planner/linear_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace owb {

Trajectory SampleLinear(const Trajectory& wp, double rate_hz) {
  Trajectory out;
  out.joint_names = wp.joint_names;
  const std::size_t n = wp.t.size();
  if (n == 0) return out;
  const double t0 = wp.t.front();
  const double t1 = wp.t.back();
  std::vector<double> times(wp.t.begin(), wp.t.end());
  if (rate_hz > 0.0) {
    const double step = 1.0 / rate_hz;
    const auto count = static_cast<long>(std::floor((t1 - t0) / step + 1e-9));
    for (long k = 1; k <= count; ++k) times.push_back(t0 + static_cast<double>(k) * step);
  }
  std::sort(times.begin(), times.end());
  // Merge grid times within 1e-9 s of a waypoint time into the waypoint time.
  std::vector<double> merged;
  for (double t : times) {
    if (!merged.empty() && t - merged.back() <= 1e-9) {
      if (std::binary_search(wp.t.begin(), wp.t.end(), t)) merged.back() = t;
      continue;
    }
    merged.push_back(t);
  }
  std::size_t seg = 0;
  for (std::size_t s = 0; s < merged.size(); ++s) {
    const double t = merged[s];
    const bool last = s + 1 == merged.size();
    // Interval [wp.t[seg], wp.t[seg+1]] holding t; at a waypoint the outgoing interval.
    while (seg + 2 < n && t >= wp.t[seg + 1]) ++seg;
    const double dt = wp.t[seg + 1] - wp.t[seg];
    const double a = std::clamp((t - wp.t[seg]) / dt, 0.0, 1.0);
    std::array<double, 10> q{};
    std::array<double, 10> qd{};
    for (int j = 0; j < 10; ++j) {
      const double d = wp.q[seg + 1][j] - wp.q[seg][j];  // headings are unwrapped already
      q[j] = wp.q[seg][j] + a * d;
      qd[j] = d / dt;
    }
    if (last) q = wp.q.back();
    out.t.push_back(t);
    out.q.push_back(q);
    out.qd.push_back(qd);
    out.qdd.push_back({});
  }
  return out;
}

}  // namespace owb
