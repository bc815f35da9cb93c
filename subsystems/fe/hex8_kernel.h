#pragma once
// Internal to the FE kernels (included by kernels_target.cpp only, once per
// target, in the target's namespace: kernels.h): the arithmetic of the hex8
// one-point elements (hex8.h states the scheme), written once on a lane type
// T, double for one element or simd::Lane for a slice of W elements in
// lockstep, element first + l in lane l; + − * / and comparisons act
// lane-wise and a double operand is broadcast to all lanes. A slice gathers
// the positions (and velocities) of its elements' nodes into lanes,
// xs[i][a] = component i of local node a in every lane, and adds its forces
// to the nodes lane after lane, so that elements sharing a node add in
// element order, as in the scalar instantiation (T = double, element by
// element: detail::hex8Reference, the tests' reference). The lanes past the
// end of the block repeat the last element; they are computed and left out
// of the energy, the smallest det F and the forces.

//
// Measured (bench_fe: 4000 distorted, deformed elements; ns per element for
// internal forces, damping, both in one pass; medians of 5 repetitions, -O2,
// AMD EPYC with AVX-512, 2 shared cores): 30, 33.5, 53 on avx512 (8 lanes);
// 46.5, 55, 84 on avx2 (4 lanes); 88, 99, 204 on sse2 (2 lanes). Both in one
// pass are about 2090 floating-point operations per element (a multiply-add
// counted as two; scripts/kernel_flops.py counts them in the compiled code).
// On avx2, with 16 vector registers against AVX-512's 32, about a third of
// the instructions move spilled values to and from the stack; compile
// options do not change it (-O3, -fschedule-insns -fsched-pressure, tuning
// for Zen 3 or Haswell: 84–97; Clang 81.5; 8 lanes in two registers each,
// with this gather, 195; the damping before the elastic forces, or the
// corner det F right after the gather, the same or worse). Before the
// targets, with -march=native for every file: 28.5, 30, 50, and built for
// x86-64-v3, 59, 71, 128 (8 lanes in two registers each, the lanes gathered
// value by value). Alternatives, in alternating runs: a copy of the
// slice's data into a structure of its lanes before the kernel, instead of
// reading the data where it is used (simd::SliceOf), 129 and 71 for the first
// two on avx2; on AVX-512 the lanes built and taken apart value by value
// instead of the transposing gather and the interleaved scatter (simd.h),
// 29.5, 32, 59.5, and 4 lanes instead of 8, 33.5, 37, 66; the scalar kernels
// on per-element arrays, 114, 136, 226.

#include "subsystems/fe/simd.h"

