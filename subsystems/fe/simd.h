#pragma once
// Internal to the FE kernels (included by kernels_target.cpp only, once per
// target; kernels.h says why everything here lives in the target's
// namespace): the lane type of the target, the gather of node vectors into
// lanes and the scatter of nodal forces back. Two kinds: through per-lane
// node index lists (gatherComponents, scatterComponents: the hex8 kernels
// and the scalar references), and through a group's precomputed node offsets
// (gatherAt, scatterAt: the membrane's groups, where they measured faster,
// membrane.cpp).
//
// A kernel's element arithmetic is written once on a lane type T: double for
// one element, or Lane (kWidth doubles, one register of the target, a
// GCC/Clang vector extension) for kWidth elements in lockstep, element l of
// the slice in lane l; + − * / and comparisons act lane-wise and a double
// operand is broadcast to all lanes. Shuffles use __builtin_shufflevector
// (GCC ≥ 12, Clang).

#ifndef CATAPULT_FE_TARGET
#error "simd.h is compiled once per target: CATAPULT_FE_TARGET names it (kernels.h)"
#endif

#include "subsystems/fe/kernels.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

// The small helpers of the kernels must be inlined: called, they spill their
// arrays and the kernels lose about a third of their speed (hex8.cpp).
#if defined(__GNUC__)
#define FE_SIMD_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FE_SIMD_ALWAYS_INLINE inline
#endif

namespace catapult::fe::CATAPULT_FE_TARGET::simd {

// The target's width: one register of doubles.
#if defined(__AVX512F__) && defined(__AVX512VL__)
constexpr int kWidth = 8;
#elif defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
static_assert(detail::kLanes % kWidth == 0, "a stored group is a whole number of slices");

// One register of doubles; on AVX-512 the stored groups' own type, so that
// the kernels read the blocks' data in place.
#if defined(__AVX512F__) && defined(__AVX512VL__)
using Lane = detail::Pack;
#else
typedef double Lane __attribute__((vector_size(kWidth * sizeof(double))));
#endif
typedef double Pair __attribute__((vector_size(2 * sizeof(double))));

template <class T>
struct LaneCount {
    static constexpr int value = 1;
};
template <>
struct LaneCount<Lane> {
    static constexpr int value = kWidth;
};

FE_SIMD_ALWAYS_INLINE int smaller(int a, int b) { return b < a ? b : a; }

FE_SIMD_ALWAYS_INLINE double laneOf(double u, int) { return u; }
FE_SIMD_ALWAYS_INLINE double laneOf(const Lane& u, int l) { return u[l]; }

// Lane-wise std::min(a, b): a unless b < a.
FE_SIMD_ALWAYS_INLINE double minOf(double a, double b) { return b < a ? b : a; }
FE_SIMD_ALWAYS_INLINE Lane minOf(const Lane& a, const Lane& b) { return b < a ? b : a; }

template <std::size_t... L>
FE_SIMD_ALWAYS_INLINE Lane laneIndex(std::index_sequence<L...>) {
    return Lane{static_cast<double>(L)...};
}

// u in the first `lanes` lanes, 0 in the others (for a double, lanes = 1: u).
FE_SIMD_ALWAYS_INLINE double firstLanes(double u, int) { return u; }
FE_SIMD_ALWAYS_INLINE Lane firstLanes(const Lane& u, int lanes) {
    const Lane index = laneIndex(std::make_index_sequence<kWidth>{});
    return index < static_cast<double>(lanes) ? u : Lane{};
}

// Reads of a block's stored data for a slice: at(m) is lanes first_lane …
// first_lane + W − 1 of the stored 8-lane member m (W = LaneCount<T>, 1 for
// the scalar reference), loaded where the kernel uses it; on AVX-512 the
// member itself. (A copy of the slice's data made first measured 1.3 to 2.8
// times slower on avx2, the moves not optimised away: hex8_kernel.h,
// membrane_kernel.h.)
template <class T>
struct SliceOf {
    int first_lane;
    FE_SIMD_ALWAYS_INLINE T operator()(const detail::Pack& m) const {
        if constexpr (std::is_same_v<T, detail::Pack>) {
            return m;
        } else {
            T u;
            std::memcpy(&u, reinterpret_cast<const char*>(&m) + first_lane * sizeof(double), sizeof u);
            return u;
        }
    }
};

// The node index lists of the elements in the lanes.
template <class T>
using LaneNodes = const int* [LaneCount<T>::value];

template <std::size_t... L>
FE_SIMD_ALWAYS_INLINE Lane packOf(const double* const (&p)[kWidth], int i, std::index_sequence<L...>) {
    return Lane{p[L][i]...};
}

#if defined(__AVX__) && !(defined(__AVX512F__) && defined(__AVX512VL__))
// x, y and z of four nodes (p[l]: node of lane l) by component. Each node is
// one 4-wide load, masked to three doubles if the fourth may lie past the
// array, then a 4×4 transpose: 4 loads and 7 shuffles for 12 values.
template <bool kMasked>
FE_SIMD_ALWAYS_INLINE void transposeNodes(const double* const (&p)[4], Lane& x, Lane& y, Lane& z) {
    Lane r[4];
    #pragma GCC unroll 4
    for (int l = 0; l < 4; ++l) {
        if constexpr (kMasked)
            r[l] = (Lane)_mm256_maskload_pd(p[l], _mm256_set_epi64x(0, -1, -1, -1));
        else
            r[l] = (Lane)_mm256_loadu_pd(p[l]);
    }
    const Lane t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6);  // x0 x1 z0 z1
    const Lane t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);  // y0 y1 · ·
    const Lane t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6);  // x2 x3 z2 z3
    const Lane t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);  // y2 y3 · ·
    x = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    y = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    z = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
}
#endif

