#include "problem/result.hpp"

#include <array>
#include <cstdio>
#include <utility>

namespace owb {
namespace {

constexpr std::array<std::pair<PlanStatus, const char*>, 6> kStatusNames = {{
    {PlanStatus::kOptimal, "optimal"},
    {PlanStatus::kDdpOnly, "ddp_only"},
    {PlanStatus::kInfeasible, "infeasible"},
    {PlanStatus::kTimeLimit, "time_limit"},
    {PlanStatus::kCancelled, "cancelled"},
    {PlanStatus::kInvalidInput, "invalid_input"},
}};

constexpr std::array<std::pair<BaseMotionKind, const char*>, 5> kMotionNames = {{
    {BaseMotionKind::kStart, "start"},
    {BaseMotionKind::kTranslate, "translate"},
    {BaseMotionKind::kRotate, "rotate"},
    {BaseMotionKind::kStay, "stay"},
    {BaseMotionKind::kArc, "arc"},
}};

}  // namespace

std::string ViolationPhrase(const Violation& v) {
  char buf[96];
  std::string out = v.constraint;
  if (v.value != 0.0 || v.limit != 0.0) {
    std::snprintf(buf, sizeof buf, " %.6g (limit %.6g)", v.value, v.limit);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, " at t = %.6g s", v.t);
  out += buf;
  if (!v.detail.empty()) out += " (" + v.detail + ")";
  return out;
}

const char* PlanStatusName(PlanStatus s) {
  for (const auto& [v, name] : kStatusNames) {
    if (v == s) return name;
  }
  return "unknown";
}

bool ParsePlanStatus(const std::string& name, PlanStatus* out) {
  for (const auto& [v, n] : kStatusNames) {
    if (name == n) {
      *out = v;
      return true;
    }
  }
  return false;
}

const char* BaseMotionKindName(BaseMotionKind k) {
  for (const auto& [v, name] : kMotionNames) {
    if (v == k) return name;
  }
  return "unknown";
}

bool ParseBaseMotionKind(const std::string& name, BaseMotionKind* out) {
  for (const auto& [v, n] : kMotionNames) {
    if (name == n) {
      *out = v;
      return true;
    }
  }
  return false;
}

}  // namespace owb