namespace catapult::fe::CATAPULT_FE_TARGET {

using detail::Hex8OnePointData;
using detail::MooneyRivlinConstants;
using simd::gatherComponents;
using simd::LaneCount;
using simd::laneOf;
using simd::LaneNodes;
using simd::SliceOf;
using simd::minOf;
using simd::scatterComponents;
using simd::smaller;

// Hourglass energy of one element and its gradient, from the mode amplitudes
// Q̃_α (reference, in the element's axes, Qt[i][α] its component i; α = 0, 1,
// 2 the modes ξ₀ξ₁, ξ₁ξ₂, ξ₂ξ₀, α = 3 the mode ξ₀ξ₁ξ₂), the inverse half lengths r and the element's
// coefficients (V₀/6)·E/(1 − ν²), (V₀/6)·G, (V₀/18)·E. The header states the
// strain groups; grad receives ∂U/∂Q̃_α. Quadratic in Q̃, so grad is also K̃·Q̃
// (used with rates for the damping).
template <class T>
FE_SIMD_ALWAYS_INLINE T hourglassEnergy(const T (&Qt)[3][4], const T (&r)[3], double nu, const T& c_normal,
                                     const T& c_shear, const T& c_twist, T (&grad)[3][4]) {
    T U{};
    T shear[3];  // 2·c_shear·γ of the shear varying along ξ_t
    #pragma GCC unroll 8
    for (int t = 0; t < 3; ++t) {
        const int tp = (t + 1) % 3;
        const int tm = (t + 2) % 3;
        // Normal strains varying along ξ_t, coupled by ν in plane stress across t.
        const T e1 = Qt[tp][t] * r[tp];
        const T e2 = Qt[tm][tm] * r[tm];
        U += c_normal * (e1 * e1 + 2.0 * nu * e1 * e2 + e2 * e2);
        grad[tp][t] = 2.0 * c_normal * (e1 + nu * e2) * r[tp];
        grad[tm][tm] = 2.0 * c_normal * (e2 + nu * e1) * r[tm];
        // Shear γ between the two other axes, varying along ξ_t (torsion, warping).
        const T g = Qt[tp][tm] * r[tm] + Qt[tm][t] * r[tp];
        U += c_shear * g * g;
        shear[t] = 2.0 * c_shear * g;
        // Mode ξ₀ξ₁ξ₂: normal strain along t varying as the product of the others.
        const T e3 = Qt[t][3] * r[t];
        U += c_twist * e3 * e3;
        grad[t][3] = 2.0 * c_twist * e3 * r[t];
    }
    // Each shear strain holds two mode components: ∂γ_t/∂Q̃[tp][tm] = r[tm] and,
    // from t' = tm (whose [t'+2][t'] is [tp][tm]), ∂γ_tm/∂Q̃[tp][tm] = r[t].
    #pragma GCC unroll 8
    for (int t = 0; t < 3; ++t) {
        const int tp = (t + 1) % 3;
        const int tm = (t + 2) % 3;
        grad[tp][tm] = shear[t] * r[tm] + shear[tm] * r[t];
    }
    return U;
}

// F = Σₐ xₐ ⊗ Bₐ (B: the stored mean gradients, read for the slice).
template <class T>
FE_SIMD_ALWAYS_INLINE void meanGradient(const T (&xs)[3][8], const detail::Pack (&B)[3][8], SliceOf<T> at,
                                        T (&F)[3][3]) {
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) {
            T s = xs[i][0] * at(B[j][0]);
            #pragma GCC unroll 8
            for (int a = 1; a < 8; ++a) s += xs[i][a] * at(B[j][a]);
            F[i][j] = s;
        }
}

// The element axes R of the slice (R(i, j) = R[i][j]).
template <class T>
FE_SIMD_ALWAYS_INLINE void frameOf(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at, T (&R)[3][3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) R[i][j] = at(el.frame[i][j]);
}

// The inverse half lengths 1/aᵢ of the slice.
template <class T>
FE_SIMD_ALWAYS_INLINE void inverseHalfLengthsOf(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at,
                                                T (&r)[3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) r[i] = at(el.inv_half[i]);
}

// Mode vectors are stored by component, u[i][α] (α the mode).

// ⅛Σₐ h_αa·xₐ for the four hourglass signs, by sums and differences along the
// element's directions (18 additions per component instead of 28).
template <class T>
FE_SIMD_ALWAYS_INLINE void hourglassSums(const T (&xs)[3][8], T (&hx)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T(&y)[8] = xs[i];
        // Differences and sums along ξ of the pairs (0,1), (3,2), (4,5), (7,6).
        const T d0 = y[1] - y[0], d1 = y[2] - y[3], d2 = y[5] - y[4], d3 = y[6] - y[7];
        const T s0 = y[1] + y[0], s1 = y[2] + y[3], s2 = y[5] + y[4], s3 = y[6] + y[7];
        const T d_eta_lo = d1 - d0, d_eta_hi = d3 - d2;
        hx[i][0] = 0.125 * (d_eta_lo + d_eta_hi);    // ξη
        hx[i][1] = 0.125 * ((s3 - s2) - (s1 - s0));  // ηζ
        hx[i][2] = 0.125 * ((d2 + d3) - (d0 + d1));  // ζξ
        hx[i][3] = 0.125 * (d_eta_hi - d_eta_lo);    // ξηζ
    }
}

// out_α = A·u_α.
template <class T>
FE_SIMD_ALWAYS_INLINE void multiply(const T (&A)[3][3], const T (&u)[3][4], T (&out)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha)
            out[i][alpha] = A[i][0] * u[0][alpha] + A[i][1] * u[1][alpha] + A[i][2] * u[2][alpha];
}

// out_α = Aᵀ·u_α.
template <class T>
FE_SIMD_ALWAYS_INLINE void multiplyTransposed(const T (&A)[3][3], const T (&u)[3][4], T (&out)[3][4]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha)
            out[i][alpha] = A[0][i] * u[0][alpha] + A[1][i] * u[1][alpha] + A[2][i] * u[2][alpha];
}