// Node positions (or velocities) of the lanes' elements by component,
// xs[i][a] = (x_{c[a]})ᵢ, for elements of N nodes (x: 3 doubles per node).
template <class T, int N>
FE_SIMD_ALWAYS_INLINE void gatherComponents(const LaneNodes<T>& c, const double* x, T (&xs)[3][N]) {
    if constexpr (std::is_same_v<T, double>) {
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            const double* p = x + 3 * c[0][a];
            xs[0][a] = p[0];
            xs[1][a] = p[1];
            xs[2][a] = p[2];
        }
    } else {
#if defined(__AVX512F__) && defined(__AVX512VL__)
        // Each node as one 4-wide load (x, y, z, 0) (masked: the fourth double
        // may lie past the array), then transposed: 8 loads and 11 shuffles
        // per node instead of 24 loads and 21 shuffles value by value.
        typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            Quad q[8];
            #pragma GCC unroll 8
            for (int l = 0; l < 8; ++l) q[l] = (Quad)_mm256_maskz_loadu_pd(0x7, x + 3 * c[l][a]);
            T A[4];  // lanes l and l + 4
            #pragma GCC unroll 4
            for (int l = 0; l < 4; ++l) A[l] = __builtin_shufflevector(q[l], q[l + 4], 0, 1, 2, 3, 4, 5, 6, 7);
            const T u0 = __builtin_shufflevector(A[0], A[1], 0, 8, 2, 10, 4, 12, 6, 14);  // x0 x1 z0 z1 x4 x5 z4 z5
            const T u1 = __builtin_shufflevector(A[0], A[1], 1, 9, 3, 11, 5, 13, 7, 15);  // y0 y1 0 0 y4 y5 0 0
            const T u2 = __builtin_shufflevector(A[2], A[3], 0, 8, 2, 10, 4, 12, 6, 14);  // x2 x3 z2 z3 x6 x7 z6 z7
            const T u3 = __builtin_shufflevector(A[2], A[3], 1, 9, 3, 11, 5, 13, 7, 15);  // y2 y3 0 0 y6 y7 0 0
            xs[0][a] = __builtin_shufflevector(u0, u2, 0, 1, 8, 9, 4, 5, 12, 13);
            xs[1][a] = __builtin_shufflevector(u1, u3, 0, 1, 8, 9, 4, 5, 12, 13);
            xs[2][a] = __builtin_shufflevector(u0, u2, 2, 3, 10, 11, 6, 7, 14, 15);
        }
