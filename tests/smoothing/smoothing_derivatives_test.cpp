// Exact sparse first derivatives of the smoothing NLP (problem.md §6): every row kind and the
// cost gradient against central finite differences, and the sparsity pattern (no non-zero
// outside it), for both base motion models.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <random>
#include <set>

#include "collision/collision_model.hpp"
#include "cost/trajectory_cost.hpp"
#include "forbidden/forbidden_map.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

Obstacle Sphere(const Eigen::Vector3d& c, double r) {
  Obstacle o;
  o.id = "sphere";
  o.shape = ObstacleShape::kSphere;
  o.X_WO.translation() = c;
  o.radius = r;
  return o;
}

Obstacle Box(const Eigen::Vector3d& c, const Eigen::Vector3d& size) {
  Obstacle o;
  o.id = "box";
  o.shape = ObstacleShape::kBox;
  o.X_WO.translation() = c;
  o.X_WO.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).matrix();
  o.size = size;
  return o;
}

Obstacle Axis(ObstacleShape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  Obstacle o;
  o.id = shape == ObstacleShape::kCylinder ? "cylinder" : "capsule";
  o.shape = shape;
  o.p0 = a;
  o.p1 = b;
  o.radius = r;
  o.X_WO.translation() = 0.5 * (a + b);
  return o;
}

void AddObstacles(Problem* p) {
  p->environment.obstacles = {
      Sphere({1.25, 0.45, 1.0}, 0.1), Box({0.95, -0.75, 0.9}, {0.2, 0.3, 0.25}),
      Axis(ObstacleShape::kCylinder, {1.45, -0.45, 0.0}, {1.45, -0.45, 1.2}, 0.05),
      Axis(ObstacleShape::kCapsule, {0.5, 0.55, 1.55}, {1.5, 0.55, 1.45}, 0.05)};
}

/// Every pair on every interval (the derivative check wants every row kind populated).
/// `rover`: only the rover-body-vs-obstacle pairs (FCL's GJK/EPA for box and cylinder pairs);
/// otherwise every pair with an arm body (exact primitive distances).
std::vector<GeometryRowSpec> AllCollisionRows(const Problem& p, const CollisionModel& m, int n,
                                              bool rover) {
  std::vector<GeometryRowSpec> rows;
  for (int i = 1; i < n; ++i) {
    for (int q = 0; q < static_cast<int>(m.Pairs().size()); ++q) {
      const bool is_rover = p.robot.bodies[m.Pairs()[q].a].attachment == Attachment::kBase;
      if (is_rover == rover) rows.push_back({i, q});
    }
  }
  return rows;
}

std::vector<GeometryRowSpec> AllForbiddenRows(int n, int points) {
  std::vector<GeometryRowSpec> rows;
  for (int i = 1; i < n; ++i) {
    for (int f = 0; f < points; ++f) rows.push_back({i, f});
  }
  return rows;
}

