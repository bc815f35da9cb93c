#include "study/envelope.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/errors.h"
#include "model/reader.h"
#include "model/units.h"
#include "study/interrupt.h"
#include "study/launch.h"
#include "study/outputs.h"

namespace catapult {
namespace fs = std::filesystem;

std::pair<double, double> illinois(const std::function<double(double)>& g, double a, double ga, double b, double gb,
                                   double tol, int& evaluations) {
    const auto acceptable = [](double v) { return v >= 0; };
    if (acceptable(ga) == acceptable(gb)) throw std::invalid_argument("illinois: the bracket's ends are on one side");
    int side = 0;  // which end the last step replaced: −1 a, +1 b
    double width_before = std::abs(b - a);
    for (int k = 0; k < 200 && std::abs(b - a) > tol; ++k) {
        double c = b - gb * (b - a) / (gb - ga);
        // At least half the tolerance inside either end, so that a root
        // that close to an end is stepped over and the bracket closes; and
        // a bisection every third step that has not halved the bracket, so
        // that it shrinks at least geometrically.
        const double lo = std::min(a, b), hi = std::max(a, b), w = hi - lo;
        if (k % 3 == 2) {
            if (w > 0.5 * width_before) c = 0.5 * (a + b);
            width_before = w;
        }
        if (!std::isfinite(c)) c = 0.5 * (a + b);
        c = std::clamp(c, lo + std::min(0.5 * tol, 0.25 * w), hi - std::min(0.5 * tol, 0.25 * w));
        const double gc = g(c);
        ++evaluations;
        if (acceptable(gc) == acceptable(gb)) {
            b = c, gb = gc;
            if (side == +1) ga *= 0.5;
            side = +1;
        } else {
            a = c, ga = gc;
            if (side == -1) gb *= 0.5;
            side = -1;
        }
    }
    return {a, b};
}

namespace {

using Json = nlohmann::json;

// What a launch at one setting gave the search.
struct Trial {
    double speed = 0;
    double g = -1;                   // min over the limits of the margins; < 0 unacceptable
    std::string binding;             // the limit's key with the least margin (or why it failed)
    bool ran = false;
    std::map<std::string, std::optional<double>> summary;
};

class PointSearch {
public:
    PointSearch(const Study& study, const Envelope& env, std::string v0, std::string v1, const std::string& fidelity)
        : env_(env), v0_(std::move(v0)), v1_(std::move(v1)), base_(ModelDocument::load(study.model)) {
        applyOverrides(base_, env.overrides);
        applyOverrides(base_, {env.axes[0].path + "=" + v0_, env.axes[1].path + "=" + v1_});
        const std::string f = fidelity.empty() ? study.fidelity : fidelity;
        if (!f.empty()) base_.set("simulation@fidelity", f);
    }

    std::string where() const {
        return fmt::format("{} = {}, {} = {}", env_.axes[0].path, v0_, env_.axes[1].path, v1_);
    }
    const std::string& value0() const { return v0_; }
    const std::string& value1() const { return v1_; }

    ModelDocument documentAt(double speed) const {
        ModelDocument doc = base_;
        doc.set(env_.speed_path, units::format(speed, env_.speed_unit, 17));
        return doc;
    }

    const Trial& at(double speed) {
        const auto it = trials_.find(speed);
        if (it != trials_.end()) return it->second;
        Trial t;
        t.speed = speed;
        try {
            const ModelDocument doc = documentAt(speed);
            ModelSpec spec = readModel(doc);
            LaunchResult r = runLaunch(spec);
            // The sink off the bow needs the run to go on 3 s past lift-off:
            // a slow launch leaves the deck late, so it is run again, long
            // enough (the same launch, run further).
            const auto liftoff = r.summary.find("liftoff_time_s");
            const auto sink = r.summary.find("sink_off_bow_m");
            if (liftoff != r.summary.end() && liftoff->second && sink != r.summary.end() && !sink->second) {
                spec.simulation.t_end = *liftoff->second + kSinkOffBowWindow + 0.1;
                r = runLaunch(spec);
                ++launches_;
            }
            t.ran = true;
            t.summary = r.summary;
        } catch (const StoppedRun& e) {
            if (e.signal) throw Interrupted(e.signal, e.what());
            t.binding = std::string("the launch failed: ") + e.what();
        } catch (const InputError& e) {
            t.binding = std::string("the launch cannot be set up: ") + e.what();
        } catch (const RunError& e) {
            t.binding = std::string("the launch failed: ") + e.what();
        }
        if (t.ran) {
            t.g = std::numeric_limits<double>::infinity();
            for (const StudyLimit& l : env_.limits) {
                const auto v = t.summary.find(l.metric);
                double margin = -1;
                if (v != t.summary.end() && v->second && std::isfinite(*v->second)) {
                    const double q = *v->second;
                    const double up = std::isfinite(l.upper) ? (l.upper - q) / (l.upper != 0 ? std::abs(l.upper) : 1.0)
                                                             : std::numeric_limits<double>::infinity();
                    const double low = std::isfinite(l.lower) ? (q - l.lower) / (l.lower != 0 ? std::abs(l.lower) : 1.0)
                                                              : std::numeric_limits<double>::infinity();
                    margin = std::min(up, low);
                }
                if (margin < t.g) t.g = margin, t.binding = l.metric;
            }
        }
        ++launches_;
        return trials_.emplace(speed, std::move(t)).first->second;
    }

