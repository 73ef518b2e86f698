// optiwb.h, first half: errors and versions, problems, options and the solve. Every entry point
// runs inside capi::Guarded, so no exception crosses the C boundary.
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "capi/capi_internal.hpp"
#include "io/scenario_reader.hpp"
#include "planner/planner.hpp"

#ifndef OWB_VERSION_STRING
#error "OWB_VERSION_STRING must be defined by the build"
#endif

namespace owb::capi {
namespace {

thread_local std::string t_last_error;

}  // namespace

int Fail(int status, const char* message) noexcept {
  try {
    t_last_error = message;
  } catch (...) {
    t_last_error.clear();  // no memory for the message: an empty one, the status says enough
  }
  return status;
}

int Fail(int status, const std::string& message) noexcept { return Fail(status, message.c_str()); }

void ClearError() noexcept { t_last_error.clear(); }

int NullArgument(const char* function, const char* argument) noexcept {
  try {
    return Fail(OWB_STATUS_NULL_ARGUMENT, std::string(function) + ": " + argument + " is NULL");
  } catch (...) {
    return Fail(OWB_STATUS_NULL_ARGUMENT, "NULL argument");
  }
}

int CheckStructSize(const char* function, const char* type, std::size_t struct_size,
                    std::size_t expected) noexcept {
  if (struct_size == expected) return OWB_STATUS_OK;
  try {
    return Fail(OWB_STATUS_STRUCT_SIZE, std::string(function) + ": " + type + ".struct_size is " +
                                            std::to_string(struct_size) + ", this library has " +
                                            std::to_string(expected) + " (sizeof(" + type + "))");
  } catch (...) {
    return Fail(OWB_STATUS_STRUCT_SIZE, "wrong struct_size");
  }
}

int CheckCopy(const char* function, std::size_t needed, bool has_buffer, std::size_t capacity,
              bool has_count) noexcept {
  if (!has_buffer) {
    if (!has_count) return NullArgument(function, "the buffer and the count pointer are both");
    if (capacity != 0) return NullArgument(function, "the buffer (with a nonzero capacity)");
    return OWB_STATUS_OK;
  }
  if (capacity >= needed) return OWB_STATUS_OK;
  try {
    return Fail(OWB_STATUS_BUFFER_TOO_SMALL, std::string(function) + ": capacity " +
                                                 std::to_string(capacity) + " < needed " +
                                                 std::to_string(needed));
  } catch (...) {
    return Fail(OWB_STATUS_BUFFER_TOO_SMALL, "buffer too small");
  }
}

int CopyText(const char* function, const std::string& text, char* buffer, std::size_t capacity,
             std::size_t* length) {
  if (length != nullptr) *length = text.size();
  const int s =
      CheckCopy(function, text.size() + 1, buffer != nullptr, capacity, length != nullptr);
  if (s == OWB_STATUS_OK && buffer != nullptr) std::memcpy(buffer, text.c_str(), text.size() + 1);
  return s;
}

}  // namespace owb::capi

using owb::capi::Fail;
using owb::capi::Guarded;
using owb::capi::NullArgument;

namespace {

// A new problem read by `read(problem, error)` from `source` (the argument named `what`); the
// reader's message is the error.
template <class Read>
int CreateProblem(const char* function, const char* what, const char* source, owb_problem** out,
                  Read&& read) {
  if (out != nullptr) *out = nullptr;
  return Guarded(function, [&] {
    if (source == nullptr) return NullArgument(function, what);
    if (out == nullptr) return NullArgument(function, "out");
    auto p = std::make_unique<owb_problem>();
    std::string error;
    if (!read(&p->problem, &error)) return Fail(OWB_STATUS_INVALID_INPUT, error);
    *out = p.release();
    return static_cast<int>(OWB_STATUS_OK);
  });
}

}  // namespace

