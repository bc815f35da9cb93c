#pragma once
// Internal to the FE kernels (included by kernels_target.cpp only, once per
// target, in the target's namespace: kernels.h): lane-wise square root,
// natural logarithm and exponential on simd::Lane, for the pin's
// elastic–plastic kernel (plastic_hex8_kernel.h), and the lane masks'
// any-of. No library calls: the logarithm and the exponential are reduced to
// a power of two and a polynomial here, so that every target runs them in its
// own registers. Accuracy (test PlasticHex8Kernel.LaneMathMatchesTheCLibrary, on
// every target): within 4 ulp of the C library's log and exp over the ranges
// the kernel uses.

#include "subsystems/fe/simd.h"

#if defined(__ARM_NEON) && defined(__aarch64__)
#include <arm_neon.h>
#endif

namespace catapult::fe::CATAPULT_FE_TARGET::simd {

// A lane mask (what comparisons of Lanes give: all ones or zero per lane) and
// the 64-bit integer lanes of the bit manipulations.
typedef long long Bits __attribute__((vector_size(kWidth * sizeof(double))));

FE_SIMD_ALWAYS_INLINE bool anyOf(const Bits& m) {
    bool any = false;
    #pragma GCC unroll 8
    for (int l = 0; l < kWidth; ++l) any |= m[l] != 0;
    return any;
}

FE_SIMD_ALWAYS_INLINE Lane select(const Bits& m, const Lane& yes, const Lane& no) {
    return (Lane)(((Bits)yes & m) | ((Bits)no & ~m));
}

FE_SIMD_ALWAYS_INLINE Lane absOf(const Lane& u) {
    return (Lane)((Bits)u & (Bits{} + 0x7fffffffffffffffLL));
}

FE_SIMD_ALWAYS_INLINE Lane sqrtOf(const Lane& u) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
    return (Lane)_mm512_sqrt_pd((__m512d)u);
#elif defined(__AVX__)
    return (Lane)_mm256_sqrt_pd((__m256d)u);
#elif defined(__SSE2__)
    return (Lane)_mm_sqrt_pd((__m128d)u);
#elif defined(__ARM_NEON) && defined(__aarch64__)
    return (Lane)vsqrtq_f64((float64x2_t)u);
#else
    Lane r;
    for (int l = 0; l < kWidth; ++l) r[l] = __builtin_sqrt(u[l]);
    return r;
#endif
}

// x + 1.5·2⁵² rounds x to an integer in its low mantissa bits (|x| < 2⁵¹).
constexpr double kRoundingShift = 6755399441055744.0;
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2's leading bits (fdlibm's split)
constexpr double kLn2Lo = 1.90821492927058770002e-10;

// ln u for positive, finite, normal u. u = 2ᵉ·m with m in [√½, √2), and
// ln m = 2·atanh(s), s = (m − 1)/(m + 1), |s| ≤ 0.172: the odd series of
// atanh to s²³ leaves a relative truncation below 1e-19.
FE_SIMD_ALWAYS_INLINE Lane logOf(const Lane& u) {
    const Bits bits = (Bits)u;
    Bits e = ((bits >> 52) & 0x7ff) - 1023;
    Lane m = (Lane)((bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);  // in [1, 2)
    const Bits big = m > 1.4142135623730951;
    m = select(big, 0.5 * m, m);
    e -= big;  // a true mask is −1
    const Lane ed = (Lane)(e + (Bits)(Lane{} + kRoundingShift)) - kRoundingShift;
    const Lane f = m - 1.0;
    const Lane s = f / (2.0 + f);
    const Lane z = s * s;
    Lane p = 1.0 / 23.0 + z * 0.0;
    #pragma GCC unroll 11
    for (int k = 21; k >= 1; k -= 2) p = 1.0 / k + z * p;
    return ed * kLn2Hi + (ed * kLn2Lo + 2.0 * s * p);
}

// eᵘ for |u| ≤ 700. u = k·ln 2 + r with |r| ≤ ½·ln 2, eʳ by Taylor to r¹³
// (truncation below 1e-17), times 2ᵏ built in the exponent bits.
FE_SIMD_ALWAYS_INLINE Lane expOf(const Lane& u) {
    const Lane shifted = u * 1.4426950408889634 + kRoundingShift;
    const Lane kd = shifted - kRoundingShift;
    const Lane r = (u - kd * kLn2Hi) - kd * kLn2Lo;
    Lane p = 1.0 + r * (1.0 / 13.0);
    #pragma GCC unroll 12
    for (int k = 12; k >= 1; --k) p = 1.0 + p * (r * (1.0 / k));
    const Bits k = (Bits)shifted - (Bits)(Lane{} + kRoundingShift);
    return p * (Lane)((k + 1023) << 52);
}

}  // namespace catapult::fe::CATAPULT_FE_TARGET::simd
