// The C API's run-time contract, through the shared library only (this test does not link the
// engine): two solves on two threads at once give the plans of serial solves, bit for bit;
// cancelling from the progress callback; progress in [0, 1], non-decreasing, ending at 1, at
// least once per layer; the options reach the planner; the last error is per thread.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "optiwb.h"

namespace {

const std::string kScenarios = std::string(OWB_SOURCE_DIR) + "/scenarios/";

struct ProblemHandle {
  owb_problem* p = nullptr;
  explicit ProblemHandle(const std::string& name) {
    const std::string path = kScenarios + name + "/scenario.json";
    EXPECT_EQ(owb_problem_create_from_file(path.c_str(), &p), OWB_STATUS_OK) << owb_last_error();
  }
  ~ProblemHandle() { owb_problem_destroy(p); }
  ProblemHandle(const ProblemHandle&) = delete;
  ProblemHandle& operator=(const ProblemHandle&) = delete;
};

struct ResultHandle {
  owb_result* r = nullptr;
  ResultHandle() = default;
  ~ResultHandle() { owb_result_destroy(r); }
  ResultHandle(const ResultHandle&) = delete;
  ResultHandle& operator=(const ResultHandle&) = delete;
};

owb_options Options(int threads) {
  owb_options o;
  EXPECT_EQ(owb_options_init(&o, sizeof o), OWB_STATUS_OK);
  o.threads = threads;
  return o;
}

int StatusOf(const owb_result* r) {
  int s = -1;
  EXPECT_EQ(owb_result_status(r, &s), OWB_STATUS_OK);
  return s;
}

// The same bits in every field (so -0 and +0 differ, and equal NaNs match).
bool SameBits(const owb_cost& a, const owb_cost& b) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  return bits(a.total) == bits(b.total) && bits(a.tv) == bits(b.tv) && bits(a.snv) == bits(b.snv);
}

// What must be bit-identical between two plans of one problem: trajectories, branches, costs.
struct Plan {
  int status = -1;
  std::vector<double> ddp_q, smoothed_q, smoothed_qd;
  std::vector<int> branches;
  owb_cost ddp{}, smoothed{};
  bool operator==(const Plan& o) const {
    return status == o.status && ddp_q == o.ddp_q && smoothed_q == o.smoothed_q &&
           smoothed_qd == o.smoothed_qd && branches == o.branches && SameBits(ddp, o.ddp) &&
           SameBits(smoothed, o.smoothed);
  }
};

std::vector<double> Copy(const owb_result* r, int kind, int quantity) {
  size_t n = 0;
  if (owb_result_trajectory(r, kind, quantity, nullptr, 0, &n) != OWB_STATUS_OK) return {};
  std::vector<double> v(n);
  EXPECT_EQ(owb_result_trajectory(r, kind, quantity, v.data(), v.size(), &n), OWB_STATUS_OK);
  return v;
}

Plan Read(const owb_result* r) {
  Plan p;
  p.status = StatusOf(r);
  p.ddp_q = Copy(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_POSITION);
  p.smoothed_q = Copy(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_POSITION);
  p.smoothed_qd = Copy(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_VELOCITY);
  size_t n = 0;
  if (owb_result_ik_branches(r, nullptr, 0, &n) == OWB_STATUS_OK) {
    p.branches.resize(n);
    EXPECT_EQ(owb_result_ik_branches(r, p.branches.data(), n, &n), OWB_STATUS_OK);
  }
  owb_result_cost(r, OWB_COST_DDP, &p.ddp);
  owb_result_cost(r, OWB_COST_SMOOTHED, &p.smoothed);
  return p;
}

Plan SolveOnce(const owb_problem* problem, int threads) {
  const owb_options o = Options(threads);
  ResultHandle r;
  EXPECT_EQ(owb_solve(problem, &o, &r.r), OWB_STATUS_OK) << owb_last_error();
  return r.r != nullptr ? Read(r.r) : Plan{};
}

TEST(CApiThreads, TwoSolvesAtOnceMatchSerialSolves) {
  ProblemHandle a("straight_line");
  ProblemHandle b("tiny_lattice_turn");
  ASSERT_NE(a.p, nullptr);
  ASSERT_NE(b.p, nullptr);
  const Plan serial_a = SolveOnce(a.p, 1);
  const Plan serial_b = SolveOnce(b.p, 1);
  ASSERT_FALSE(serial_a.ddp_q.empty());
  ASSERT_FALSE(serial_b.ddp_q.empty());

  // Two problems on two threads, then one problem shared by two threads.
  Plan pa, pb;
  std::thread ta([&] { pa = SolveOnce(a.p, 1); });
  std::thread tb([&] { pb = SolveOnce(b.p, 1); });
  ta.join();
  tb.join();
  EXPECT_TRUE(pa == serial_a);
  EXPECT_TRUE(pb == serial_b);

  Plan s1, s2;
  std::thread t1([&] { s1 = SolveOnce(a.p, 1); });
  std::thread t2([&] { s2 = SolveOnce(a.p, 2); });
  t1.join();
  t2.join();
  EXPECT_TRUE(s1 == serial_a);
  EXPECT_TRUE(s2 == serial_a);  // the same plan for any thread count
}

struct Recorder {
  std::vector<double> fractions;
  std::thread::id thread;
  bool other_thread = false;
  size_t cancel_at = static_cast<size_t>(-1);  // return 0 at this call (0-based)
  size_t calls_after_cancel = 0;
  bool cancelled = false;
};

