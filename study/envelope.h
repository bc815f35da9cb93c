#pragma once
/// A launch envelope (study/study_file.h, <envelope>): for each point of the
/// grid of its two axes (a gross weight path and the wind over deck), the
/// lowest catapult setting (catapult@end_speed) whose launch meets every
/// <limit> (the sink off the bow sets it) and the highest (the gear loads
/// set it): the launch bulletin's table.
///
/// At a point, each launch at setting v gives the limits' margins
///   m_k(v) = (upper_k − q_k)/s_k  or  (q_k − lower_k)/s_k,   s_k = |bound_k|
/// (1 for a bound of 0), and g(v) = min_k m_k(v): the launch is acceptable
/// where g ≥ 0. A failed launch, or a limit's key it does not give (no
/// lift-off), is not acceptable. The search:
///   1. scan: g at `scan` evenly spaced settings from … to;
///   2. the lowest: between the last unacceptable scan setting below the
///      first acceptable one and that one, the Illinois variant of regula
///      falsi on g down to `tolerance`; the result is the acceptable end of
///      the final bracket (never a setting that failed a limit);
///   3. the highest: the same between the last acceptable scan setting and
///      the unacceptable one above it; none when `to` itself is acceptable
///      (the limits allow more than the range searched).
/// A point whose scan never changes sign (acceptable already at `from`, or
/// nowhere in [from, to]) is bad input, InputError naming the point and the
/// limit that decides it, before anything is written. The launch at the
/// lowest setting says what stopped the shuttle short of the setting, if
/// anything: the motor's power or voltage limit (its summary's time at each,
/// and the achieved end speed against the setting).
///
/// Output (options.out): envelope.csv, a row per point: the axes' values,
/// the lowest setting, the limit that binds there, the achieved end speed,
/// whether the motor was power- or voltage-limited, the sink off the bow,
/// then the highest setting and its binding limit, and the launches the
/// point took; envelope.json, the same with the study's range and limits and
/// the corner check: with verify="full" the four corners of the grid at
/// their lowest setting run at full fidelity, their limits' keys beside the
/// reduced model's. Points run on `jobs` threads; envelope.csv is rewritten
/// (atomically) as each point ends.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/study_file.h"

namespace catapult {

struct EnvelopeOptions {
    std::string out;
    int jobs = 1;
    std::string fidelity;  ///< overrides the study's (the search's)
    std::string verify;    ///< overrides the envelope's verify ("" keeps it)
    /// After each point: its axes' values, "ok" or why not, points done.
    std::function<void(const std::string&, const std::string&, int)> progress;
};

/// One grid point's result.
struct EnvelopePoint {
    std::string value0, value1;          ///< the axes' values as the study writes them
    std::optional<double> lowest;        ///< SI; the lowest acceptable setting
    std::string lowest_binding;          ///< the limit's key that binds there
    std::optional<double> below_lowest;  ///< SI; the unacceptable end of the lowest's final bracket
    std::optional<double> highest;       ///< SI; none: acceptable up to `to`
    std::string highest_binding;
    double achieved_end_speed = 0;       ///< m/s, at the lowest setting
    double sink = 0;                     ///< m, sink off the bow at the lowest setting
    double power_limited_time = 0, voltage_limited_time = 0;  ///< s, at the lowest setting
    int launches = 0;
};

struct EnvelopeResult {
    std::vector<EnvelopePoint> points;   ///< axis 0 slowest, as the grid
    int launches = 0;
};

/// Runs the envelope search of `study` (which has an envelope). Throws
/// InputError (a point the scan cannot bracket) and Interrupted.
EnvelopeResult runEnvelope(const Study& study, const EnvelopeOptions& options);

/// The Illinois variant of regula falsi: a root of g in [a, b] where g(a)
/// and g(b) have opposite signs (g(a) < 0 ≤ g(b) or the reverse), down to a
/// bracket of width ≤ tol. Each step's point is kept half the tolerance
/// inside the bracket (a root that close to an end is stepped over, and the
/// bracket closes), and every third step bisects if the last three have not
/// halved the bracket. Returns the final bracket, its ends ordered as
/// given (the first end on g(a)'s side); `evaluations` counts the calls.
std::pair<double, double> illinois(const std::function<double(double)>& g, double a, double ga, double b, double gb,
                                   double tol, int& evaluations);

}  // namespace catapult
