#pragma once
// Internal to the FE kernels (included by kernels_target.cpp only, once per
// target, in the target's namespace: kernels.h): the pin's elastic–plastic
// hex8 elements (plastic_hex8.h states the element, elastoplastic.h the
// material) on simd::Lane, a slice of W elements in lockstep, element
// first + l in lane l, with the hex8 kernels' gather, kinematics, hourglass
// sums and force assembly (hex8_kernel.h). The reference is the block's own
// scalar path (PlasticHex8Block::computeForcesScalar, on Eigen), which the
// tests hold every target to.
//
// What the lanes compute is the scalar path's arithmetic for a metal's small
// elastic stretches, |bₑ − 1| below the series bound: ln and exp of the
// elastic stretch by their series in tensor form (symmetric tensors as six
// components, every product one of two polynomials in the same tensor, so
// they commute and stay symmetric), the radial return's Newton iteration on
// Ludwik's curve lane by lane until every lane has converged (σ_f through
// the lanes' own ln and exp, simd_math.h), and the Eq. 26 equivalent strain
// from the principal values of F·Fᵀ by cyclic Jacobi rotations (no
// eigenvectors; converged lane by lane to a relative 1e-16 off the
// diagonal). A live element outside the series bound (an elastic stretch of
// more than about 1 %, which a metal reaches only in an impact) or with
// det F ≤ 0 at its centre is marked for the scalar path, which takes its
// principal axes or reports it. Eliminated elements (scale 0) and the lanes
// past the end of the block (which repeat the last element) are computed
// and left out: no force, no history, no totals.
//
// Measured: plastic_hex8.h.

#include "subsystems/fe/hex8_kernel.h"
#include "subsystems/fe/simd_math.h"