extern "C" {

const char* owb_status_string(int status) {
  switch (status) {
    case OWB_STATUS_OK:
      return "ok";
    case OWB_STATUS_NULL_ARGUMENT:
      return "null argument";
    case OWB_STATUS_INVALID_ARGUMENT:
      return "invalid argument";
    case OWB_STATUS_STRUCT_SIZE:
      return "wrong struct_size";
    case OWB_STATUS_BUFFER_TOO_SMALL:
      return "buffer too small";
    case OWB_STATUS_NOT_AVAILABLE:
      return "not available";
    case OWB_STATUS_INVALID_INPUT:
      return "invalid input";
    case OWB_STATUS_IO_ERROR:
      return "i/o error";
    case OWB_STATUS_OUT_OF_MEMORY:
      return "out of memory";
    case OWB_STATUS_INTERNAL_ERROR:
      return "internal error";
    default:
      return "unknown status";
  }
}

const char* owb_last_error(void) { return owb::capi::t_last_error.c_str(); }

int owb_abi_version(void) { return OWB_ABI_VERSION; }

const char* owb_version_string(void) { return OWB_VERSION_STRING; }

const char* owb_plan_status_string(int plan_status) {
  if (plan_status < OWB_PLAN_OPTIMAL || plan_status > OWB_PLAN_INVALID_INPUT) return "unknown";
  return owb::PlanStatusName(static_cast<owb::PlanStatus>(plan_status));
}

int owb_problem_create_from_file(const char* path, owb_problem** out) {
  return CreateProblem("owb_problem_create_from_file", "path", path, out,
                       [&](owb::Problem* problem, std::string* error) {
                         if (owb::ReadScenarioFile(path, problem, error)) return true;
                         const std::string where(path);
                         if (error->rfind(where, 0) != 0) *error = where + ": " + *error;
                         return false;
                       });
}

int owb_problem_create_from_json(const char* json, const char* base_dir, owb_problem** out) {
  return CreateProblem("owb_problem_create_from_json", "json", json, out,
                       [&](owb::Problem* problem, std::string* error) {
                         return owb::ReadScenarioString(json, base_dir != nullptr ? base_dir : "",
                                                        problem, error);
                       });
}

void owb_problem_destroy(owb_problem* problem) { delete problem; }

int owb_problem_name(const owb_problem* problem, char* buffer, size_t capacity, size_t* length) {
  constexpr const char* kFn = "owb_problem_name";
  return Guarded(kFn, [&] {
    if (problem == nullptr) return NullArgument(kFn, "problem");
    return owb::capi::CopyText(kFn, problem->problem.name, buffer, capacity, length);
  });
}

int owb_problem_waypoint_count(const owb_problem* problem, size_t* count) {
  constexpr const char* kFn = "owb_problem_waypoint_count";
  return Guarded(kFn, [&] {
    if (problem == nullptr) return NullArgument(kFn, "problem");
    if (count == nullptr) return NullArgument(kFn, "count");
    *count = problem->problem.task.waypoints.size();
    return static_cast<int>(OWB_STATUS_OK);
  });
}

int owb_options_init(owb_options* options, size_t struct_size) {
  constexpr const char* kFn = "owb_options_init";
  return Guarded(kFn, [&] {
    if (options == nullptr) return NullArgument(kFn, "options");
    const int s = owb::capi::CheckStructSize(kFn, "owb_options", struct_size, sizeof(owb_options));
    if (s != OWB_STATUS_OK) return s;
    *options = owb_options{};
    options->struct_size = sizeof(owb_options);
    options->threads = -1;
    options->time_limit_s = -1.0;
    options->progress = nullptr;
    options->user_data = nullptr;
    return static_cast<int>(OWB_STATUS_OK);
  });
}

int owb_solve(const owb_problem* problem, const owb_options* options, owb_result** out) {
  constexpr const char* kFn = "owb_solve";
  if (out != nullptr) *out = nullptr;
  return Guarded(kFn, [&] {
    if (problem == nullptr) return NullArgument(kFn, "problem");
    if (out == nullptr) return NullArgument(kFn, "out");
    owb_options opt{};
    owb_options_init(&opt, sizeof opt);
    if (options != nullptr) {
      const int s =
          owb::capi::CheckStructSize(kFn, "owb_options", options->struct_size, sizeof(owb_options));
      if (s != OWB_STATUS_OK) return s;
      opt = *options;
    }
    if (opt.threads < -1) {
      return Fail(OWB_STATUS_INVALID_ARGUMENT,
                  std::string(kFn) + ": options.threads is " + std::to_string(opt.threads) +
                      " (-1: the scenario's, 0: all cores, or a positive count)");
    }
    if (std::isnan(opt.time_limit_s)) {
      return Fail(OWB_STATUS_INVALID_ARGUMENT, std::string(kFn) + ": options.time_limit_s is NaN");
    }
    owb::PlanControls controls;
    controls.threads = opt.threads;
    // Infinity means no limit, as 0 does; the planner reads 0 as none.
    controls.time_limit_s = std::isinf(opt.time_limit_s) && opt.time_limit_s > 0.0
                                ? 0.0
                                : (opt.time_limit_s < 0.0 ? -1.0 : opt.time_limit_s);
    double last_fraction = -1.0;
    if (opt.progress != nullptr) {
      controls.progress = [&opt, &last_fraction](double fraction) {
        last_fraction = fraction;
        return opt.progress(fraction, opt.user_data) != 0;
      };
    }
    auto r = std::make_unique<owb_result>();
    r->result = owb::Plan(problem->problem, controls);
    // The header promises a last call at 1 whatever the outcome; Plan() makes it on its
    // normal paths, this covers the rest (e.g. refused by the memory budget).
    if (opt.progress != nullptr && last_fraction < 1.0) opt.progress(1.0, opt.user_data);
    *out = r.release();
    return static_cast<int>(OWB_STATUS_OK);
  });
}

void owb_result_destroy(owb_result* result) { delete result; }

}  // extern "C"
