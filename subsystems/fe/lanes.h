#pragma once
// The lane type of the FE kernels that evaluate several elements at once
// (the hex8 one-point kernels, the membranes): kLanes doubles in one GCC/Clang
// vector (one AVX-512 register), element l of a group in lane l. 8 lanes
// measured faster than 4 (hex8.cpp). The lane helpers are in simd.h.

namespace catapult::fe::detail {

constexpr int kLanes = 8;
typedef double Pack __attribute__((vector_size(sizeof(double) * kLanes)));

}  // namespace catapult::fe::detail
