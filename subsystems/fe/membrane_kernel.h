#pragma once
// Internal to the FE kernels (included by kernels_target.cpp only, once per
// target, in the target's namespace: kernels.h): the arithmetic of the
// membrane quads (membrane.h states the element, membrane.cpp derives the
// quadratic form), written once on a lane type T, double for one quad or
// simd::Lane for a slice of W quads in lockstep, quad first + l in lane l. A
// slice gathers its nodes' positions into lanes, xs[i][a] = component i of
// local node a in every lane, and its forces are added to the nodes lane
// after lane, so that quads sharing a node add in element order, as in the
// scalar instantiation (T = double, quad by quad from the connectivity:
// detail::membraneReference, the tests' reference). The additions of a
// slice wait in a buffer until the next slice is computed, so that the
// processor overlaps the two. The lanes past the end of the block repeat the
// last quad, are computed, and are left out of the energy (firstLanes) and of
// the forces (only the real lanes are scattered).

//
// Per quad (nodes 1–4): b₁ = (x₃ − x₁) + (x₂ − x₄), b₂ = (x₃ − x₁) − (x₂ − x₄),
// b₃ = (x₁ + x₃) − (x₂ + x₄), q = (δ₁₁, δ₂₂, δ₃₃, 2δ₁₂, 2δ₁₃, 2δ₂₃),
// δ_ij = b_i·b_j − B_i·B_j, m = K·q, U = ¼·q·m. Since ∂U/∂q = ½·m and
// ∂δ_ij/∂b_i = b_j (2b_i for i = j), ∂U/∂b₁ = m₀·b₁ + m₃·b₂ + m₄·b₃,
// ∂U/∂b₂ = m₃·b₁ + m₁·b₂ + m₅·b₃, ∂U/∂b₃ = m₄·b₁ + m₅·b₂ + m₂·b₃, and
// f_a = ξ_a·∂U/∂b₁ + η_a·∂U/∂b₂ + ξ_a·η_a·∂U/∂b₃: about 230 floating-point
// operations per quad (a multiply-add counted as two; scripts/kernel_flops.py
// counts them in the compiled code), the Gauss sum folded into K at
// construction.
// Measured (bench_fe BM_MembraneInternalForces, BM_MembraneStrainEnergy: the
// default tyre's 768 fabric quads, inflated and irregularly deformed, the
// force benchmark zeroing its force array every evaluation; ns per quad,
// medians of 5 repetitions, -O2, AMD EPYC with AVX-512, 2 shared cores):
// forces / energy only 6.4 / 2.5 on avx512, 8.6 / 3.5 on avx2, 16.1 / 7.3 on
// sse2. Alternatives, in alternating runs: on avx2 the slice's data copied
// into a structure of 4-wide lanes before the kernel instead of read where
// it is used (simd::SliceOf), 12.9 / 9.5 (its 54 moves per slice were not
// optimised away); with -march=native for every file (before the targets),
// 7.5 / 2.85; on AVX-512 hex8's gather and scatter (per-lane index lists,
// masked 4-wide loads, forces added straight from the registers) 9.5 / 3.7;
// AVX-512 gather instructions instead of the 4-wide loads, the gather alone
// 2.0 instead of 1.7; a masked 3-wide read-modify-write per node instead of
// 2-wide + 1, 37 % slower; the scalar kernel this replaced (one quad at a
// time, its four Gauss points 4-wide) 21.9 / 7.55.

#include "subsystems/fe/simd.h"

