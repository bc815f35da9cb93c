#pragma once
// Internal to the FE library (included by its .cpp files only): the lane
// types of the kernels that evaluate several elements at once (the hex8
// one-point kernels, hex8.cpp, and the membrane, membrane.cpp), the gather of
// node vectors into lanes and the scatter of nodal forces back. Two kinds:
// through per-lane node index lists (gatherComponents, scatterComponents:
// hex8.cpp, and the membrane's scalar reference), and through a group's
// precomputed node offsets (gatherAt, scatterAt: the membrane's groups, where
// they measured faster, see membrane.cpp).
//
// A kernel's element arithmetic is written once on a lane type T: double for
// one element, or Pack (kLanes = 8 doubles, one AVX-512 register, a GCC/Clang
// vector extension) for kLanes consecutive elements in lockstep, element l of
// the group in lane l; + − * / and comparisons act lane-wise and a double
// operand is broadcast to all lanes. Pack is detail::Pack (lanes.h), the
// type of the kernels' packed reference data in hex8.h and membrane.h.
// Shuffles use __builtin_shufflevector (GCC ≥ 12, Clang).

#include <Eigen/Core>

#include "subsystems/fe/lanes.h"

#include <immintrin.h>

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

namespace catapult::fe::simd {

constexpr int kLanes = detail::kLanes;
using Pack = detail::Pack;
typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
typedef double Pair __attribute__((vector_size(2 * sizeof(double))));

template <class T>
struct LaneCount {
    static constexpr int value = 1;
};
template <>
struct LaneCount<Pack> {
    static constexpr int value = kLanes;
};

FE_SIMD_ALWAYS_INLINE double laneOf(double u, int) { return u; }
FE_SIMD_ALWAYS_INLINE double laneOf(const Pack& u, int l) { return u[l]; }

// u in the first `lanes` lanes, 0 in the others (for a double, lanes = 1: u).
FE_SIMD_ALWAYS_INLINE double firstLanes(double u, int) { return u; }
FE_SIMD_ALWAYS_INLINE Pack firstLanes(const Pack& u, int lanes) {
    const Pack index = {0, 1, 2, 3, 4, 5, 6, 7};
    return index < static_cast<double>(lanes) ? u : Pack{};
}

// The node index lists of the elements in the lanes.
template <class T>
using LaneNodes = const int* [LaneCount<T>::value];

template <std::size_t... L>
FE_SIMD_ALWAYS_INLINE Pack packOf(const double* const (&p)[kLanes], int i, std::index_sequence<L...>) {
    return Pack{p[L][i]...};
}

// Node positions (or velocities) of the lanes' elements by component,
// xs[i][a] = (x_{c[a]})ᵢ, for elements of N nodes.
template <class T, int N>
FE_SIMD_ALWAYS_INLINE void gatherComponents(const LaneNodes<T>& c, const Eigen::Vector3d* x, T (&xs)[3][N]) {
    if constexpr (std::is_same_v<T, double>) {
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            const double* p = x[c[0][a]].data();
            xs[0][a] = p[0];
            xs[1][a] = p[1];
            xs[2][a] = p[2];
        }
#if defined(__AVX512F__) && defined(__AVX512VL__)
    } else if constexpr (LaneCount<T>::value == 8) {
        // Each node as one 4-wide load (x, y, z, 0) (masked: the fourth double
        // may lie past the array), then transposed: 8 loads and 11 shuffles
        // per node instead of 24 loads and 21 shuffles value by value.
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            Quad q[8];
            #pragma GCC unroll 8
            for (int l = 0; l < 8; ++l) q[l] = (Quad)_mm256_maskz_loadu_pd(0x7, x[c[l][a]].data());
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
#endif
    } else {
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            const double* p[kLanes];
            #pragma GCC unroll 8
            for (int l = 0; l < kLanes; ++l) p[l] = x[c[l][a]].data();
            #pragma GCC unroll 3
            for (int i = 0; i < 3; ++i) xs[i][a] = packOf(p, i, std::make_index_sequence<kLanes>{});
        }
    }
}

// f_{c[a]} += fs[·][a] for the first `lanes` lanes, lane after lane (so the
// additions into a node shared by elements come in element order).
template <class T, int N>
FE_SIMD_ALWAYS_INLINE void scatterComponents(const LaneNodes<T>& c, int lanes, const T (&fs)[3][N],
                                             Eigen::Vector3d* f) {
    if constexpr (LaneCount<T>::value == 8) {
        // x and y of each lane side by side (xy[a][l % 2], doubles 2·(l / 2)
        // and 2·(l / 2) + 1) for one 2-wide addition per node.
        Pack xy[N][2];
        #pragma GCC unroll 8
        for (int a = 0; a < N; ++a) {
            xy[a][0] = __builtin_shufflevector(fs[0][a], fs[1][a], 0, 8, 2, 10, 4, 12, 6, 14);  // x0 y0 x2 y2 …
            xy[a][1] = __builtin_shufflevector(fs[0][a], fs[1][a], 1, 9, 3, 11, 5, 13, 7, 15);  // x1 y1 x3 y3 …
        }
        for (int l = 0; l < lanes; ++l) {
            #pragma GCC unroll 8
            for (int a = 0; a < N; ++a) {
                double* p = f[c[l][a]].data();
                Pair sum, add;
                std::memcpy(&sum, p, sizeof sum);
                std::memcpy(&add, reinterpret_cast<const char*>(&xy[a][l % 2]) + (l / 2) * sizeof add, sizeof add);
                sum += add;
                std::memcpy(p, &sum, sizeof sum);
                p[2] += fs[2][a][l];
            }
        }
    } else {
        for (int l = 0; l < lanes; ++l) {
            #pragma GCC unroll 8
            for (int a = 0; a < N; ++a) {
                double* p = f[c[l][a]].data();
                p[0] += laneOf(fs[0][a], l);
                p[1] += laneOf(fs[1][a], l);
                p[2] += laneOf(fs[2][a], l);
            }
        }
    }
}

