// Peak heap bytes of a benchmark run: the binary that includes memory_counter.cpp replaces the
// global operator new/delete with counting versions (thread-safe, a few ns per call).
#pragma once

#include <cstdint>

namespace owb::bench {

/// Resets the peak to the bytes live now.
void ResetPeak();
/// Peak live heap bytes since the last reset, minus the bytes live at that reset.
std::int64_t PeakBytesSinceReset();

}  // namespace owb::bench
