// The smoothing's messages (smoothing_messages.hpp).
#include "smoothing/smoothing_messages.hpp"

#include <cstdio>

namespace owb {
namespace {

// The rest_to_rest hint's first and last words: RestToRestTcpHint writes them,
// AppendStartMessage finds a hint by them.
constexpr const char* kHintStart = "; rest_to_rest holds";
constexpr const char* kHintEnd = "(rest_to_rest false frees the ends)";

}  // namespace

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

std::string RestToRestTcpHint(const Problem& problem, const ValidationReport& report) {
  const auto& wps = problem.task.waypoints;
  const int n = static_cast<int>(wps.size());
  if (!problem.planner.smoothing.rest_to_rest) return "";
  const auto failed = [&](int i) {
    return i < static_cast<int>(report.tcp_excess.size()) && report.tcp_excess[i] > 0.0;
  };
  const auto speed = [&](int i) {
    return (wps[i].p - wps[i - 1].p).norm() / (wps[i].t - wps[i - 1].t);
  };
  // Only where the task moves more than the tolerance over the interval: a TCP that barely
  // moves there cannot lag behind it by that much.
  const double tol = problem.planner.smoothing.tcp_tolerance;
  const auto moves = [&](int i) { return (wps[i].p - wps[i - 1].p).norm() > tol; };
  std::string hint;
  if (failed(1) && moves(1)) {
    hint = std::string(kHintStart) + " the arm still at the " +
           (n == 2 ? "start and the end" : "start") + " while the task's TCP moves at " +
           Number(speed(1)) + " m/s over interval 1";
  } else if (failed(n - 1) && moves(n - 1)) {
    hint = std::string(kHintStart) + " the arm still at the end while the task's TCP moves at " +
           Number(speed(n - 1)) + " m/s over interval " + std::to_string(n - 1);
  } else {
    return "";
  }
  return hint + " " + kHintEnd;
}

void AppendStartMessage(const std::string& fails, std::string message, std::string* to) {
  const std::string end_words = kHintEnd;
  for (std::size_t at = message.find(kHintStart); at != std::string::npos;
       at = message.find(kHintStart, at)) {
    const std::size_t end = message.find(end_words, at);
    if (end == std::string::npos) break;
    const std::size_t length = end + end_words.size() - at;
    if (to->find(message.substr(at, length)) != std::string::npos) {
      message.erase(at, length);
    } else {
      at += length;
    }
  }
  *to += fails + message;
}

}  // namespace owb
