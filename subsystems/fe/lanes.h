#pragma once
// The lane type of the FE kernels that evaluate several elements at once
// (the hex8 one-point kernels, the membranes) and the group of their stored
// data: kLanes doubles in one GCC/Clang vector (one AVX-512 register),
// element l of a group in lane l. Targets narrower than 8 run a group in
// slices (kernels.h). The lane helpers are in simd.h.

namespace catapult::fe::detail {

constexpr int kLanes = 8;
// GCC aligns a vector type to the widest register the compile flags allow
// (this one to 16 bytes without AVX, 32 with AVX2, 64 with AVX-512), so the
// structures that hold Packs are aligned to their lane type's size
// (kernels.h): the targets' kernels, compiled with different flags, must
// agree on the layout of the blocks' data.
typedef double Pack __attribute__((vector_size(sizeof(double) * kLanes)));

}  // namespace catapult::fe::detail