// Gather and scatter through a group's precomputed node offsets (for kernels
// on Pack only): offset[a][k] = 24·(index of local node a of the element in
// lane kLoadLane[k]), the byte offset of that node in the node array. kLoadLane
// is the order in which gatherAt loads the lanes so that its shuffles leave
// them in order; it is its own inverse, so lane l's offset is
// offset[a][kLoadLane[l]].
constexpr int kLoadLane[kLanes] = {0, 1, 4, 5, 2, 3, 6, 7};

template <class D>
FE_SIMD_ALWAYS_INLINE D* atOffset(D* p, std::int64_t bytes) {
    using Byte = std::conditional_t<std::is_const_v<D>, const char, char>;
    return reinterpret_cast<D*>(reinterpret_cast<Byte*>(p) + bytes);
}

// xs[i][a] = component i of node a of every lane, from the nodes' positions
// (x: the node array as doubles). Each node is one 4-wide load (x, y, z and the
// next node's x), two lanes per register, then transposed by 7 shuffles per
// node. kGuarded: the group holds the array's last node, whose fourth double
// lies past the end, so the loads are masked to three doubles.
template <bool kGuarded, int N>
FE_SIMD_ALWAYS_INLINE void gatherAt(const std::int64_t (&offset)[N][kLanes], const double* x, Pack (&xs)[3][N]) {
#if !(defined(__AVX512F__) && defined(__AVX512VL__))
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        const double* p[kLanes];
        #pragma GCC unroll 8
        for (int l = 0; l < kLanes; ++l) p[l] = atOffset(x, offset[a][kLoadLane[l]]);
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) xs[i][a] = packOf(p, i, std::make_index_sequence<kLanes>{});
    }
#else
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        Pack A[4];  // (x y z · | x y z ·) of the lanes loaded at k and k + 4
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
            A[k] = (Pack)_mm512_insertf64x4(_mm512_castpd256_pd512(lo4), hi4, 1);
        }
        const Pack u0 = __builtin_shufflevector(A[0], A[1], 0, 8, 2, 10, 4, 12, 6, 14);  // x x z z x x z z
        const Pack u1 = __builtin_shufflevector(A[0], A[1], 1, 9, 3, 11, 5, 13, 7, 15);  // y y · · y y · ·
        const Pack u2 = __builtin_shufflevector(A[2], A[3], 0, 8, 2, 10, 4, 12, 6, 14);
        const Pack u3 = __builtin_shufflevector(A[2], A[3], 1, 9, 3, 11, 5, 13, 7, 15);
        xs[0][a] = __builtin_shufflevector(u0, u2, 0, 1, 4, 5, 8, 9, 12, 13);
        xs[1][a] = __builtin_shufflevector(u1, u3, 0, 1, 4, 5, 8, 9, 12, 13);
        xs[2][a] = __builtin_shufflevector(u0, u2, 2, 3, 6, 7, 10, 11, 14, 15);
    }
#endif
}

// A group's nodal forces held in memory for scatterAt: xy[a][h] holds x and
// y of lanes 2j + h side by side (doubles 2j, 2j + 1), z[a] the z of every lane.
template <int N>
struct ForceBuffer {
    Pack xy[N][2];
    Pack z[N];
};

template <int N>
FE_SIMD_ALWAYS_INLINE void bufferForces(const Pack (&fs)[3][N], ForceBuffer<N>& buf) {
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        buf.xy[a][0] = __builtin_shufflevector(fs[0][a], fs[1][a], 0, 8, 2, 10, 4, 12, 6, 14);  // x0 y0 x2 y2 …
        buf.xy[a][1] = __builtin_shufflevector(fs[0][a], fs[1][a], 1, 9, 3, 11, 5, 13, 7, 15);  // x1 y1 x3 y3 …
        buf.z[a] = fs[2][a];
    }
}

// f_node += force of lane l at that node, for its N nodes (f: the force array
// as doubles).
template <int N>
FE_SIMD_ALWAYS_INLINE void scatterLane(const ForceBuffer<N>& buf, const std::int64_t (&offset)[N][kLanes], int l,
                                       double* f) {
    #pragma GCC unroll 8
    for (int a = 0; a < N; ++a) {
        double* p = atOffset(f, offset[a][kLoadLane[l]]);
        Pair sum, add;
        std::memcpy(&sum, p, sizeof sum);
        std::memcpy(&add, reinterpret_cast<const char*>(&buf.xy[a][l % 2]) + (l / 2) * sizeof add, sizeof add);
        sum += add;
        std::memcpy(p, &sum, sizeof sum);
        double z;
        std::memcpy(&z, reinterpret_cast<const char*>(&buf.z[a]) + l * sizeof z, sizeof z);
        p[2] += z;
    }
}

// The buffered forces of the first `lanes` lanes added to the nodes lane after
// lane (elements sharing a node add in element order).
template <int N>
FE_SIMD_ALWAYS_INLINE void scatterAt(const ForceBuffer<N>& buf, const std::int64_t (&offset)[N][kLanes], int lanes,
                                     double* f) {
    if (lanes == kLanes) {
        #pragma GCC unroll 8
        for (int l = 0; l < kLanes; ++l) scatterLane(buf, offset, l, f);
    } else {
        for (int l = 0; l < lanes; ++l) scatterLane(buf, offset, l, f);
    }
}

}  // namespace catapult::fe::simd