namespace catapult::fe::CATAPULT_FE_TARGET {

namespace pin {

using simd::Bits;
using simd::Lane;
using simd::select;

// A symmetric tensor: xx, yy, zz, xy, yz, xz.
struct Sym {
    Lane c[6];
};

FE_SIMD_ALWAYS_INLINE Sym identityTimes(double a) {
    Sym s;
    s.c[0] = s.c[1] = s.c[2] = Lane{} + a;
    s.c[3] = s.c[4] = s.c[5] = Lane{};
    return s;
}

// X·Y for symmetric X and Y that commute (polynomials in one tensor): the
// product is symmetric, each entry a row of X times a column of Y.
FE_SIMD_ALWAYS_INLINE Sym product(const Sym& X, const Sym& Y) {
    const Lane (&x)[6] = X.c;
    const Lane (&y)[6] = Y.c;
    Sym p;
    p.c[0] = x[0] * y[0] + x[3] * y[3] + x[5] * y[5];
    p.c[1] = x[3] * y[3] + x[1] * y[1] + x[4] * y[4];
    p.c[2] = x[5] * y[5] + x[4] * y[4] + x[2] * y[2];
    p.c[3] = x[0] * y[3] + x[3] * y[1] + x[5] * y[4];
    p.c[4] = x[3] * y[5] + x[1] * y[4] + x[4] * y[2];
    p.c[5] = x[0] * y[5] + x[3] * y[4] + x[5] * y[2];
    return p;
}

// |S|² (Frobenius).
FE_SIMD_ALWAYS_INLINE Lane squaredNorm(const Sym& S) {
    const Lane (&s)[6] = S.c;
    return s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

FE_SIMD_ALWAYS_INLINE Lane trace(const Sym& S) { return S.c[0] + S.c[1] + S.c[2]; }

// (i, j) of the six components.
constexpr int kSymIndex[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};

// A·Bᵀ where it is known to be symmetric (B·Aᵀ = A·Bᵀ): its six components.
FE_SIMD_ALWAYS_INLINE Sym symmetricProduct(const Lane (&A)[3][3], const Lane (&B)[3][3]) {
    constexpr int kRow[6] = {0, 1, 2, 0, 1, 0}, kCol[6] = {0, 1, 2, 1, 2, 2};
    Sym r;
    #pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
        const int i = kRow[k], j = kCol[k];
        r.c[k] = A[i][0] * B[j][0] + A[i][1] * B[j][1] + A[i][2] * B[j][2];
    }
    return r;
}

// A·S·Aᵀ for a general A (3×3, A[i][j]) and symmetric S.
FE_SIMD_ALWAYS_INLINE Sym congruence(const Lane (&A)[3][3], const Sym& S) {
    Lane AS[3][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
            AS[i][j] = A[i][0] * S.c[kSymIndex[0][j]] + A[i][1] * S.c[kSymIndex[1][j]] + A[i][2] * S.c[kSymIndex[2][j]];
    return symmetricProduct(AS, A);
}

// ln(1 + A) = A − A²/2 + … to A⁶ and exp(B) = 1 + B + … to B⁵ by Horner, as
// elastoplastic.cpp's logOfOnePlus and expOf.
FE_SIMD_ALWAYS_INLINE Sym logOfOnePlus(const Sym& A) {
    Sym r = identityTimes(1.0 / 6.0);
    #pragma GCC unroll 5
    for (int k = 5; k >= 1; --k) {
        const Sym Ar = product(A, r);
        #pragma GCC unroll 6
        for (int c = 0; c < 6; ++c) r.c[c] = (c < 3 ? 1.0 / k : 0.0) - Ar.c[c];
    }
    return product(A, r);
}

FE_SIMD_ALWAYS_INLINE Sym expOfSym(const Sym& B) {
    Sym r = identityTimes(1.0);
    #pragma GCC unroll 5
    for (int k = 5; k >= 1; --k) {
        const Sym Br = product(B, r);
        #pragma GCC unroll 6
        for (int c = 0; c < 6; ++c) r.c[c] = (c < 3 ? 1.0 : 0.0) + Br.c[c] / double(k);
    }
    return r;
}

// Ludwik's σ_f(x) = σ_y + K·xⁿ for x ≥ 0.
FE_SIMD_ALWAYS_INLINE Lane flowStress(const detail::ElastoPlasticConstants& m, const Lane& x) {
    const Bits positive = (Bits)(x > 0.0);
    const Lane safe = select(positive, x, Lane{} + 1.0);
    return m.yield + select(positive, m.K * simd::expOf(m.n * simd::logOf(safe)), Lane{});
}

// The principal values of a symmetric tensor by cyclic Jacobi rotations,
// lane by lane until the off-diagonal part is below 1e-16 of the tensor.
FE_SIMD_ALWAYS_INLINE void principalValues(Sym S, Lane (&mu)[3]) {
    Lane (&a)[6] = S.c;
    constexpr int kP[3] = {0, 0, 1}, kQ[3] = {1, 2, 2}, kR[3] = {2, 1, 0};
    for (int sweep = 0; sweep < 12; ++sweep) {
        const Lane off = a[3] * a[3] + a[4] * a[4] + a[5] * a[5];
        const Lane diag = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        if (!simd::anyOf((Bits)(off > 1e-32 * diag))) break;
        #pragma GCC unroll 3
        for (int k = 0; k < 3; ++k) {
            const int p = kP[k], q = kQ[k], r = kR[k];
            Lane& apq = a[kSymIndex[p][q]];
            Lane& arp = a[kSymIndex[r][p]];
            Lane& arq = a[kSymIndex[r][q]];
            const Bits zero = (Bits)(apq == 0.0);
            const Lane theta = (a[q] - a[p]) / select(zero, Lane{} + 1.0, 2.0 * apq);
            const Lane root = simd::sqrtOf(theta * theta + 1.0);
            const Lane magnitude = 1.0 / (simd::absOf(theta) + root);
            const Lane t = select(zero, Lane{}, select((Bits)(theta < 0.0), -magnitude, magnitude));
            const Lane c = 1.0 / simd::sqrtOf(t * t + 1.0);
            const Lane s = t * c;
            const Lane tau = s / (1.0 + c);
            a[p] -= t * apq;
            a[q] += t * apq;
            apq = Lane{};
            const Lane g = arp, h = arq;
            arp = g - s * (h + g * tau);
            arq = h + s * (g - h * tau);
        }
    }
    mu[0] = a[0];
    mu[1] = a[1];
    mu[2] = a[2];
}

// One slice of W elements from `first` on, the first `lanes` of them real.
// (GCC for aarch64 takes the lanes filled one by one below, every one of
// them written before any is read, for reads of unset lanes
// (-Wmaybe-uninitialized); filling them through a buffer instead measured
// 7 % slower on avx2.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <bool kViscous>
FE_SIMD_ALWAYS_INLINE void plasticSlice(const detail::PlasticHex8Data<detail::Pack>& el, SliceOf<Lane> at,
                                        const LaneNodes<Lane>& c, int lanes, int first,
                                        const detail::PlasticHex8Job& job, detail::PlasticHex8Totals& totals) {
    constexpr int kW = simd::kWidth;
    const detail::ElastoPlasticConstants& m = job.material;
    const double G = m.G, lambda = m.lambda;

    // Positions relative to node 0 and displacements u = x − X (node 0's is 0).
    Lane xs[3][8];
    gatherComponents(c, job.x, xs);
    Lane u[3][8];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const Lane x0 = xs[i][0];
        #pragma GCC unroll 8
        for (int a = 0; a < 8; ++a) {
            xs[i][a] -= x0;
            u[i][a] = xs[i][a] - at(el.X_rel[i][a]);
        }
    }
    Lane H[3][3];
    meanGradient(u, el.grad, at, H);
    Lane F[3][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) F[i][j] = (i == j ? 1.0 : 0.0) + H[i][j];
    Lane F_inv[3][3];
    const Lane J = inverseOf(F, F_inv);
    const Lane min_det = minOf(J, minCornerDetF(xs, el.inv_det0, at));

    // The lanes evaluated here: real, live, and their history.
    Lane s_e{};
    Sym Cp{};
    Lane ep{};
    #pragma GCC unroll 8
    for (int l = 0; l < kW; ++l) {
        const int e = first + (l < lanes ? l : lanes - 1);
        s_e[l] = l < lanes ? job.scale[e] : 0.0;
        const double* h = job.history + 10 * e;
        Cp.c[0][l] = h[0];
        Cp.c[1][l] = h[4];
        Cp.c[2][l] = h[8];
        Cp.c[3][l] = h[1];
        Cp.c[4][l] = h[5];
        Cp.c[5][l] = h[2];
        ep[l] = h[9];
    }

    // The elastic trial bₑ = F·Cp⁻¹·Fᵀ and its log strain by the series.
    const Sym be_trial = congruence(F, Cp);
    Sym A = be_trial;
    A.c[0] -= 1.0;
    A.c[1] -= 1.0;
    A.c[2] -= 1.0;
    const Bits live = (Bits)(s_e > 0.0);
    const Bits series = (Bits)(squaredNorm(A) < m.series_limit * m.series_limit);
    const Bits ok = live & series & (Bits)(J > 0.0);
    Sym eps = logOfOnePlus(A);
    #pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) eps.c[k] *= 0.5;
    const Lane tr = trace(eps);
    Sym dev = eps;
    dev.c[0] -= tr / 3.0;
    dev.c[1] -= tr / 3.0;
    dev.c[2] -= tr / 3.0;
    const Lane q_trial = 1.2247448713915890 * 2.0 * G * simd::sqrtOf(squaredNorm(dev));  // √(3/2)·|2G·dev ε|
    const Lane f_ep = flowStress(m, ep);
    const Bits plastic = ok & (Bits)(q_trial > f_ep);
    Lane dgamma{};
    if (simd::anyOf(plastic)) {
        // The scalar path's safeguarded Newton iteration (elastoplastic.cpp),
        // each lane until it has converged; the elastic lanes stay at 0.
        const Lane three_G = Lane{} + 3.0 * G;
        Lane lo{}, hi = select(plastic, (q_trial - f_ep) / three_G, Lane{});
        const Bits hardened = (Bits)(ep > 0.0);
        const Lane ep_safe = select(hardened, ep, Lane{} + 1.0);
        dgamma = select(hardened, (q_trial - f_ep) / (three_G + m.n * (f_ep - m.yield) / ep_safe), hi);
        dgamma = select(plastic, dgamma, Lane{});
        Bits done = ~plastic;
        for (int it = 0; it < 100 && simd::anyOf(~done); ++it) {
            const Lane x = ep + dgamma;
            const Lane f = flowStress(m, x);
            const Lane g = q_trial - three_G * dgamma - f;
            done |= (Bits)(simd::absOf(g) <= 1e-13 * q_trial);
            const Bits active = ~done;
            const Bits rising = (Bits)(g > 0.0);
            lo = select(active & rising, dgamma, lo);
            hi = select(active & ~rising, dgamma, hi);
            const Bits positive = (Bits)(x > 0.0);
            const Lane slope = m.n * (f - m.yield) / select(positive, x, Lane{} + 1.0);
            const Lane next = select(positive, dgamma + g / (three_G + slope), dgamma);
            const Bits inside = (Bits)(next > lo) & (Bits)(next < hi);
            dgamma = select(active, select(inside, next, 0.5 * (lo + hi)), dgamma);
            done |= active & (Bits)(hi - lo <= 1e-16 * (1.0 + ep));
        }
        // Radial return: |dev ε| shrinks by 3G·Δγ/q_trial.
        const Lane scale = select(plastic, 1.0 - three_G * dgamma / select(plastic, q_trial, Lane{} + 1.0),
                                  Lane{} + 1.0);
        #pragma GCC unroll 6
        for (int k = 0; k < 6; ++k) eps.c[k] = (k < 3 ? tr / 3.0 : Lane{}) + scale * dev.c[k];
        Sym two_eps = eps;
        #pragma GCC unroll 6
        for (int k = 0; k < 6; ++k) two_eps.c[k] *= 2.0;
        const Sym Cp_new = congruence(F_inv, expOfSym(two_eps));
        const Lane ep_new = ep + dgamma;
        for (int l = 0; l < lanes; ++l) {
            if (!plastic[l]) continue;
            double* h = job.history + 10 * (first + l);
            h[0] = Cp_new.c[0][l];
            h[4] = Cp_new.c[1][l];
            h[8] = Cp_new.c[2][l];
            h[1] = h[3] = Cp_new.c[3][l];
            h[5] = h[7] = Cp_new.c[4][l];
            h[2] = h[6] = Cp_new.c[5][l];
            h[9] = ep_new[l];
        }
    }
    // τ = λ·tr ε·1 + 2G·ε (the return keeps tr ε).
    Lane tau[3][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) tau[i][j] = 2.0 * G * eps.c[kSymIndex[i][j]] + (i == j ? lambda * tr : Lane{});
    const Lane tr_tau = tau[0][0] + tau[1][1] + tau[2][2];
    Lane tau2{};
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) tau2 += tau[i][j] * tau[i][j];
    const Lane W = (tau2 - lambda / (3.0 * lambda + 2.0 * G) * tr_tau * tr_tau) * (0.25 / G);