int Record(double fraction, void* user_data) {
  auto* rec = static_cast<Recorder*>(user_data);
  if (std::this_thread::get_id() != rec->thread) rec->other_thread = true;
  if (rec->cancelled) ++rec->calls_after_cancel;
  rec->fractions.push_back(fraction);
  if (rec->fractions.size() - 1 == rec->cancel_at) rec->cancelled = true;
  return rec->cancelled ? 0 : 1;
}

void ExpectMonotoneToOne(const std::vector<double>& f) {
  ASSERT_FALSE(f.empty());
  for (size_t k = 0; k < f.size(); ++k) {
    EXPECT_GE(f[k], 0.0) << k;
    EXPECT_LE(f[k], 1.0) << k;
    if (k > 0) {
      EXPECT_GE(f[k], f[k - 1]) << "call " << k;
    }
  }
  EXPECT_EQ(f.back(), 1.0);
}

Recorder SolveRecorded(const owb_problem* p, size_t cancel_at, int* status) {
  Recorder rec;
  rec.thread = std::this_thread::get_id();
  rec.cancel_at = cancel_at;
  owb_options o = Options(1);
  o.progress = Record;
  o.user_data = &rec;
  ResultHandle r;
  EXPECT_EQ(owb_solve(p, &o, &r.r), OWB_STATUS_OK) << owb_last_error();
  *status = r.r != nullptr ? StatusOf(r.r) : -1;
  return rec;
}

TEST(CApiProgress, MonotoneOncePerLayerEndingAtOne) {
  for (const char* name : {"straight_line", "tiny_lattice_two", "unreachable_waypoint"}) {
    SCOPED_TRACE(name);
    ProblemHandle p(name);
    ASSERT_NE(p.p, nullptr);
    size_t waypoints = 0;
    ASSERT_EQ(owb_problem_waypoint_count(p.p, &waypoints), OWB_STATUS_OK);
    int status = -1;
    const Recorder rec = SolveRecorded(p.p, static_cast<size_t>(-1), &status);
    ExpectMonotoneToOne(rec.fractions);
    EXPECT_FALSE(rec.other_thread);
    if (status == OWB_PLAN_OPTIMAL || status == OWB_PLAN_DDP_ONLY) {
      EXPECT_GE(rec.fractions.size(), waypoints);
    }
  }
}

TEST(CApiProgress, CancelFromTheCallback) {
  ProblemHandle p("straight_line");
  ASSERT_NE(p.p, nullptr);
  int status = -1;
  const Recorder full = SolveRecorded(p.p, static_cast<size_t>(-1), &status);
  ASSERT_GE(full.fractions.size(), 4u);
  // At the first call, in the middle (still in the DP when it reports most calls), and at the
  // last call before the final one.
  for (size_t at : {size_t{0}, full.fractions.size() / 2, full.fractions.size() - 2}) {
    SCOPED_TRACE("cancel at call " + std::to_string(at) + " at " +
                 std::to_string(full.fractions[at]));
    const Recorder rec = SolveRecorded(p.p, at, &status);
    EXPECT_EQ(status, OWB_PLAN_CANCELLED);
    ExpectMonotoneToOne(rec.fractions);
    EXPECT_LE(rec.fractions.size(), full.fractions.size());
    // Cancelling stops the work: the only call after it is the final one at 1.
    EXPECT_EQ(rec.calls_after_cancel, 1u);
  }
}

TEST(CApiOptions, ReachThePlanner) {
  ProblemHandle p("straight_line");
  ASSERT_NE(p.p, nullptr);
  for (int threads : {1, 2}) {
    const owb_options o = Options(threads);
    ResultHandle r;
    ASSERT_EQ(owb_solve(p.p, &o, &r.r), OWB_STATUS_OK) << owb_last_error();
    owb_stats st;
    st.struct_size = sizeof st;
    ASSERT_EQ(owb_result_stats(r.r, &st), OWB_STATUS_OK);
    EXPECT_EQ(st.threads, threads);
  }
  owb_options o = Options(1);
  o.time_limit_s = 1e-9;  // the deadline has passed at the first check
  ResultHandle r;
  ASSERT_EQ(owb_solve(p.p, &o, &r.r), OWB_STATUS_OK) << owb_last_error();
  EXPECT_EQ(StatusOf(r.r), OWB_PLAN_TIME_LIMIT);
  size_t n = 0, m = 0;
  EXPECT_EQ(owb_result_trajectory_size(r.r, OWB_TRAJECTORY_DDP, &n, &m), OWB_STATUS_NOT_AVAILABLE);

  o.time_limit_s = INFINITY;  // no limit
  ResultHandle unlimited;
  ASSERT_EQ(owb_solve(p.p, &o, &unlimited.r), OWB_STATUS_OK) << owb_last_error();
  EXPECT_NE(StatusOf(unlimited.r), OWB_PLAN_TIME_LIMIT);
}

TEST(CApiErrors, LastErrorIsPerThread) {
  owb_problem* p = nullptr;
  ASSERT_EQ(owb_problem_create_from_json("{", nullptr, &p), OWB_STATUS_INVALID_INPUT);
  const std::string mine = owb_last_error();
  ASSERT_FALSE(mine.empty());
  std::string other_before, other_after;
  std::thread t([&] {
    other_before = owb_last_error();
    size_t n = 0;
    owb_problem_waypoint_count(nullptr, &n);
    other_after = owb_last_error();
  });
  t.join();
  EXPECT_EQ(other_before, "");
  EXPECT_NE(other_after.find("owb_problem_waypoint_count: problem is NULL"), std::string::npos);
  EXPECT_EQ(owb_last_error(), mine);
}

}  // namespace