// A = Rᵀ·F⁻¹.
template <class T>
FE_SIMD_ALWAYS_INLINE void frameTimesInverse(const T (&R)[3][3], const T (&F_inv)[3][3], T (&A)[3][3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) A[i][j] = R[0][i] * F_inv[0][j] + R[1][i] * F_inv[1][j] + R[2][i] * F_inv[2][j];
}

// M −= Σ_α w_α ⊗ z_α.
template <class T>
FE_SIMD_ALWAYS_INLINE void subtractOuterProducts(const T (&w)[3][4], const T (&z)[3][4], T (&M)[3][3]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
            M[i][j] = M[i][j] - w[i][0] * z[j][0] - w[i][1] * z[j][1] - w[i][2] * z[j][2] - w[i][3] * z[j][3];
}

// cof F (columns f₁×f₂, f₂×f₀, f₀×f₁ of the columns fᵢ of F), det F, F⁻¹ = cofᵀ/det F.
template <class T>
FE_SIMD_ALWAYS_INLINE T inverseOf(const T (&F)[3][3], T (&F_inv)[3][3]) {
    T cof[3][3];
    #pragma GCC unroll 8
    for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        cof[0][j] = F[1][j1] * F[2][j2] - F[2][j1] * F[1][j2];
        cof[1][j] = F[2][j1] * F[0][j2] - F[0][j1] * F[2][j2];
        cof[2][j] = F[0][j1] * F[1][j2] - F[1][j1] * F[0][j2];
    }
    const T J = F[0][0] * cof[0][0] + F[1][0] * cof[1][0] + F[2][0] * cof[2][0];
    const T inv_J = 1.0 / J;
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) F_inv[i][j] = cof[j][i] * inv_J;
    return J;
}

// The pair of nodes of the edge through node a along ξ, η and ζ: edges are
// numbered by the pairs (0,1), (3,2), (4,5), (7,6) along ξ, (0,3), (1,2),
// (4,7), (5,6) along η and (0,4), (1,5), (2,6), (3,7) along ζ, each edge
// vector pointing from the node at −1 to the node at +1.
constexpr int kEdgeXi[8] = {0, 0, 1, 1, 2, 2, 3, 3};
constexpr int kEdgeEta[8] = {0, 1, 1, 0, 2, 3, 3, 2};

// Smallest det F over the corners: the triple product of the three edges
// leaving each corner times its signed reference inverse (the edges leave a
// corner as ±the edge vectors, a sign folded into signed_inv_det0).
template <class T>
FE_SIMD_ALWAYS_INLINE T minCornerDetF(const T (&xs)[3][8], const detail::Pack (&signed_inv_det0)[8],
                                      SliceOf<T> at) {
    T ex[4][3], ey[4][3], ez[4][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T(&y)[8] = xs[i];
        ex[0][i] = y[1] - y[0];
        ex[1][i] = y[2] - y[3];
        ex[2][i] = y[5] - y[4];
        ex[3][i] = y[6] - y[7];
        ey[0][i] = y[3] - y[0];
        ey[1][i] = y[2] - y[1];
        ey[2][i] = y[7] - y[4];
        ey[3][i] = y[6] - y[5];
        ez[0][i] = y[4] - y[0];
        ez[1][i] = y[5] - y[1];
        ez[2][i] = y[6] - y[2];
        ez[3][i] = y[7] - y[3];
    }
    T d[8];
    #pragma GCC unroll 8
    for (int a = 0; a < 8; ++a) {
        const T(&e0)[3] = ex[kEdgeXi[a]];
        const T(&e1)[3] = ey[kEdgeEta[a]];
        const T(&e2)[3] = ez[a % 4];
        d[a] = (e0[0] * (e1[1] * e2[2] - e1[2] * e2[1]) + e0[1] * (e1[2] * e2[0] - e1[0] * e2[2]) +
                e0[2] * (e1[0] * e2[1] - e1[1] * e2[0])) *
               at(signed_inv_det0[a]);
    }
    T m[4];
    #pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) m[k] = minOf(d[k], d[k + 4]);
    return minOf(minOf(m[0], m[2]), minOf(m[1], m[3]));
}

