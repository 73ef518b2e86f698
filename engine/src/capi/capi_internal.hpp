// Shared by the extern "C" shims of optiwb.h: the handle structs, the thread-local last error,
// the catch-all guard every entry point runs in, and the copy protocol of the header comment.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>

#include "optiwb.h"
#include "problem/problem.hpp"
#include "problem/result.hpp"

struct owb_problem {
  owb::Problem problem;
};

struct owb_result {
  owb::PlanResult result;
  // The JSON text is built on the first request; results are readable from several threads.
  mutable std::once_flag json_once;
  mutable std::string json;
};

namespace owb::capi {

/// Sets the calling thread's last error and returns `status` (never throws).
int Fail(int status, const char* message) noexcept;
int Fail(int status, const std::string& message) noexcept;
/// Sets the last error to "" (never throws).
void ClearError() noexcept;

/// Runs `body` (returning an owb_status) with the last error cleared first; turns every
/// exception into OWB_STATUS_OUT_OF_MEMORY or OWB_STATUS_INTERNAL_ERROR.
template <class Body>
int Guarded(const char* function, Body&& body) noexcept {
  try {
    ClearError();
    return body();
  } catch (const std::bad_alloc&) {
    return Fail(OWB_STATUS_OUT_OF_MEMORY, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return Fail(OWB_STATUS_INTERNAL_ERROR, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    return Fail(OWB_STATUS_INTERNAL_ERROR, std::string(function) + ": internal error");
  }
}

/// OWB_STATUS_NULL_ARGUMENT naming the argument, e.g. "owb_solve: problem is NULL".
int NullArgument(const char* function, const char* argument) noexcept;

/// OWB_STATUS_STRUCT_SIZE unless struct_size == expected (struct_size of a caller's struct).
int CheckStructSize(const char* function, const char* type, std::size_t struct_size,
                    std::size_t expected) noexcept;

/// The copy protocol for strings: *length = text.size(); buffer NULL with capacity 0 is a size
/// query; capacity < size + 1 is OWB_STATUS_BUFFER_TOO_SMALL and writes nothing.
int CopyText(const char* function, const std::string& text, char* buffer, std::size_t capacity,
             std::size_t* length);

/// The checks of the copy protocol: buffer NULL is a size query (needs the count pointer and
/// capacity 0); otherwise capacity must reach `needed`.
int CheckCopy(const char* function, std::size_t needed, bool has_buffer, std::size_t capacity,
              bool has_count) noexcept;

/// The same protocol for `n` elements written by `fill(values)`.
template <class T, class Fill>
int CopyArray(const char* function, std::size_t n, T* values, std::size_t capacity,
              std::size_t* count, Fill&& fill) {
  if (count != nullptr) *count = n;
  const int s = CheckCopy(function, n, values != nullptr, capacity, count != nullptr);
  if (s == OWB_STATUS_OK && values != nullptr) fill(values);
  return s;
}

}  // namespace owb::capi