#elif defined(__AVX__)
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            const double* p[4] = {x + 3 * c[0][a], x + 3 * c[1][a], x + 3 * c[2][a], x + 3 * c[3][a]};
            transposeNodes<true>(p, xs[0][a], xs[1][a], xs[2][a]);
        }
#else
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            const double* p[kWidth];
            #pragma GCC unroll 8
            for (int l = 0; l < kWidth; ++l) p[l] = x + 3 * c[l][a];
            #pragma GCC unroll 3
            for (int i = 0; i < 3; ++i) xs[i][a] = packOf(p, i, std::make_index_sequence<kWidth>{});
        }
#endif
    }
}

// x and y of the lanes 2j + H side by side (doubles 2j and 2j + 1), for one
// 2-wide addition per node and lane.
template <int H, std::size_t... J>
FE_SIMD_ALWAYS_INLINE Lane interleavedPairs(const Lane& x, const Lane& y, std::index_sequence<J...>) {
    return __builtin_shufflevector(x, y, (J % 2 == 0 ? 2 * (J / 2) + H : kWidth + 2 * (J / 2) + H)...);
}

// p[0..1] += the pair of lane l in xy (xy[l % 2], doubles 2·(l / 2) and
// 2·(l / 2) + 1), p[2] += z.
FE_SIMD_ALWAYS_INLINE void addPairAndZ(double* p, const Lane (&xy)[2], int l, double z) {
    Pair sum, add;
    std::memcpy(&sum, p, sizeof sum);
    std::memcpy(&add, reinterpret_cast<const char*>(&xy[l % 2]) + (l / 2) * sizeof add, sizeof add);
    sum += add;
    std::memcpy(p, &sum, sizeof sum);
    p[2] += z;
}

// f_{c[a]} += fs[·][a] for the first `lanes` lanes, lane after lane (so the
// additions into a node shared by elements come in element order).
template <class T, int N>
FE_SIMD_ALWAYS_INLINE void scatterComponents(const LaneNodes<T>& c, int lanes, const T (&fs)[3][N], double* f) {
    if constexpr (std::is_same_v<T, double>) {
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            double* p = f + 3 * c[0][a];
            p[0] += fs[0][a];
            p[1] += fs[1][a];
            p[2] += fs[2][a];
        }
    } else {
        Lane xy[N][2];
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            xy[a][0] = interleavedPairs<0>(fs[0][a], fs[1][a], std::make_index_sequence<kWidth>{});
            xy[a][1] = interleavedPairs<1>(fs[0][a], fs[1][a], std::make_index_sequence<kWidth>{});
        }
        for (int l = 0; l < lanes; ++l) {
            #pragma GCC unroll 8
            for (int a = 0; a < N; ++a) addPairAndZ(f + 3 * c[l][a], xy[a], l, fs[2][a][l]);
        }
    }
}

template <class D>
FE_SIMD_ALWAYS_INLINE D* atOffset(D* p, std::int64_t bytes) {
    using Byte = std::conditional_t<std::is_const_v<D>, const char, char>;
    return reinterpret_cast<D*>(reinterpret_cast<Byte*>(p) + bytes);
}