    // Why a trial is what it is: "sink_off_bow_m = 3.41 m against upper 3 m".
    std::string describe(const Trial& t) const {
        if (!t.ran) return t.binding;
        for (const StudyLimit& l : env_.limits) {
            if (l.metric != t.binding) continue;
            const auto v = t.summary.find(l.metric);
            const std::string value = v != t.summary.end() && v->second ? fmt::format("{:.4g} {}", *v->second, l.unit)
                                                                        : std::string("none (it did not happen)");
            std::string bound;
            if (std::isfinite(l.lower)) bound += fmt::format("lower {:g} {}", l.lower, l.unit);
            if (std::isfinite(l.upper)) bound += fmt::format("{}upper {:g} {}", bound.empty() ? "" : ", ", l.upper, l.unit);
            return fmt::format("{} = {} against {}", l.metric, value, bound);
        }
        return t.binding;
    }

    std::string speedText(double v) const { return units::format(v, env_.speed_unit); }

    int launches() const { return launches_; }

private:
    const Envelope& env_;
    std::string v0_, v1_;
    ModelDocument base_;
    std::map<double, Trial> trials_;
    int launches_ = 0;
};

std::vector<double> scanSpeeds(const Envelope& e) {
    std::vector<double> v;
    for (int i = 0; i < e.scan; ++i) v.push_back(e.from + (e.to - e.from) * i / (e.scan - 1));
    return v;
}

// Runs f(k) for k < n on `jobs` threads; the first exception is rethrown.
void parallel(std::size_t n, int jobs, const std::function<void(std::size_t)>& f) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex mutex;
    auto worker = [&] {
        for (;;) {
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (error) return;
            }
            const std::size_t k = next++;
            if (k >= n) return;
            try {
                f(k);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

std::string csvNumber(const std::optional<double>& v, double scale = 1) {
    return v ? fmt::format("{:.6g}", *v / scale) : std::string();
}

std::string envelopeCsv(const Envelope& e, const std::vector<EnvelopePoint>& points, const std::vector<bool>& done) {
    const std::string u = e.speed_unit;
    std::string text = csvField(e.axes[0].path) + "," + csvField(e.axes[1].path) + "," +
                       csvField("lowest " + e.speed_path + " [" + u + "]") + ",lowest_binding,achieved_end_speed_mps," +
                       "motor_power_limited_time_s,motor_voltage_limited_time_s,sink_off_bow_m," +
                       csvField("highest " + e.speed_path + " [" + u + "]") + ",highest_binding,launches\n";
    const double scale = units::parseUnit(u).scale;
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (!done[k]) continue;
        const EnvelopePoint& p = points[k];
        text += fmt::format("{},{},{},{},{:.6g},{:.4g},{:.4g},{:.4g},{},{},{}\n", csvField(p.value0), csvField(p.value1),
                            csvNumber(p.lowest, scale), p.lowest_binding, p.achieved_end_speed, p.power_limited_time,
                            p.voltage_limited_time, p.sink, csvNumber(p.highest, scale), p.highest_binding, p.launches);
    }
    return text;
}

}  // namespace

EnvelopeResult runEnvelope(const Study& study, const EnvelopeOptions& options) {
    if (!study.envelope) throw std::logic_error("runEnvelope: not an envelope study");
    const Envelope& env = *study.envelope;
    std::vector<std::unique_ptr<PointSearch>> searches;
    for (const std::string& v0 : env.axes[0].values)
        for (const std::string& v1 : env.axes[1].values)
            searches.push_back(std::make_unique<PointSearch>(study, env, v0, v1, options.fidelity));
    const std::vector<double> scan = scanSpeeds(env);

    // 1. The scans, every point's, before anything is written: a point they
    // cannot bracket is bad input.
    // (Each point's scan runs on one thread, in order.)
    parallel(searches.size(), options.jobs, [&](std::size_t k) {
        for (double v : scan) (void)searches[k]->at(v);
    });
    for (const auto& s : searches) {
        const Trial& first = s->at(scan.front());
        if (first.g >= 0)
            throw InputError(study.file, env.line,
                             fmt::format("the envelope's bracket does not hold the lowest setting at {}: the launch at "
                                         "from = {} already meets every limit (the closest: {}); lower from",
                                         s->where(), s->speedText(env.from), s->describe(first)));
        bool any = false;
        for (double v : scan) any = any || s->at(v).g >= 0;
        if (!any)
            throw InputError(study.file, env.line,
                             fmt::format("the envelope's bracket never changes sign at {}: no setting from {} to {} "
                                         "meets every limit (at to: {}); raise to or relax the limits",
                                         s->where(), s->speedText(env.from), s->speedText(env.to), s->describe(s->at(scan.back()))));
    }

    // 2. The roots, point by point on the threads, envelope.csv as they end.
    fs::create_directories(options.out);
    EnvelopeResult result;
    result.points.resize(searches.size());
    std::vector<bool> done(searches.size(), false);
    std::mutex mutex;
    int finished = 0;
    parallel(searches.size(), options.jobs, [&](std::size_t k) {
        PointSearch& s = *searches[k];
        EnvelopePoint p;
        p.value0 = s.value0();
        p.value1 = s.value1();
        std::size_t first = 0;
        while (s.at(scan[first]).g < 0) ++first;
        int evaluations = 0;
        const auto g = [&](double v) { return s.at(v).g; };
        const auto low = illinois(g, scan[first - 1], s.at(scan[first - 1]).g, scan[first], s.at(scan[first]).g,
                                  env.tolerance, evaluations);
        const Trial& lowest = s.at(low.second);
        p.lowest = low.second;
        p.below_lowest = low.first;
        p.lowest_binding = lowest.binding;
        const auto value = [&](const Trial& t, const char* key) {
            const auto it = t.summary.find(key);
            return it != t.summary.end() && it->second ? *it->second : std::numeric_limits<double>::quiet_NaN();
        };
        p.achieved_end_speed = value(lowest, "end_speed_mps");
        p.sink = value(lowest, "sink_off_bow_m");
        p.power_limited_time = value(lowest, "motor_power_limited_time_s");
        p.voltage_limited_time = value(lowest, "motor_voltage_limited_time_s");
        std::size_t last = first;
        while (last + 1 < scan.size() && s.at(scan[last + 1]).g >= 0) ++last;
        if (last + 1 < scan.size()) {
            const auto high = illinois(g, scan[last], s.at(scan[last]).g, scan[last + 1], s.at(scan[last + 1]).g,
                                       env.tolerance, evaluations);
            p.highest = high.first;
            p.highest_binding = s.at(high.second).binding;
        }
        p.launches = s.launches();
        std::lock_guard<std::mutex> lock(mutex);
        result.points[k] = p;
        done[k] = true;
        writeFileAtomic((fs::path(options.out) / "envelope.csv").string(), envelopeCsv(env, result.points, done));
        ++finished;
        if (options.progress) options.progress(s.where(), "ok", finished);
    });
    for (const auto& s : searches) result.launches += s->launches();

    // 3. The corners at full fidelity, at their lowest setting.
    const std::string verify = options.verify.empty() ? env.verify : options.verify;
    Json corners = Json::array();
    if (verify == "full") {
        const std::size_t n1 = env.axes[1].values.size();
        std::vector<std::size_t> corner_points{0, n1 - 1, searches.size() - n1, searches.size() - 1};
        std::sort(corner_points.begin(), corner_points.end());
        corner_points.erase(std::unique(corner_points.begin(), corner_points.end()), corner_points.end());
        std::vector<Json> rows(corner_points.size());
        // One at a time: a full-fidelity launch keeps both cores busy itself.
        for (std::size_t c = 0; c < corner_points.size(); ++c) {
            const std::size_t k = corner_points[c];
            PointSearch& s = *searches[k];
            const EnvelopePoint& p = result.points[k];
            ModelDocument doc = s.documentAt(*p.lowest);
            doc.set("simulation@fidelity", "full");
            Json row = {{env.axes[0].path, p.value0}, {env.axes[1].path, p.value1},
                        {"setting", units::format(*p.lowest, env.speed_unit, 6)}};
            try {
                const LaunchResult r = runLaunch(readModel(doc));
                Json keys = Json::object();
                bool acceptable = true;
                for (const StudyLimit& l : env.limits) {
                    const auto full = r.summary.find(l.metric);
                    const auto reduced = s.at(*p.lowest).summary.find(l.metric);
                    const std::optional<double> fv = full != r.summary.end() ? full->second : std::nullopt;
                    const std::optional<double> rv = reduced != s.at(*p.lowest).summary.end() ? reduced->second : std::nullopt;
                    keys[l.metric] = {{"reduced", rv ? Json(*rv) : Json(nullptr)}, {"full", fv ? Json(*fv) : Json(nullptr)}};
                    acceptable = acceptable && fv && *fv >= l.lower && *fv <= l.upper;
                }
                row["limits"] = keys;
                row["acceptable_at_full_fidelity"] = acceptable;
            } catch (const StoppedRun& e) {
                if (e.signal) throw Interrupted(e.signal, e.what());
                row["error"] = e.what();
            } catch (const std::exception& e) {
                row["error"] = e.what();
            }
            rows[c] = row;
            if (options.progress) options.progress(s.where() + " at full fidelity", "ok", finished);
        }
        corners = rows;
    }

    Json j;
    j["study"] = study.file;
    j["speed_path"] = env.speed_path;
    j["unit"] = env.speed_unit;
    const double scale = units::parseUnit(env.speed_unit).scale;
    j["from"] = env.from / scale;
    j["to"] = env.to / scale;
    j["tolerance"] = env.tolerance / scale;
    j["axes"] = {env.axes[0].path, env.axes[1].path};
    Json limits = Json::array();
    for (const StudyLimit& l : env.limits)
        limits.push_back({{"metric", l.metric}, {"unit", l.unit},
                          {"lower", std::isfinite(l.lower) ? Json(l.lower) : Json(nullptr)},
                          {"upper", std::isfinite(l.upper) ? Json(l.upper) : Json(nullptr)}, {"reason", l.reason}});
    j["limits"] = limits;
    Json points = Json::array();
    for (const EnvelopePoint& p : result.points) {
        // The motor's limit stopped the shuttle short of the setting when the
        // achieved end speed falls below it by more than the search's resolution.
        // What set the end speed: the setting (the programmed thrust it
        // derives), or the motor's power or voltage limit where the motor
        // ran at it during the stroke and so gave less than the programme.
        std::string limited_by = "setting";
        if (p.power_limited_time > 0 && p.voltage_limited_time > 0) limited_by = "motor power and voltage limits";
        else if (p.power_limited_time > 0) limited_by = "motor power limit";
        else if (p.voltage_limited_time > 0) limited_by = "motor voltage limit";
        points.push_back({{env.axes[0].path, p.value0},
                          {env.axes[1].path, p.value1},
                          {"lowest", p.lowest ? Json(*p.lowest / scale) : Json(nullptr)},
                          {"lowest_binding", p.lowest_binding},
                          {"achieved_end_speed_mps", p.achieved_end_speed},
                          {"end_speed_limited_by", limited_by},
                          {"motor_power_limited_time_s", p.power_limited_time},
                          {"motor_voltage_limited_time_s", p.voltage_limited_time},
                          {"sink_off_bow_m", p.sink},
                          {"highest", p.highest ? Json(*p.highest / scale) : Json(nullptr)},
                          {"highest_binding", p.highest_binding},
                          {"launches", p.launches}});
    }
    j["points"] = points;
    j["launches"] = result.launches;
    j["corners_full_fidelity"] = corners;
    writeFileAtomic((fs::path(options.out) / "envelope.json").string(), j.dump(2) + "\n");
    return result;
}

}  // namespace catapult
