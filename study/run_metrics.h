#pragma once
/// A run's metrics as the optimiser reads them (study/optimization_file.h):
/// a summary key, or a time-series column at a time after an event.
///
/// A series value between output rows is interpolated by the cubic Hermite
/// polynomial whose end slopes are the three-point (non-uniform) centred
/// differences of the rows: continuous in value and slope, so a metric at
/// `event + at` moves smoothly when the event time moves with the design
/// variables (the event itself is located by the launch's witness
/// functions), and its error is O(Δt³) in the output interval.
#include <optional>
#include <string>

#include "study/launch.h"
#include "study/optimization_file.h"

namespace catapult {

/// The time of `event` in the run (start: 0), or nullopt if it did not happen.
std::optional<double> eventTime(const LaunchResult& run, const std::string& event);

/// The series column `column` at time t (s), or nullopt when t is outside
/// the run's rows. Throws std::invalid_argument for an unknown column.
std::optional<double> seriesAt(const TimeSeries& series, const std::string& column, double t);

/// The metric's value in its unit (Metric::unit). Returns nullopt and says
/// why in `why` when the run does not have it (the event did not happen,
/// the time is past the run's end, the key is null).
std::optional<double> metricValue(const LaunchResult& run, const Metric& metric, std::string& why);

}  // namespace catapult