    // Eq. 26: ½·ln of the principal values of F·Fᵀ.
    Lane mu[3];
    principalValues(symmetricProduct(F, F), mu);
    Lane e[3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) e[i] = 0.5 * simd::logOf(select(ok, mu[i], Lane{} + 1.0));
    const Lane d01 = e[0] - e[1], d02 = e[0] - e[2], d12 = e[1] - e[2];
    const Lane eq = simd::sqrtOf(0.5 * (d01 * d01 + d02 * d02 + d12 * d12)) / (1.0 + m.nu);

    for (int l = 0; l < lanes; ++l) {
        const int el_index = first + l;
        if (!live[l]) continue;
        if (!ok[l]) {
            job.fallback[el_index] = 1;
            ++totals.fallbacks;
            continue;
        }
        double* sigma = job.cauchy + 9 * el_index;
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
            #pragma GCC unroll 3
            for (int i = 0; i < 3; ++i) sigma[3 * j + i] = tau[i][j][l] / J[l];
        job.eq_strain[el_index] = eq[l];
        if (min_det[l] < totals.min_det_F || totals.min_det_F_element < 0) {
            totals.min_det_F = min_det[l];
            totals.min_det_F_element = el_index;
        }
        if (eq[l] > totals.max_equivalent_strain || totals.max_equivalent_strain_element < 0) {
            totals.max_equivalent_strain = eq[l];
            totals.max_equivalent_strain_element = el_index;
        }
    }

