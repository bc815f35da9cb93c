#pragma once
/// What the FE kernels run on: the SIMD target chosen at run time among those
/// the build compiled (kernels.h), and the processor the program runs on, for
/// a run's summary and the benchmarks (a figure means little without them).
///
/// Targets, widest first: "avx512" (x86-64-v4: AVX-512 F/VL/DQ/BW, 8 doubles
/// a register), "avx2" (x86-64-v3: AVX2 and FMA, 4 doubles), "sse2" (any
/// x86-64, 2 doubles), "neon" (ARM64, 2 doubles), "generic" (any other
/// processor, the compiler's own lowering of 2-double vectors). An x86-64
/// build compiles the first three, an ARM64 build neon, any other generic.

#include <string>
#include <vector>

namespace catapult::fe {

/// The target the FE kernels run on. Chosen at the first call (or the first
/// kernel evaluation): the environment variable CATAPULT_SIMD if it is set and
/// not empty, else the widest target of the build that this processor runs.
/// Throws std::invalid_argument (simdTargetError) if CATAPULT_SIMD names no
/// target of the build or one this processor cannot run.
std::string simdTarget();

/// The build's targets that this processor runs, widest first.
std::vector<std::string> simdTargets();

/// The kernels run on `name` from now on (tests and benchmarks compare the
/// targets; the program takes CATAPULT_SIMD). Throws std::invalid_argument,
/// as simdTarget does, for a target the build lacks or the processor cannot run.
void useSimdTarget(const std::string& name);

/// The number of doubles one kernel register holds on the target in use.
int simdLanes();

/// The processor's model name as the operating system reports it (Linux:
/// /proc/cpuinfo's "model name", or on ARM its "CPU implementer" and "CPU
/// part"), with the number of logical processors; "unknown" where it says
/// nothing.
std::string cpuModel();

}  // namespace catapult::fe
