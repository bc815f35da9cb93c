#include "study/distributions.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace catapult {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Acklam's approximation of Φ⁻¹ (relative error 1.15e-9).
double acklam(double p) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01,  -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    constexpr double low = 0.02425, high = 1 - low;
    if (p < low) {
        const double q = std::sqrt(-2 * std::log(p));
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
               ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    if (p > high) {
        const double q = std::sqrt(-2 * std::log1p(-p));
        return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
               ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normalQuantile(double p) {
    if (!(p > 0 && p < 1)) throw std::invalid_argument(fmt::format("normalQuantile: p = {} is not in (0, 1)", p));
    double x = acklam(p);
    // One Halley step on e = Φ(x) − p, with Φ from erfc: full precision.
    // In the upper tail the residual is taken as (1 − p) − (1 − Φ(x)) so
    // that it does not cancel.
    // (Φ(x) − p = (1 − p) − (1 − Φ(x)), and 1 − p is exact for p ≥ 1/2.)
    const double e = p < 0.5 ? normalCdf(x) - p : (1 - p) - 0.5 * std::erfc(x / std::sqrt(2.0));
    const double u = e * std::sqrt(2 * kPi) * std::exp(x * x / 2);
    x = x - u / (1 + x * u / 2);
    return x;
}

Distribution Distribution::normal(double mean, double sigma) {
    if (!(sigma > 0) || !std::isfinite(sigma) || !std::isfinite(mean))
        throw std::invalid_argument(fmt::format("a normal distribution needs a finite mean and sigma > 0 (sigma = {})", sigma));
    return {Kind::Normal, mean, sigma, 0};
}

Distribution Distribution::lognormal(double median, double log_sigma) {
    if (!(median > 0) || !std::isfinite(median))
        throw std::invalid_argument(fmt::format("a lognormal distribution needs a median > 0 (median = {})", median));
    if (!(log_sigma > 0) || !std::isfinite(log_sigma))
        throw std::invalid_argument(fmt::format("a lognormal distribution needs a log sigma > 0 (log sigma = {})", log_sigma));
    return {Kind::Lognormal, median, log_sigma, 0};
}

Distribution Distribution::uniform(double lower, double upper) {
    if (!(lower < upper) || !std::isfinite(lower) || !std::isfinite(upper))
        throw std::invalid_argument(fmt::format("a uniform distribution needs lower < upper ({} and {})", lower, upper));
    return {Kind::Uniform, lower, upper, 0};
}

Distribution Distribution::triangular(double lower, double mode, double upper) {
    if (!(lower < upper) || !(mode >= lower && mode <= upper) || !std::isfinite(lower) || !std::isfinite(upper))
        throw std::invalid_argument(
            fmt::format("a triangular distribution needs lower <= mode <= upper and lower < upper ({}, {}, {})", lower, mode, upper));
    return {Kind::Triangular, lower, upper, mode};
}

Distribution Distribution::truncated(double lo, double hi) const {
    if (!(lo < hi)) throw std::invalid_argument(fmt::format("the truncation [{}, {}] is empty", lo, hi));
    Distribution d = *this;
    d.lo_ = std::max(lo, lo_);
    d.hi_ = std::min(hi, hi_);
    d.f_lo_ = std::isfinite(d.lo_) ? cdf(d.lo_) : 0.0;
    d.f_hi_ = std::isfinite(d.hi_) ? cdf(d.hi_) : 1.0;
    // Below 1e-12 the inverse function cannot place a sample inside.
    if (!(d.f_hi_ - d.f_lo_ > 1e-12))
        throw std::invalid_argument(fmt::format("the truncation to [{}, {}] leaves no probability (F = {} to {})", lo, hi,
                                                d.f_lo_, d.f_hi_));
    return d;
}

double Distribution::cdf(double x) const {
    double f = 0;
    switch (kind_) {
    case Kind::Normal: f = normalCdf((x - a_) / b_); break;
    case Kind::Lognormal: f = x <= 0 ? 0.0 : normalCdf(std::log(x / a_) / b_); break;
    case Kind::Uniform: f = x <= a_ ? 0.0 : x >= b_ ? 1.0 : (x - a_) / (b_ - a_); break;
    case Kind::Triangular:
        if (x <= a_) f = 0;
        else if (x >= b_) f = 1;
        else if (x <= c_) f = (x - a_) * (x - a_) / ((b_ - a_) * (c_ - a_));
        else f = 1 - (b_ - x) * (b_ - x) / ((b_ - a_) * (b_ - c_));
        break;
    }
    return f;
}

double Distribution::rawQuantile(double u) const {
    switch (kind_) {
    case Kind::Normal: return a_ + b_ * normalQuantile(u);
    case Kind::Lognormal: return a_ * std::exp(b_ * normalQuantile(u));
    case Kind::Uniform: return a_ + (b_ - a_) * u;
    case Kind::Triangular: {
        const double split = (c_ - a_) / (b_ - a_);
        return u <= split ? a_ + std::sqrt(u * (b_ - a_) * (c_ - a_)) : b_ - std::sqrt((1 - u) * (b_ - a_) * (b_ - c_));
    }
    }
    return 0;
}

double Distribution::quantile(double u) const {
    if (!(u > 0 && u < 1)) throw std::invalid_argument(fmt::format("Distribution::quantile: u = {} is not in (0, 1)", u));
    const double p = f_lo_ + u * (f_hi_ - f_lo_);
    // The inverse of a distribution function at its ends: the bound itself.
    if (!(p > 0)) return lo_;
    if (!(p < 1)) return hi_;
    const double x = rawQuantile(p);
    return std::min(std::max(x, lo_), hi_);
}

double Distribution::mean() const {
    switch (kind_) {
    case Kind::Normal: return a_;
    case Kind::Lognormal: return a_ * std::exp(b_ * b_ / 2);
    case Kind::Uniform: return (a_ + b_) / 2;
    case Kind::Triangular: return (a_ + b_ + c_) / 3;
    }
    return 0;
}

double Distribution::variance() const {
    switch (kind_) {
    case Kind::Normal: return b_ * b_;
    case Kind::Lognormal: return (std::exp(b_ * b_) - 1) * a_ * a_ * std::exp(b_ * b_);
    case Kind::Uniform: return (b_ - a_) * (b_ - a_) / 12;
    case Kind::Triangular: return (a_ * a_ + b_ * b_ + c_ * c_ - a_ * b_ - a_ * c_ - b_ * c_) / 18;
    }
    return 0;
}

}  // namespace catapult
