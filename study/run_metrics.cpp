#include "study/run_metrics.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace catapult {

std::optional<double> eventTime(const LaunchResult& run, const std::string& event) {
    if (event == "start") return 0.0;
    const auto it = run.summary.find(event + "_time_s");
    if (it == run.summary.end()) throw std::invalid_argument("unknown event '" + event + "'");
    return it->second;
}

std::optional<double> seriesAt(const TimeSeries& series, const std::string& column, double t) {
    const std::size_t tc = series.index("t_s"), qc = series.index(column);
    const auto& rows = series.rows;
    const std::size_t n = rows.size();
    if (n == 0 || t < rows.front()[tc] || t > rows.back()[tc]) return std::nullopt;
    if (n == 1) return rows[0][qc];
    // Row interval [t_i, t_i+1] holding t.
    std::size_t i = std::upper_bound(rows.begin(), rows.end(), t,
                                     [tc](double v, const std::vector<double>& r) { return v < r[tc]; }) -
                    rows.begin();
    i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
    const auto time = [&](std::size_t k) { return rows[k][tc]; };
    const auto value = [&](std::size_t k) { return rows[k][qc]; };
    // Slope at row k: three-point centred difference on a non-uniform grid
    // (one-sided at the ends).
    const auto slope = [&](std::size_t k) {
        if (k == 0) return (value(1) - value(0)) / (time(1) - time(0));
        if (k == n - 1) return (value(n - 1) - value(n - 2)) / (time(n - 1) - time(n - 2));
        const double h0 = time(k) - time(k - 1), h1 = time(k + 1) - time(k);
        return (h0 * h0 * (value(k + 1) - value(k)) + h1 * h1 * (value(k) - value(k - 1))) / (h0 * h1 * (h0 + h1));
    };
    const double h = time(i + 1) - time(i);
    if (!(h > 0)) return value(i);
    const double s = (t - time(i)) / h, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * value(i) + (s3 - 2 * s2 + s) * h * slope(i) + (-2 * s3 + 3 * s2) * value(i + 1) +
           (s3 - s2) * h * slope(i + 1);
}

std::optional<double> metricValue(const LaunchResult& run, const Metric& metric, std::string& why) {
    if (!metric.series) {
        const auto it = run.summary.find(metric.key);
        if (it == run.summary.end()) {
            why = fmt::format("the run has no summary key '{}'", metric.key);
            return std::nullopt;
        }
        if (!it->second) why = fmt::format("{} did not happen in the run", metric.key);
        return it->second;
    }
    const std::optional<double> te = eventTime(run, metric.event);
    if (!te) {
        why = fmt::format("{}: the run has no {} event", metric.describe(), metric.event);
        return std::nullopt;
    }
    const double t = *te + metric.at;
    const std::optional<double> v = seriesAt(run.series, metric.key, t);
    if (!v) why = fmt::format("{}: t = {:.4f} s is past the run's end ({:.4f} s)", metric.describe(), t,
                              run.series.rows.empty() ? 0.0 : run.series.rows.back()[run.series.index("t_s")]);
    return v;
}

}  // namespace catapult