/// Compares the analytic Jacobian and cost gradient with central differences at a perturbed
/// start point; returns the row kinds seen.
std::set<RowKind> CheckDerivatives(const SmoothingNlp& nlp, double collision_tol = 2e-6) {
  const int n = nlp.VariableCount();
  const int m = nlp.ConstraintCount();
  std::vector<double> x = nlp.StartPoint();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e-2, 1e-2);
  for (double& v : x) v += u(rng);

  const int nnz = nlp.JacobianNonzeros();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> vals(nnz);
  nlp.JacobianStructure(rows.data(), cols.data());
  nlp.JacobianValues(x.data(), vals.data());
  {
    // The Ipopt adapter's eval_g takes the rows from JacobianValues (and keeps the Jacobian for
    // eval_jac_g): they must be Constraints' numbers bit for bit, and the Jacobian the same.
    std::vector<double> g_plain(m), g_fused(m), vals_fused(nnz);
    nlp.Constraints(x.data(), g_plain.data());
    nlp.JacobianValues(x.data(), vals_fused.data(), g_fused.data());
    for (int r = 0; r < m; ++r) {
      EXPECT_EQ(g_fused[r], g_plain[r])
          << "row " << r << " (" << RowKindName(nlp.KindOfRow(r)) << ")";
    }
    EXPECT_EQ(vals_fused, vals);
  }
  std::vector<double> dense(static_cast<std::size_t>(n) * m, 0.0);
  std::vector<char> in_pattern(dense.size(), 0);
  for (int k = 0; k < nnz; ++k) {
    dense[static_cast<std::size_t>(rows[k]) * n + cols[k]] += vals[k];
    in_pattern[static_cast<std::size_t>(rows[k]) * n + cols[k]] = 1;
  }
  std::vector<double> grad(n);
  nlp.ObjectiveGradient(x.data(), grad.data());

  const double h = 1e-6;
  std::vector<double> gp(m), gm(m);
  std::map<RowKind, double> worst;
  double worst_grad = 0.0;
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    nlp.Constraints(xp.data(), gp.data());
    nlp.Constraints(xm.data(), gm.data());
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      const std::size_t at = static_cast<std::size_t>(r) * n + j;
      if (!in_pattern[at]) {
        EXPECT_NEAR(fd, 0.0, 1e-7) << "non-zero outside the pattern, row " << r << " ("
                                   << RowKindName(nlp.KindOfRow(r)) << ") column " << j;
      }
      const double err = std::abs(fd - dense[at]) / std::max(1.0, std::abs(fd));
      double& w = worst[nlp.KindOfRow(r)];
      w = std::max(w, err);
    }
    const double fd_f = (nlp.Objective(xp.data()) - nlp.Objective(xm.data())) / (2 * h);
    worst_grad = std::max(worst_grad, std::abs(fd_f - grad[j]) / std::max(1.0, std::abs(fd_f)));
  }
  std::set<RowKind> seen;
  for (const auto& [kind, err] : worst) {
    seen.insert(kind);
    EXPECT_LT(err, kind == RowKind::kCollision || kind == RowKind::kShadow ? collision_tol : 2e-6)
        << RowKindName(kind);
  }
  EXPECT_LT(worst_grad, 2e-6) << "cost gradient";
  return seen;
}

TEST(SmoothingDerivatives, TurnInPlaceEveryRowKind) {
  Problem p = test::LineProblem(5);
  p.planner.smoothing.samples_per_interval = 4;
  p.planner.allow_reverse = false;
  p.planner.base_acceleration = true;
  AddObstacles(&p);
  p.environment.forbidden.polygons = {{{0.0, -1.2}, {0.6, -1.2}, {0.6, -0.7}, {0.0, -0.7}}};
  const std::vector<BasePose2> bases = {
      {0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 0.0, 0.15}, {0.1, 0.0, 0.15}, {0.2, 0.015, 0.15}};
  const DdpResult seed = test::RawSeed(p, bases);
  const CollisionModel collision(p.robot, p.environment, p.planner);
  const ForbiddenMap forbidden(p.environment.forbidden);
  SmoothingGeometry g;
  g.collision = &collision;
  g.forbidden = &forbidden;
  g.collision_rows = AllCollisionRows(p, collision, 5, false);
  g.forbidden_rows = AllForbiddenRows(5, 1);
  const SmoothingNlp nlp(p, seed, g);
  const std::set<RowKind> seen = CheckDerivatives(nlp);
  for (RowKind k :
       {RowKind::kWaypointPose, RowKind::kWaypointQ3, RowKind::kRest, RowKind::kVelocity,
        RowKind::kAcceleration, RowKind::kTurnRate, RowKind::kBaseKind, RowKind::kLateral,
        RowKind::kForward, RowKind::kBaseSpeed, RowKind::kTcpTolerance, RowKind::kCollision,
        RowKind::kForbidden, RowKind::kBaseAcceleration, RowKind::kBaseHeadingAcceleration}) {
    EXPECT_TRUE(seen.count(k)) << "no row of kind " << RowKindName(k);
  }
}

TEST(SmoothingDerivatives, RoverBodiesVsObstacles) {
  // Box–box, box–cylinder and cylinder–cylinder distances come from FCL's GJK/EPA, whose
  // witness normal is accurate to its solver tolerance only: a looser bound, same contract.
  Problem p = test::LineProblem(4);
  p.planner.smoothing.samples_per_interval = 3;
  AddObstacles(&p);
  const std::vector<BasePose2> bases = {
      {0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 0.0, 0.15}, {0.2, 0.015, 0.15}};
  const CollisionModel collision(p.robot, p.environment, p.planner);
  SmoothingGeometry g;
  g.collision = &collision;
  g.collision_rows = AllCollisionRows(p, collision, 4, true);
  ASSERT_FALSE(g.collision_rows.empty());
  const SmoothingNlp nlp(p, test::RawSeed(p, bases), g);
  EXPECT_TRUE(CheckDerivatives(nlp, 5e-3).count(RowKind::kCollision));
}