    if constexpr (kViscous) {
        // J·σ_v, σ_v = β(λ·tr(D)·1 + 2G·D), D = sym(Ḟ·F⁻¹).
        Lane vs[3][8];
        gatherComponents(c, job.v, vs);
        Lane F_dot[3][3];
        meanGradient(vs, el.grad, at, F_dot);
        Lane L[3][3];
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i)
            #pragma GCC unroll 3
            for (int j = 0; j < 3; ++j) L[i][j] = F_dot[i][0] * F_inv[0][j] + F_dot[i][1] * F_inv[1][j] + F_dot[i][2] * F_inv[2][j];
        const Lane tr_D = L[0][0] + L[1][1] + L[2][2];
        #pragma GCC unroll 3
        for (int i = 0; i < 3; ++i)
            #pragma GCC unroll 3
            for (int j = 0; j < 3; ++j)
                tau[i][j] += (J * job.two_G_beta) * (0.5 * (L[i][j] + L[j][i])) + (i == j ? J * job.lambda_beta * tr_D : Lane{});
    }
    // V₀·P = V₀·τ·F⁻ᵀ.
    const Lane vol = at(el.vol);
    Lane M[3][3];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 3
        for (int j = 0; j < 3; ++j)
            M[i][j] = vol * (tau[i][0] * F_inv[j][0] + tau[i][1] * F_inv[j][1] + tau[i][2] * F_inv[j][2]);

