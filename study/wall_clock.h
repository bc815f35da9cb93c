#pragma once
/// Wall time of the phases of a run (the summary's *_wall_time_s keys).
#include <chrono>

namespace catapult {

using WallClock = std::chrono::steady_clock;

/// Seconds of wall time since t0.
inline double secondsSince(WallClock::time_point t0) {
    return std::chrono::duration<double>(WallClock::now() - t0).count();
}

}  // namespace catapult