// Gather and scatter through a group's precomputed node offsets
// (detail::MembraneGroupNodes): offset[a][k] = 24·(index of local node a of
// the element in lane detail::kLoadLane[k]), so lane l's offset is
// offset[a][kLoadLane[l]]. A slice is lanes first_lane … first_lane + W − 1.
//
// xs[i][a] = component i of node a of every lane of the slice, from the
// nodes' positions (x: the node array as doubles). kGuarded: the group holds
// the array's last node, whose fourth double lies past the end, so the 4-wide
// loads are masked to three doubles.
template <bool kGuarded, int N>
FE_SIMD_ALWAYS_INLINE void gatherAt(const std::int64_t (&offset)[N][detail::kLanes], int first_lane, const double* x,
                                    Lane (&xs)[3][N]) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // Each node is one 4-wide load (x, y, z and the next node's x), two lanes
    // per register, then transposed by 7 shuffles per node (the load order
    // kLoadLane leaves the lanes in order).
    (void)first_lane;
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        Lane A[4];  // (x y z · | x y z ·) of the lanes loaded at k and k + 4
        #pragma GCC unroll 4
        for (int k = 0; k < 4; ++k) {
            const double* lo = atOffset(x, offset[a][k]);
            const double* hi = atOffset(x, offset[a][k + 4]);
            __m256d lo4, hi4;
            if constexpr (kGuarded) {
                lo4 = _mm256_maskz_loadu_pd(0x7, lo);
                hi4 = _mm256_maskz_loadu_pd(0x7, hi);
            } else {
                lo4 = _mm256_loadu_pd(lo);
                hi4 = _mm256_loadu_pd(hi);
            }
            A[k] = (Lane)_mm512_insertf64x4(_mm512_castpd256_pd512(lo4), hi4, 1);
        }
        const Lane u0 = __builtin_shufflevector(A[0], A[1], 0, 8, 2, 10, 4, 12, 6, 14);  // x x z z x x z z
        const Lane u1 = __builtin_shufflevector(A[0], A[1], 1, 9, 3, 11, 5, 13, 7, 15);  // y y · · y y · ·
        const Lane u2 = __builtin_shufflevector(A[2], A[3], 0, 8, 2, 10, 4, 12, 6, 14);
        const Lane u3 = __builtin_shufflevector(A[2], A[3], 1, 9, 3, 11, 5, 13, 7, 15);
        xs[0][a] = __builtin_shufflevector(u0, u2, 0, 1, 4, 5, 8, 9, 12, 13);
        xs[1][a] = __builtin_shufflevector(u1, u3, 0, 1, 4, 5, 8, 9, 12, 13);
        xs[2][a] = __builtin_shufflevector(u0, u2, 2, 3, 6, 7, 10, 11, 14, 15);
    }
#else
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        const double* p[kWidth];
        #pragma GCC unroll 8
        for (int l = 0; l < kWidth; ++l) p[l] = atOffset(x, offset[a][detail::kLoadLane[first_lane + l]]);
#if defined(__AVX__)
        transposeNodes<kGuarded>(p, xs[0][a], xs[1][a], xs[2][a]);
#else
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) xs[i][a] = packOf(p, i, std::make_index_sequence<kWidth>{});
#endif
    }
#endif
}

// A slice's nodal forces held in memory for scatterAt: xy[a][h] holds x and
// y of lanes 2j + h side by side (doubles 2j, 2j + 1), z[a] the z of every lane.
template <int N>
struct ForceBuffer {
    Lane xy[N][2];
    Lane z[N];
};

template <int N>
FE_SIMD_ALWAYS_INLINE void bufferForces(const Lane (&fs)[3][N], ForceBuffer<N>& buf) {
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        buf.xy[a][0] = interleavedPairs<0>(fs[0][a], fs[1][a], std::make_index_sequence<kWidth>{});
        buf.xy[a][1] = interleavedPairs<1>(fs[0][a], fs[1][a], std::make_index_sequence<kWidth>{});
        buf.z[a] = fs[2][a];
    }
}

// f_node += force of lane l of the slice from first_lane on at that node,
// for its N nodes (f: the force array as doubles).
template <int N>
FE_SIMD_ALWAYS_INLINE void scatterLane(const ForceBuffer<N>& buf, const std::int64_t (&offset)[N][detail::kLanes],
                                       int first_lane, int l, double* f) {
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a)
        addPairAndZ(atOffset(f, offset[a][detail::kLoadLane[first_lane + l]]), buf.xy[a], l, buf.z[a][l]);
}

// The buffered forces of the first `lanes` lanes of the slice added to the
// nodes lane after lane (elements sharing a node add in element order).
template <int N>
FE_SIMD_ALWAYS_INLINE void scatterAt(const ForceBuffer<N>& buf, const std::int64_t (&offset)[N][detail::kLanes],
                                     int first_lane, int lanes, double* f) {
    if (lanes == kWidth) {
        #pragma GCC unroll 8
        for (int l = 0; l < kWidth; ++l) scatterLane(buf, offset, first_lane, l, f);
    } else {
        for (int l = 0; l < lanes; ++l) scatterLane(buf, offset, first_lane, l, f);
    }
}

}  // namespace catapult::fe::CATAPULT_FE_TARGET::simd
