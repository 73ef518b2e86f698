// libFuzzer target: the C API entry owb_problem_create_from_json (optiwb.h) on arbitrary text
// (cut at the first NUL, as a C caller's string would be). The contract of docs/capi.md: a status
// of the table, *out NULL on every failure with a non-empty owb_last_error(), and on success a
// problem whose accessors work. The solve is not run: a plan per input would make the fuzzer
// useless (seconds per execution); the planner is covered by the property tests.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "optiwb.h"

namespace {

[[noreturn]] void Die(const char* what, int status) {
  std::fprintf(stderr, "%s (status %d: %s; last error '%s')\n", what, status,
               owb_status_string(status), owb_last_error());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string json(reinterpret_cast<const char*>(data), size);  // c_str() stops at a NUL
  owb_problem* problem = reinterpret_cast<owb_problem*>(&problem);    // must be overwritten
  const int status = owb_problem_create_from_json(
      json.c_str(), OWB_SOURCE_DIR "/scenarios/analog1_paper", &problem);
  if (status != OWB_STATUS_OK) {
    if (problem != nullptr) Die("create failed but *out is not NULL", status);
    if (status != OWB_STATUS_INVALID_INPUT && status != OWB_STATUS_OUT_OF_MEMORY)
      Die("create failed with an unexpected status", status);
    if (owb_last_error()[0] == '\0') Die("create failed without a message", status);
    return 0;
  }
  if (problem == nullptr) Die("create succeeded with a NULL problem", status);
  std::size_t count = 0;
  int s = owb_problem_waypoint_count(problem, &count);
  if (s != OWB_STATUS_OK || count < 2) Die("waypoint count", s);
  std::size_t length = 0;
  s = owb_problem_name(problem, nullptr, 0, &length);
  if (s != OWB_STATUS_OK) Die("name size query", s);
  std::string name(length + 1, '\0');
  s = owb_problem_name(problem, name.data(), name.size(), nullptr);
  if (s != OWB_STATUS_OK || name[length] != '\0') Die("name copy", s);
  owb_problem_destroy(problem);
  return 0;
}