// Mooney–Rivlin W and S = 2∂W/∂C for symmetric C: the arithmetic of
// MooneyRivlin::energyAndStress, here so that it inlines into the kernel.
template <class T>
FE_SIMD_ALWAYS_INLINE T mooneyRivlin(const MooneyRivlinConstants& m, const T (&C)[3][3], T (&S)[3][3]) {
    T cof[3][3];
    cof[0][0] = C[1][1] * C[2][2] - C[1][2] * C[1][2];
    cof[1][1] = C[0][0] * C[2][2] - C[0][2] * C[0][2];
    cof[2][2] = C[0][0] * C[1][1] - C[0][1] * C[0][1];
    cof[0][1] = cof[1][0] = C[0][2] * C[1][2] - C[0][1] * C[2][2];
    cof[0][2] = cof[2][0] = C[0][1] * C[1][2] - C[0][2] * C[1][1];
    cof[1][2] = cof[2][1] = C[0][1] * C[0][2] - C[0][0] * C[1][2];
    const T I1 = C[0][0] + C[1][1] + C[2][2];
    const T I2 = cof[0][0] + cof[1][1] + cof[2][2];
    const T I3 = C[0][0] * cof[0][0] + C[0][1] * cof[0][1] + C[0][2] * cof[0][2];
    const T inv_I3 = 1.0 / I3;
    const T inv_I3_sq = inv_I3 * inv_I3;
    const T vol = -4.0 * m.C * inv_I3_sq * inv_I3 + 4.0 * m.D * (I3 - 1.0);
    const double two_B = 2.0 * m.B;
    const T diag = 2.0 * m.A + 2.0 * m.B * I1;
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) S[i][j] = vol * cof[i][j] - two_B * C[i][j];
    S[0][0] += diag;
    S[1][1] += diag;
    S[2][2] += diag;
    const T dI3 = I3 - 1.0;
    return m.A * (I1 - 3.0) + m.B * (I2 - 3.0) + m.C * (inv_I3_sq - 1.0) + m.D * dI3 * dI3;
}

// Nodal forces fₐ = M·Bₐ + Σ_α ⅛h_αa·w_α of the one-point scheme, M already
// holding −Σ_α w_α ⊗ Z_α, the hourglass part along Bₐ (see the kernel).
// With signs sᵢ of node a, Σ_α h_αa·w_α = s₀s₁(w₀ + s₂w₃) + s₂(s₁w₁ + s₀w₂).
template <class T>
FE_SIMD_ALWAYS_INLINE void onePointForces(const T (&M)[3][3], const T (&w)[3][4], const detail::Pack (&B)[3][8],
                                          SliceOf<T> at, T (&fs)[3][8]) {
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const T w0 = 0.125 * w[i][0], w1 = 0.125 * w[i][1];
        const T w2 = 0.125 * w[i][2], w3 = 0.125 * w[i][3];
        const T p_minus = w0 - w3, p_plus = w0 + w3;
        const T u = w1 + w2, v = w1 - w2;
        const T hg[8] = {p_minus + u, v - p_minus, p_minus - u, -p_minus - v,
                         p_plus - u,  -p_plus - v, p_plus + u,  v - p_plus};
        #pragma GCC unroll 8
        for (int a = 0; a < 8; ++a) fs[i][a] = hg[a] + M[i][0] * at(B[0][a]) + M[i][1] * at(B[1][a]) + M[i][2] * at(B[2][a]);
    }
}

// M = V·F·S: the element's first Piola stress times its reference volume
// (the one-point rule's nodal forces are M·Bₐ plus the hourglass part).
template <class T>
FE_SIMD_ALWAYS_INLINE void volumeTimesFS(const T& V, const T (&F)[3][3], const T (&S)[3][3], T (&M)[3][3]) {
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) M[i][j] = V * (F[i][0] * S[0][j] + F[i][1] * S[1][j] + F[i][2] * S[2][j]);
}


// The lanes' kinematics under the one-point rule, shared by the force
// and the damping kernels: node coordinates, F at the centre and F⁻¹,
// the hourglass sums ⅛Σₐh_αa·xₐ and Z_α = F⁻¹·(those).
template <class T>
struct OnePointKinematics {
    T xs[3][8];
    T F[3][3];
    T F_inv[3][3];
    T J;
    T hx[3][4];
    T Z[3][4];
};

