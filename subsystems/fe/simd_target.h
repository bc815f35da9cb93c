#pragma once
/// What the FE kernels run on: the instruction set their 8-double lanes
/// (lanes.h) were compiled for, and the processor the program runs on, for a
/// run's summary and the benchmarks (a figure means little without them).

#include <string>

namespace catapult::fe {

/// The widest vector instruction set the FE library was compiled for, as a
/// short name: "AVX-512", "AVX2", "AVX", "SSE2", "NEON" or "scalar". An
/// 8-double lane is one register on AVX-512, two on AVX2 and AVX, four on
/// SSE2 and NEON.
const char* simdTarget();

/// The processor's model name as the operating system reports it (Linux:
/// /proc/cpuinfo's "model name", or on ARM its "CPU implementer" and "CPU
/// part"), with the number of logical processors; "unknown" where it says
/// nothing.
std::string cpuModel();

}  // namespace catapult::fe