namespace catapult::fe::CATAPULT_FE_TARGET {

// Index of K_pq (p ≤ q) in MembraneKernelData::stiffness.
constexpr int stiffnessIndex(int p, int q) { return p * 6 - p * (p - 1) / 2 + (q - p); }

// u·v − ref, as one chain of multiply-adds.
template <class T>
FE_SIMD_ALWAYS_INLINE T deltaOf(const T (&u)[3], const T (&v)[3], const T& ref) {
    return u[0] * v[0] + (u[1] * v[1] + (u[2] * v[2] - ref));
}

// The lanes' strain energies (returned, J) from their node positions xs;
// with kForces also their nodal forces fs = ∂U/∂x.
template <bool kForces, class T>
FE_SIMD_ALWAYS_INLINE T quadKernel(const detail::MembraneKernelData<detail::Pack>& k, simd::SliceOf<T> at,
                                   const T (&xs)[3][4], T (&fs)[3][4]) {
    T b[3][3];  // b[j][i]: component i of b_{j+1}
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T p = xs[i][2] - xs[i][0], r = xs[i][1] - xs[i][3];
        b[0][i] = p + r;
        b[1][i] = p - r;
        b[2][i] = (xs[i][0] + xs[i][2]) - (xs[i][1] + xs[i][3]);
    }
    T q[6];
    q[0] = deltaOf(b[0], b[0], at(k.ref_dot[0]));
    q[1] = deltaOf(b[1], b[1], at(k.ref_dot[1]));
    q[2] = deltaOf(b[2], b[2], at(k.ref_dot[2]));
    q[3] = 2.0 * deltaOf(b[0], b[1], at(k.ref_dot[3]));
    q[4] = 2.0 * deltaOf(b[0], b[2], at(k.ref_dot[4]));
    q[5] = 2.0 * deltaOf(b[1], b[2], at(k.ref_dot[5]));
    T m[6];
    #pragma GCC unroll 6
    for (int p = 0; p < 6; ++p) {
        T sum = at(k.stiffness[stiffnessIndex(0, p)]) * q[0];
        #pragma GCC unroll 6
        for (int r = 1; r < 6; ++r)
            sum += at(k.stiffness[r < p ? stiffnessIndex(r, p) : stiffnessIndex(p, r)]) * q[r];
        m[p] = sum;
    }
    const T U = 0.25 * (q[0] * m[0] + q[1] * m[1] + q[2] * m[2] + q[3] * m[3] + q[4] * m[4] + q[5] * m[5]);
    if constexpr (kForces) {
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) {
            const T A = m[0] * b[0][i] + m[3] * b[1][i] + m[4] * b[2][i];  // ∂U/∂b₁
            const T B = m[3] * b[0][i] + m[1] * b[1][i] + m[5] * b[2][i];  // ∂U/∂b₂
            const T C = m[4] * b[0][i] + m[5] * b[1][i] + m[2] * b[2][i];  // ∂U/∂b₃
            const T ApB = A + B, AmB = A - B;
            fs[i][0] = C - ApB;
            fs[i][1] = AmB - C;
            fs[i][2] = ApB + C;
            fs[i][3] = -(AmB + C);
        }
    }
    return U;
}

// Energy (and, with kForces, forces into job.f) of all quads, in slices of
// the target's width (the stored groups of kLanes cut into kLanes/W slices).
// Software pipelined: a slice's forces wait in a buffer and are added to the
// nodes after the next slice is computed, which the processor overlaps with
// that computation (the order of the additions is unchanged).
template <bool kForces>
double quadPass(const detail::MembraneJob& job) {
    using simd::Lane;
    constexpr int kW = simd::kWidth;
    const int n = job.quads;
    if (n == 0) return 0.0;
    simd::ForceBuffer<4> buffer;
    const detail::MembraneGroupNodes* pending = nullptr;  // the buffered slice's group
    int pending_lane = 0;
    Lane U{};
    for (int first = 0; first < n; first += kW) {
        const int b = first / detail::kLanes, lane = first % detail::kLanes;
        const detail::MembraneGroupNodes& g = job.nodes[b];
        Lane xs[3][4];
        if (g.guarded)
            simd::gatherAt<true>(g.offset, lane, job.x, xs);
        else
            simd::gatherAt<false>(g.offset, lane, job.x, xs);
        Lane fs[3][4];
        U += simd::firstLanes(quadKernel<kForces>(job.data[b], simd::SliceOf<Lane>{lane}, xs, fs),
                              simd::smaller(kW, n - first));
        if constexpr (kForces) {
            if (pending) simd::scatterAt(buffer, pending->offset, pending_lane, kW, job.f);
            simd::bufferForces(fs, buffer);
            pending = &g;
            pending_lane = lane;
        }
    }
    if constexpr (kForces) {
        const int last = (n - 1) / kW * kW;
        simd::scatterAt(buffer, pending->offset, pending_lane, n - last, job.f);
    }
    double sum = 0.0;
    for (int l = 0; l < kW; ++l) sum += U[l];
    return sum;
}

// Quad by quad through the scalar instantiation (the node indices from the
// connectivity, not the groups' offsets).
template <bool kForces>
double quadPassScalar(const detail::MembraneJob& job) {
    double U = 0.0;
    for (int e = 0; e < job.quads; ++e) {
        const int* c[1] = {job.conn + 4 * e};
        double xs[3][4];
        simd::gatherComponents(c, job.x, xs);
        double fs[3][4];
        U += quadKernel<kForces>(job.data[e / detail::kLanes], simd::SliceOf<double>{e % detail::kLanes}, xs, fs);
        if constexpr (kForces) simd::scatterComponents(c, 1, fs, job.f);
    }
    return U;
}

}  // namespace catapult::fe::CATAPULT_FE_TARGET
