// The smoothing's messages (docs/smoothing.md, "Outcome"): numbers in them, the rest_to_rest hint,
// and how the restarts' messages are joined.
#pragma once

#include <string>

#include "problem/problem.hpp"
#include "smoothing/smoothing_validate.hpp"

namespace owb {

/// %.7g: enough digits for costs of any scale (std::to_string's %f printed 0.000011 > 0.000011).
std::string Number(double v);

/// Why the TCP can miss its tolerance on the first or last interval: the arm starts (ends) at
/// rest while the task's TCP moves at full speed there (the task path is linear in t between
/// waypoints), and the base alone may not follow it (random sweep --wide: 5 of 17 ddp_only plans
/// of seeds 1104-1203, 3 of them optimal with free ends). "" when neither end interval failed
/// or rest_to_rest is off.
std::string RestToRestTcpHint(const Problem& problem, const ValidationReport& report);

/// Appends `fails` and a restart's `message` to `to`, without a rest_to_rest hint that `to`
/// already has (a later start that ends the same way does not repeat it).
void AppendStartMessage(const std::string& fails, std::string message, std::string* to);

}  // namespace owb