template <class T>
FE_SIMD_ALWAYS_INLINE void onePointKinematics(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at,
                                              const LaneNodes<T>& c, const double* x, OnePointKinematics<T>& k) {
    gatherComponents(c, x, k.xs);
    meanGradient(k.xs, el.grad, at, k.F);
    k.J = inverseOf(k.F, k.F_inv);
    hourglassSums(k.xs, k.hx);
    multiply(k.F_inv, k.hx, k.Z);
}

// The lanes' internal forces (fs) and strain energies (returned, J).
template <class T>
FE_SIMD_ALWAYS_INLINE T onePointInternal(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at,
                                         const OnePointKinematics<T>& k, const MooneyRivlinConstants& mr, double nu,
                                         T (&fs)[3][8]) {
    const T(&F)[3][3] = k.F;
    const T V = at(el.vol);
    T C[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = i; j < 3; ++j)
            C[i][j] = C[j][i] = F[0][i] * F[0][j] + F[1][i] * F[1][j] + F[2][i] * F[2][j];
    T S[3][3];
    T U = V * mooneyRivlin(mr, C, S);
    T M[3][3];
    volumeTimesFS(V, F, S, M);

    // Hourglass: Q = F⁻¹q, Q̃ = RᵀQ, w = F⁻ᵀ·R·∂U_hg/∂Q̃. With
    // q_α = ⅛Σₐh_αa·xₐ − F·h_α (h_α = ⅛Σ_b h_αb·X_b), Z_α = F⁻¹·⅛Σₐh_αa·xₐ
    // = Q_α + h_α, so Q̃_α = RᵀZ_α − Rᵀh_α (el.h_ref), and the force
    // Σ_α(γ_αa·w_α − (w_α⊗Q_α)·Bₐ) is Σ_α(⅛h_αa·w_α − (w_α⊗Z_α)·Bₐ).
    T Qt[3][4];
    T R[3][3];
    frameOf(el, at, R);
    multiplyTransposed(R, k.Z, Qt);
    #pragma GCC unroll 4
    for (int alpha = 0; alpha < 4; ++alpha)
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) Qt[i][alpha] -= at(el.h_ref[i][alpha]);
    T dU[3][4];
    T r[3];
    inverseHalfLengthsOf(el, at, r);
    U += hourglassEnergy(Qt, r, nu, at(el.c_normal), at(el.c_shear), at(el.c_twist), dU);
    T R_dU[3][4];
    multiply(R, dU, R_dU);
    T w[3][4];
    multiplyTransposed(k.F_inv, R_dU, w);
    subtractOuterProducts(w, k.Z, M);
    onePointForces(M, w, el.grad, at, fs);
    return U;
}

