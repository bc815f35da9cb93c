#pragma once
/// The probability distributions of a Monte Carlo study's varied values
/// (study/study_file.h, <vary>), each sampled by its inverse distribution
/// function from a uniform u in (0, 1), so that a Latin hypercube of u
/// stays one of the values:
///
///   normal(μ, σ):          x = μ + σ·Φ⁻¹(u)
///   lognormal(m, s):       x = m·exp(s·Φ⁻¹(u)), m the median, s the σ of ln x
///   uniform(a, b):         x = a + (b − a)·u
///   triangular(a, c, b):   x = a + √(u(b − a)(c − a))        for u ≤ (c − a)/(b − a)
///                          x = b − √((1 − u)(b − a)(b − c))  above
///
/// Truncation to [lo, hi] keeps the distribution's shape inside the bounds:
/// x = F⁻¹(F(lo) + u·(F(hi) − F(lo))). Φ⁻¹ is Acklam's rational
/// approximation refined by one Halley step on erfc (relative error below
/// 1e-15 over (1e-300, 1 − 1e-16)).
#include <limits>

namespace catapult {

/// Φ(z), the standard normal distribution function.
double normalCdf(double z);
/// Φ⁻¹(p) for p in (0, 1).
double normalQuantile(double p);

class Distribution {
public:
    enum class Kind { Normal, Lognormal, Uniform, Triangular };

    static Distribution normal(double mean, double sigma);
    static Distribution lognormal(double median, double log_sigma);
    static Distribution uniform(double lower, double upper);
    static Distribution triangular(double lower, double mode, double upper);

    /// Keeps only [lo, hi] (either may be infinite). Throws
    /// std::invalid_argument when no probability is left there.
    Distribution truncated(double lo, double hi) const;

    Kind kind() const { return kind_; }
    /// F(x).
    double cdf(double x) const;
    /// F⁻¹(u), u in (0, 1), truncation included.
    double quantile(double u) const;
    /// Mean and variance of the untruncated distribution (closed forms).
    double mean() const;
    double variance() const;
    /// F(hi) − F(lo): the probability the truncation keeps.
    double keptProbability() const { return f_hi_ - f_lo_; }

private:
    Distribution(Kind k, double a, double b, double c) : kind_(k), a_(a), b_(b), c_(c) {}
    double rawQuantile(double u) const;

    Kind kind_;
    double a_, b_, c_;  // normal: μ, σ; lognormal: m, s; uniform: a, b; triangular: a, b, c (mode)
    double lo_ = -std::numeric_limits<double>::infinity(), hi_ = std::numeric_limits<double>::infinity();
    double f_lo_ = 0, f_hi_ = 1;
};

}  // namespace catapult
