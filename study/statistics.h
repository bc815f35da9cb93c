#pragma once
/// Sample statistics of a Monte Carlo study's results (study/monte_carlo.h).
///
///   mean  x̄ = Σx/n;  sd  s = √(Σ(x − x̄)²/(n − 1))  (0 for n = 1)
///   quantile q(p): Hyndman and Fan's definition 7 (R's and NumPy's
///     default): h = (n − 1)p, q = x₍⌊h⌋₎ + (h − ⌊h⌋)(x₍⌊h⌋+1₎ − x₍⌊h⌋₎) over
///     the sorted sample, 0-based
///   Wilson's score interval for k successes in n trials, level z:
///     (p̂ + z²/2n ± z√(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n),  p̂ = k/n
///   Spearman's ρ: Pearson's correlation of the ranks, ties given their
///     average rank; NaN where either sample is constant.
#include <cstddef>
#include <vector>

namespace catapult::stats {

/// z of a two-sided 95 % interval, Φ⁻¹(0.975).
constexpr double kZ95 = 1.959963984540054;

struct Summary {
    std::size_t n = 0;
    double mean = 0, sd = 0, min = 0, max = 0, q05 = 0, q50 = 0, q95 = 0;
};

/// The summary of a non-empty sample.
Summary summarise(std::vector<double> x);

/// q(p) of a sorted non-empty sample, p in [0, 1].
double quantile(const std::vector<double>& sorted, double p);

struct Interval {
    double lower = 0, upper = 0;
};

/// Wilson's score interval of k in n (n > 0), at level z.
Interval wilson(std::size_t k, std::size_t n, double z = kZ95);

/// The ranks of x, 1 to n, ties at their average.
std::vector<double> ranks(const std::vector<double>& x);

/// Spearman's ρ of paired samples of the same size (≥ 2).
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace catapult::stats