int RowsOfKind(const SmoothingNlp& nlp, RowKind kind) {
  int n = 0;
  for (int r = 0; r < nlp.ConstraintCount(); ++r) n += nlp.KindOfRow(r) == kind ? 1 : 0;
  return n;
}

// Four waypoints along x, the base ending at (0.2, 0.015, 0.15), and a low sun from the
// west-south-west onto a target on the ground at `target`.
Problem ShadowLineProblem(const Eigen::Vector3d& target) {
  Problem p = test::LineProblem(4);
  p.planner.smoothing.samples_per_interval = 3;
  p.environment.target = target;
  p.environment.sun = Sun{};
  p.environment.sun->azimuth = 4.2;
  p.environment.sun->elevation = 0.45;
  return p;
}
const std::vector<BasePose2> kShadowLineBases = {
    {0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 0.0, 0.15}, {0.2, 0.015, 0.15}};

TEST(SmoothingDerivatives, ShadowRowsAtTheLastWaypoint) {
  // The target beside the rover's last pose: the ray passes near the arm. The arm bodies are
  // capsules and cylinders against a segment: exact primitive distances. The rover's planes,
  // chosen at the seed's last base pose, give rows on (x, y, h) of that waypoint (a plane and
  // a turning vertex). Both checked at the tight tolerance.
  const Problem p = ShadowLineProblem(Eigen::Vector3d(1.2, 0.4, 0.0));
  const CollisionModel collision(p.robot, p.environment, p.planner);
  ASSERT_TRUE(collision.ShadowActive());
  SmoothingGeometry g;
  g.collision = &collision;
  g.elastic_tcp = 10.0;  // slack columns and the penalty gradient are checked too
  g.rover_planes_at = Eigen::Vector3d(0.2, 0.015, 0.15);
  ASSERT_TRUE(RoverShadowPlanesExist(p, collision, *g.rover_planes_at));
  const SmoothingNlp nlp(p, test::RawSeed(p, kShadowLineBases), g);
  EXPECT_GT(nlp.VariableCount(), nlp.SlackBegin());
  int arm_bodies = 0;
  for (int b : collision.ShadowBodies()) {
    arm_bodies += p.robot.bodies[b].attachment == Attachment::kArm;
  }
  EXPECT_EQ(RowsOfKind(nlp, RowKind::kShadow), arm_bodies);
  EXPECT_GT(arm_bodies, 0);
  EXPECT_GT(RowsOfKind(nlp, RowKind::kRoverShadow), 0);
  const std::set<RowKind> seen = CheckDerivatives(nlp);
  EXPECT_TRUE(seen.count(RowKind::kShadow));
  EXPECT_TRUE(seen.count(RowKind::kRoverShadow));
  // At the seed every rover row holds: the planes were chosen there with the clearance.
  std::vector<double> gv(static_cast<std::size_t>(nlp.ConstraintCount()));
  nlp.Constraints(nlp.StartPoint().data(), gv.data());
  for (int r = 0; r < nlp.ConstraintCount(); ++r) {
    if (nlp.KindOfRow(r) == RowKind::kRoverShadow) {
      EXPECT_GE(gv[r], kShadowClearance);
    }
  }
}