    // Hourglass: q_α = ⅛Σₐh_αa·uₐ − H·h_α, Q_α = F⁻¹·q_α, w_α = F⁻ᵀ·c_e·Q_α,
    // M −= Σ_α w_α ⊗ (Q_α + h_α).
    Lane hu[3][4];
    hourglassSums(u, hu);
    Lane q[3][4];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha)
            q[i][alpha] = hu[i][alpha] - (H[i][0] * at(el.h[0][alpha]) + H[i][1] * at(el.h[1][alpha]) +
                                          H[i][2] * at(el.h[2][alpha]));
    Lane Q[3][4];
    multiply(F_inv, q, Q);
    const Lane c_hg = at(el.c_hg);
    Lane Q2{};
    Lane cQ[3][4], z[3][4];
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 4
        for (int alpha = 0; alpha < 4; ++alpha) {
            Q2 += Q[i][alpha] * Q[i][alpha];
            cQ[i][alpha] = c_hg * Q[i][alpha];
            z[i][alpha] = Q[i][alpha] + at(el.h[i][alpha]);
        }
    const Lane U_hg = 0.5 * c_hg * Q2;
    Lane w[3][4];
    multiplyTransposed(F_inv, cQ, w);
    subtractOuterProducts(w, z, M);
    Lane fs[3][8];
    onePointForces(M, w, el.grad, at, fs);
    const Lane weight = select(ok, s_e, Lane{});
    #pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
        #pragma GCC unroll 8
        for (int a = 0; a < 8; ++a) fs[i][a] = select(ok, weight * fs[i][a], Lane{});
    scatterComponents(c, lanes, fs, job.f);
    for (int l = 0; l < lanes; ++l) {
        if (!ok[l]) continue;
        totals.hourglass_energy += weight[l] * U_hg[l];
        totals.elastic_energy += weight[l] * (vol[l] * W[l] + U_hg[l]);
    }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace pin

// The pass over the block: groups of kLanes in slices of W.
template <bool kViscous>
void plasticHex8Pass(const detail::PlasticHex8Job& job, detail::PlasticHex8Totals& totals) {
    constexpr int kW = simd::kWidth;
    const int n = job.elements;
    for (int first = 0; first < n; first += kW) {
        const int lanes = smaller(kW, n - first);
        const int* c[kW];
        #pragma GCC unroll 8
        for (int l = 0; l < kW; ++l) c[l] = job.conn + 8 * smaller(first + l, n - 1);
        pin::plasticSlice<kViscous>(job.data[first / detail::kLanes], SliceOf<simd::Lane>{first % detail::kLanes}, c,
                                    lanes, first, job, totals);
    }
}

}  // namespace catapult::fe::CATAPULT_FE_TARGET