// The lanes' damping forces (fs) at node velocities vs: the viscous
// stress S_d = β(λ·tr(Ė)·1 + 2G·Ė), Ė = sym(FᵀḞ), and the hourglass
// stiffness on the mode rates.
template <class T>
FE_SIMD_ALWAYS_INLINE void onePointDamping(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at,
                                           const OnePointKinematics<T>& k,
                                        const T (&vs)[3][8], double two_G_beta, double lambda_beta, double beta,
                                        double nu, T (&fs)[3][8]) {
    const T(&F)[3][3] = k.F;
    T F_dot[3][3];
    meanGradient(vs, el.grad, at, F_dot);
    T E_dot[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = i; j < 3; ++j) {
            const T FtFdot_ij = F[0][i] * F_dot[0][j] + F[1][i] * F_dot[1][j] + F[2][i] * F_dot[2][j];
            const T FtFdot_ji = F[0][j] * F_dot[0][i] + F[1][j] * F_dot[1][i] + F[2][j] * F_dot[2][i];
            E_dot[i][j] = E_dot[j][i] = 0.5 * (FtFdot_ij + FtFdot_ji);
        }
    T Sd[3][3];
    #pragma GCC unroll 8
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int j = 0; j < 3; ++j) Sd[i][j] = two_G_beta * E_dot[i][j];
    const T vol = lambda_beta * (E_dot[0][0] + E_dot[1][1] + E_dot[2][2]);
    Sd[0][0] += vol;
    Sd[1][1] += vol;
    Sd[2][2] += vol;
    T M[3][3];
    volumeTimesFS(at(el.vol), F, Sd, M);

    // As in the internal forces, Z_α = F⁻¹·⅛Σₐh_αa·xₐ = Q_α + h_α,
    // so q̇_α − Ḟ·Q_α = ⅛Σₐh_αa·vₐ − Ḟ·Z_α.
    T hv[3][4];
    hourglassSums(vs, hv);
    T FdotZ[3][4];
    multiply(F_dot, k.Z, FdotZ);
    #pragma GCC unroll 4
    for (int alpha = 0; alpha < 4; ++alpha)
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i) hv[i][alpha] -= FdotZ[i][alpha];
    // Q̇ = F⁻¹(q̇ − Ḟ·Q): zero for rigid rotation; Q̃̇ = A·(q̇ − Ḟ·Q), A = Rᵀ·F⁻¹.
    T A[3][3];
    T R[3][3];
    frameOf(el, at, R);
    frameTimesInverse(R, k.F_inv, A);
    T Qt_dot[3][4];
    multiply(A, hv, Qt_dot);
    // β·K̃·Q̃̇: the hourglass gradient with the coefficients times β.
    T KQ_dot[3][4];
    T r[3];
    inverseHalfLengthsOf(el, at, r);
    hourglassEnergy(Qt_dot, r, nu, beta * at(el.c_normal), beta * at(el.c_shear), beta * at(el.c_twist), KQ_dot);
    T w[3][4];
    multiplyTransposed(A, KQ_dot, w);
    subtractOuterProducts(w, k.Z, M);
    onePointForces(M, w, el.grad, at, fs);
}

// One slice of LaneCount<T> elements from element `first` on, the first
// `lanes` of them real: elastic forces into job.f_int (with the energy and the
// smallest det F into totals) if kElastic, damping forces into job.f_damp if
// kDamping.
template <bool kElastic, bool kDamping, class T>
FE_SIMD_ALWAYS_INLINE void onePointGroup(const Hex8OnePointData<detail::Pack>& el, SliceOf<T> at,
                                         const LaneNodes<T>& c, int lanes, int first, const detail::Hex8Job& job,
                                         detail::Hex8Totals& totals) {
    OnePointKinematics<T> k;
    onePointKinematics(el, at, c, job.x, k);
    T fs[3][8];
    if constexpr (kElastic) {
        const T min_det = minOf(k.J, minCornerDetF(k.xs, el.inv_det0, at));
        const T U = onePointInternal(el, at, k, job.mr, job.nu, fs);
        for (int l = 0; l < lanes; ++l) {
            if (laneOf(min_det, l) < totals.min_det_F) {
                totals.min_det_F = laneOf(min_det, l);
                totals.min_det_F_element = first + l;
            }
            totals.strain_energy += laneOf(U, l);
        }
        scatterComponents(c, lanes, fs, job.f_int);
    }
    if constexpr (kDamping) {
        T vs[3][8];
        gatherComponents(c, job.v, vs);
        onePointDamping(el, at, k, vs, job.two_G_beta, job.lambda_beta, job.beta, job.nu, fs);
        scatterComponents(c, lanes, fs, job.f_damp);
    }
}

// A one-point pass over the block in slices of LaneCount<T> elements (the
// stored groups of kLanes cut into kLanes/W slices; the last group padded with
// the last element, computed and dropped).
template <bool kElastic, bool kDamping, class T>
void onePointPass(const detail::Hex8Job& job, detail::Hex8Totals& totals) {
    constexpr int kW = LaneCount<T>::value;
    const int n = job.elements;
    for (int first = 0; first < n; first += kW) {
        const int lanes = smaller(kW, n - first);
        const int* c[kW];
        #pragma GCC unroll 8
        for (int l = 0; l < kW; ++l) c[l] = job.conn + 8 * smaller(first + l, n - 1);
        onePointGroup<kElastic, kDamping>(job.data[first / detail::kLanes], SliceOf<T>{first % detail::kLanes}, c,
                                          lanes, first, job, totals);
    }
}

}  // namespace catapult::fe::CATAPULT_FE_TARGET