TEST(SmoothingDerivatives, ArcModelWithRectangleFootprint) {
  Problem p = test::LineProblem(5);
  p.planner.smoothing.samples_per_interval = 3;
  p.planner.base_motion = BaseMotion::kArc;
  p.planner.allow_reverse = false;
  p.planner.base_acceleration = true;
  p.planner.footprint = Footprint::kRectangle;
  p.environment.forbidden.polygons = {{{-0.5, -1.5}, {0.8, -1.5}, {0.8, -0.9}, {-0.5, -0.9}}};
  // Curving, straight (δ = 0: the series branch) and a near-zero turn.
  const std::vector<BasePose2> bases = {
      {0.0, 0.0, 0.0}, {0.1, 0.005, 0.1}, {0.2, 0.02, 0.2}, {0.3, 0.04, 0.2}, {0.4, 0.06, 0.2005}};
  const DdpResult seed = test::RawSeed(p, bases);
  const ForbiddenMap forbidden(p.environment.forbidden);
  SmoothingGeometry g;
  g.forbidden = &forbidden;
  g.forbidden_rows = AllForbiddenRows(5, static_cast<int>(FootprintPoints(p).size()));
  const SmoothingNlp nlp(p, seed, g);
  const std::set<RowKind> seen = CheckDerivatives(nlp);
  for (RowKind k : {RowKind::kLateral, RowKind::kForward, RowKind::kBaseSpeed,
                    RowKind::kTcpTolerance, RowKind::kForbidden, RowKind::kWaypointPose,
                    RowKind::kBaseAcceleration, RowKind::kBaseHeadingAcceleration}) {
    EXPECT_TRUE(seen.count(k)) << "no row of kind " << RowKindName(k);
  }
}

TEST(SmoothingDerivatives, NoRestToRestNoTarget) {
  Problem p = test::LineProblem(4);
  p.planner.smoothing.rest_to_rest = false;
  p.environment.target.reset();
  const SmoothingNlp nlp(p, test::RawSeed(p, test::LineBases(4)));
  const std::set<RowKind> seen = CheckDerivatives(nlp);
  EXPECT_FALSE(seen.count(RowKind::kRest));
  EXPECT_TRUE(seen.count(RowKind::kVelocity));
}

// From kPadFromIntervals intervals on, linear rows carry their variables' siblings as explicit
// zeros (PadLinearRow): the derivatives still match finite differences with nothing outside the
// pattern, the fused rows match Constraints, and the pattern really is wider (a velocity row:
// both control points, all 7 joints); below the threshold it is not.
TEST(SmoothingDerivatives, LongTaskPadsTheLinearRows) {
  auto velocity_row_entries = [](const SmoothingNlp& nlp) {
    std::vector<int> rows(static_cast<std::size_t>(nlp.JacobianNonzeros()));
    std::vector<int> cols(rows.size());
    nlp.JacobianStructure(rows.data(), cols.data());
    std::map<int, int> per_row;
    for (int r : rows) {
      if (nlp.KindOfRow(r) == RowKind::kVelocity) ++per_row[r];
    }
    std::set<int> counts;
    for (const auto& [row, n] : per_row) counts.insert(n);
    return counts;
  };
  const int n_long = 21;  // 20 intervals
  Problem p = test::LineProblem(n_long);
  p.planner.smoothing.samples_per_interval = 3;
  const SmoothingNlp padded(p, test::RawSeed(p, test::LineBases(n_long)));
  EXPECT_EQ(velocity_row_entries(padded), std::set<int>{14});
  const std::set<RowKind> seen = CheckDerivatives(padded);
  EXPECT_TRUE(seen.count(RowKind::kVelocity));
  EXPECT_TRUE(seen.count(RowKind::kAcceleration));

  const int n_short = 20;  // 19 intervals
  Problem q = test::LineProblem(n_short);
  q.planner.smoothing.samples_per_interval = 3;
  const SmoothingNlp plain(q, test::RawSeed(q, test::LineBases(n_short)));
  EXPECT_EQ(velocity_row_entries(plain), std::set<int>{2});
}

TEST(SmoothingDerivatives, TargetCostMatchesTheCostModule) {
  const Problem p = test::LineProblem(2);
  for (const Eigen::Vector3d& qb :
       {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, -2.0, 2.5)}) {
    Eigen::Vector3d grad;
    const double v = TargetCost(p.robot, p.environment.target, qb, &grad);
    EXPECT_NEAR(v, TargetVisibility(p.robot, p.environment.target, qb[0], qb[1], qb[2]), 1e-14);
    for (int r = 0; r < 3; ++r) {
      Eigen::Vector3d a = qb, b = qb;
      a[r] += 1e-6;
      b[r] -= 1e-6;
      const double fd = (TargetCost(p.robot, p.environment.target, a, nullptr) -
                         TargetCost(p.robot, p.environment.target, b, nullptr)) /
                        2e-6;
      EXPECT_NEAR(grad[r], fd, 1e-8);
    }
  }
}

}  // namespace
}  // namespace owb
