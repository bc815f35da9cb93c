#include "study/optimize.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <mutex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/errors.h"
#include "model/reader.h"
#include "model/strict_xml.h"
#include "model/units.h"
#include "study/interrupt.h"
#include "study/launch.h"
#include "study/outputs.h"
#include "study/run_metrics.h"
#include "subsystems/common/fnv_hash.h"

namespace catapult {
namespace fs = std::filesystem;
namespace {

// One launch at x and what the optimiser reads from it.
struct Evaluation {
    bool ok = false;
    bool ran = false;                // the launch itself succeeded
    int signal = 0;                  // the launch was stopped by this signal (not a result: never kept)
    std::string message;             // why it failed
    int line = 0;                    // the study line of a metric the run could not give
    double objective = 0;
    std::vector<double> terms;       // each objective metric's value, in its unit, in study order
    std::vector<double> weights;     // ∂f/∂term at this point (the chain rule's factors)
    std::vector<double> constraints; // each constraint's metric value, in its unit
    LaunchResult run;
};

class LaunchEvaluator {
public:
    static constexpr double kAccuracy = 1e-7;

    LaunchEvaluator(const OptimizationStudy& study, const std::string& fidelity)
        : study_(study), base_(ModelDocument::load(study.model)) {
        applyOverrides(base_, study.overrides);
        // Finite differences of metrics need the integrator's error well
        // below the step's effect: at the model's 1e-5 the central slopes of
        // the pitch rate moved by 3-6 % between steps of 1e-3 and 2.5e-4 of
        // the variables' scales, at 1e-7 by 0.1 % (tests/test_optimize).
        bool accuracy_set = false;
        for (const std::string& o : study.overrides) accuracy_set = accuracy_set || o.rfind("simulation@accuracy=", 0) == 0;
        if (!accuracy_set && readModel(base_).simulation.accuracy > kAccuracy) base_.set("simulation@accuracy", units::format(kAccuracy, ""));
        const std::string f = fidelity.empty() ? study.fidelity : fidelity;
        if (!f.empty()) base_.set("simulation@fidelity", f);
    }

    // The model with x written in, 17 significant digits: a finite-difference
    // step must not be rounded away.
    ModelDocument documentAt(const std::vector<double>& x) const {
        ModelDocument doc = base_;
        for (std::size_t i = 0; i < x.size(); ++i)
            doc.set(study_.variables[i].path, units::format(x[i], study_.variables[i].unit, 17));
        return doc;
    }

    Evaluation evaluate(const std::vector<double>& x) const {
        Evaluation e;
        if ((e.signal = pendingInterrupt()) != 0) {
            e.message = "not run: interrupted by " + signalName(e.signal);
            return e;
        }
        try {
            e.run = runLaunch(readModel(documentAt(x)));
        } catch (const StoppedRun& err) {
            e.signal = err.signal;  // 0: the launch went wrong, a result like any other
            e.message = err.what();
            return e;
        } catch (const std::exception& err) {
            e.message = err.what();
            return e;
        }
        e.ran = true;
        std::string why;
        // Each metric q_k of a term adds per·φ(q_k) to f (per = 1/N over the
        // term's N metrics) and per·φ'(q_k) to its chain-rule weights.
        for (const ObjectiveTerm& t : study_.objective) {
            const double per = 1.0 / static_cast<double>(t.metrics.size());
            for (std::size_t k = 0; k < t.metrics.size(); ++k) {
                const std::optional<double> v = metricValue(e.run, t.metrics[k], why);
                if (!v) {
                    e.message = why;
                    e.line = t.metrics[k].line;
                    return e;
                }
                double phi = 0, slope = 0;
                switch (t.kind) {
                case ObjectiveTerm::Kind::Target:
                case ObjectiveTerm::Kind::Profile: {
                    const double r = (*v - t.values[k]) / t.scale;
                    phi = r * r;
                    slope = 2 * r / t.scale;
                    break;
                }
                case ObjectiveTerm::Kind::Minimize: phi = *v / t.scale, slope = 1 / t.scale; break;
                case ObjectiveTerm::Kind::Maximize: phi = -*v / t.scale, slope = -1 / t.scale; break;
                }
                e.terms.push_back(*v);
                e.weights.push_back(per * slope);
                e.objective += per * phi;
            }
        }
        for (const OptimizationConstraint& c : study_.constraints) {
            const std::optional<double> v = metricValue(e.run, c.metric, why);
            if (!v) {
                e.message = why;
                e.line = c.line;
                return e;
            }
            e.constraints.push_back(*v);
        }
        e.ok = true;
        return e;
    }

    /// The model every launch starts from (the study's overrides, accuracy and fidelity in it).
    const ModelDocument& base() const { return base_; }

private:
    const OptimizationStudy& study_;
    ModelDocument base_;
};

std::string number(double v) { return fmt::format("{:.10g}", v); }

// history.csv, rewritten whole (atomically) as each evaluation ends.
class History {
public:
    History(const OptimizationStudy& study, std::string path) : path_(std::move(path)) {
        header_ = "evaluation,purpose,ok";
        for (const DesignVariable& v : study.variables)
            header_ += "," + csvField(v.path + (v.unit.empty() ? "" : " [" + v.unit + "]"));
        header_ += ",objective";
        for (const ObjectiveTerm& t : study.objective)
            for (const Metric& m : t.metrics) header_ += "," + csvField(m.describe() + (m.unit.empty() ? "" : " [" + m.unit + "]"));
        for (const OptimizationConstraint& c : study.constraints)
            header_ += "," + csvField(c.metric.describe() + (c.metric.unit.empty() ? "" : " [" + c.metric.unit + "]"));
        header_ += ",message\n";
        for (const ObjectiveTerm& t : study.objective) metrics_ += t.metrics.size();
        metrics_ += study.constraints.size();
        units_.reserve(study.variables.size());
        for (const DesignVariable& v : study.variables) units_.push_back(units::parseUnit(v.unit).scale);
    }

    void add(int evaluation, const std::string& purpose, const std::vector<double>& x, const Evaluation& e) {
        std::string row = fmt::format("{},{},{}", evaluation, purpose, e.ok ? 1 : 0);
        for (std::size_t i = 0; i < x.size(); ++i) row += "," + number(x[i] / units_[i]);
        row += "," + (e.ok ? number(e.objective) : std::string());
        std::size_t written = 0;
        for (double v : e.terms) row += "," + number(v), ++written;
        for (double v : e.constraints) row += "," + number(v), ++written;
        for (; written < metrics_; ++written) row += ",";
        row += "," + csvField(e.message) + "\n";
        rows_ += row;
        writeFileAtomic(path_, header_ + rows_);
    }

private:
    std::string path_, header_, rows_;
    std::size_t metrics_ = 0;
    std::vector<double> units_;
};

// The run's summary as its run folder's summary.json has it.
nlohmann::json summaryOf(const LaunchResult& r) { return nlohmann::json::parse(summaryJson(r)); }

// An evaluation as launches.json holds it: every number exact (doubles
// round-trip through JSON; a non-finite one is written as null and read as NaN).
nlohmann::json evaluationJson(const std::string& purpose, const std::vector<double>& x, const Evaluation& e) {
    return {{"purpose", purpose}, {"x", x},          {"ok", e.ok},           {"ran", e.ran},
            {"message", e.message}, {"line", e.line}, {"objective", e.objective}, {"terms", e.terms},
            {"weights", e.weights}, {"constraints", e.constraints}};
}

double jsonNumber(const nlohmann::json& v) {
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

std::vector<double> jsonNumbers(const nlohmann::json& v) {
    std::vector<double> out;
    for (const nlohmann::json& item : v) out.push_back(jsonNumber(item));
    return out;
}

// The launches of an optimisation (launches.json beside history.csv): each
// distinct x the solver asked for and what its launch gave, rewritten whole
// (atomically) as launches end, under the fingerprint of the problem they
// were made for. `catapult optimize --resume` serves the solver from it:
// the solver, given the same values at the same points, takes the same path
// (launches are repeatable bit for bit), so it retraces the interrupted
// solve without a launch and goes on from where that stopped.
class LaunchBook {
public:
    LaunchBook(std::string path, std::string fingerprint) : path_(std::move(path)), fingerprint_(std::move(fingerprint)) {}

    // The entries of an earlier solve in the folder; InputError when they
    // were made for another problem. None when there is no book.
    std::vector<std::pair<std::vector<double>, Evaluation>> load() const {
        std::vector<std::pair<std::vector<double>, Evaluation>> entries;
        if (!fs::exists(path_)) return entries;
        nlohmann::json j;
        try {
            std::ifstream in(path_);
            j = nlohmann::json::parse(in);
            if (j.at("fingerprint").get<std::string>() != fingerprint_)
                throw InputError(path_, 0,
                                 "these launches were made for another problem (the study, its model or the "
                                 "fidelity changed since): run without --resume to start afresh");
            for (const nlohmann::json& row : j.at("launches")) {
                Evaluation e;
                e.ok = row.at("ok").get<bool>();
                e.ran = row.at("ran").get<bool>();
                e.message = row.at("message").get<std::string>();
                e.line = row.at("line").get<int>();
                e.objective = jsonNumber(row.at("objective"));
                e.terms = jsonNumbers(row.at("terms"));
                e.weights = jsonNumbers(row.at("weights"));
                e.constraints = jsonNumbers(row.at("constraints"));
                entries.emplace_back(jsonNumbers(row.at("x")), std::move(e));
            }
        } catch (const nlohmann::json::exception& err) {
            throw InputError(path_, 0, fmt::format("not a launch book of catapult optimize ({}): run without --resume "
                                                   "to start afresh",
                                                   err.what()));
        }
        return entries;
    }

    void keep(const std::vector<double>& x, const std::string& purpose, const Evaluation& e) {
        rows_.push_back(evaluationJson(purpose, x, e));
    }
    void save() const {
        // A launch a line.
        std::string text = "{\"fingerprint\": " + nlohmann::json(fingerprint_).dump() + ",\n \"launches\": [";
        for (std::size_t k = 0; k < rows_.size(); ++k) text += (k ? ",\n  " : "\n  ") + rows_[k].dump();
        writeFileAtomic(path_, text + "\n ]}\n");
    }

private:
    std::string path_, fingerprint_;
    std::vector<nlohmann::json> rows_;
};

// The solver's evaluations served from launches, each distinct x launched
// once (the solver asks again for points of its line search and its
// stencils), and recorded in the history in the order the solver saw them.
// With `resumed` entries (an interrupted solve's launches) the points they
// hold are served from them, and recorded as if launched now. A launch
// stopped by a signal is not kept: the evaluation stops the solve
// (Interrupted, from the recorder, which solveNlp rethrows).
class EvaluationCache {
public:
    EvaluationCache(const OptimizationStudy& study, const LaunchEvaluator& evaluator, History& history, LaunchBook& book,
                    const std::vector<double>& start, const Evaluation& first,
                    const std::vector<std::pair<std::vector<double>, Evaluation>>& resumed, bool progress)
        : study_(study), evaluator_(evaluator), history_(history), book_(book), show_(progress && isatty(fileno(stderr))) {
        for (const auto& [x, e] : resumed) {
            if (x == start) continue;
            seen_.emplace(x, e);
            earlier_.insert(x);
        }
        seen_.emplace(start, first);
        book_.keep(start, "start", first);
        book_.save();
        // The solver's first call is at the start, already run: served from
        // `seen_`, not a launch, and not a row of the history.
    }

    // Launches: the start and every distinct point the solver asked for.
    int recorded() const { return recorded_; }
    // Of those, the ones served from the interrupted solve's launches.
    int resumed() const { return resumed_; }

    NlpEvaluator evaluator() {
        return [this](const std::vector<double>& x, NlpValues& out) { return evaluate(x, out); };
    }
    std::function<void(const NlpRecord&)> recorder() {
        return [this](const NlpRecord& r) { record(r); };
    }
    void endProgress() const {
        if (show_) std::fprintf(stderr, "\n");
    }

private:
    bool evaluate(const std::vector<double>& x, NlpValues& out) {
        Evaluation e;
        bool known = false;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            const auto it = seen_.find(x);
            if (it != seen_.end()) {
                e = it->second;
                known = true;
                // An earlier solve's launch, asked for the first time now, is
                // recorded as a launch; a second ask is a repeat, as usual.
                if (!earlier_.count(x)) ++served_[x];
            }
        }
        if (!known) {
            e = evaluator_.evaluate(x);
            e.run = {};
            std::lock_guard<std::mutex> lock(mutex_);
            if (e.signal)
                stopped_[x] = e;
            else
                seen_.emplace(x, e);
        }
        if (!e.ok) return false;
        out.objective = e.objective;
        out.terms = e.terms;
        out.term_weights = e.weights;
        out.constraints.resize(study_.constraints.size());
        for (std::size_t j = 0; j < study_.constraints.size(); ++j)
            out.constraints[j] = e.constraints[j] / study_.constraints[j].scale;
        return true;
    }

    void record(const NlpRecord& r) {
        Evaluation e;
        bool earlier = false;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            const auto stopped = stopped_.find(r.x);
            if (stopped != stopped_.end()) {
                const Evaluation s = stopped->second;
                stopped_.erase(stopped);
                throw Interrupted(s.signal, s.message);
            }
            const auto hit = served_.find(r.x);
            if (hit != served_.end() && hit->second > 0) {
                --hit->second;
                return;
            }
            e = seen_.at(r.x);
            earlier = earlier_.erase(r.x) > 0;
            ++recorded_;
            if (earlier) ++resumed_;
        }
        history_.add(recorded_, r.purpose, r.x, e);
        book_.keep(r.x, r.purpose, e);
        book_.save();
        if (show_)
            std::fprintf(stderr, "\revaluation %d (%s%s): %s   ", recorded_, r.purpose.c_str(),
                         earlier ? ", from the interrupted solve" : "",
                         e.ok ? fmt::format("f = {:.6g}", e.objective).c_str() : "failed");
    }

    const OptimizationStudy& study_;
    const LaunchEvaluator& evaluator_;
    History& history_;
    LaunchBook& book_;
    const bool show_;
    std::mutex mutex_;
    std::map<std::vector<double>, Evaluation> seen_;     // evaluations by x (the solver's record has only f and g)
    std::map<std::vector<double>, int> served_;
    std::set<std::vector<double>> earlier_;              // points of seen_ from the interrupted solve, not yet asked
    std::map<std::vector<double>, Evaluation> stopped_;  // launches a signal stopped, not yet recorded
    int recorded_ = 1;
    int resumed_ = 0;
};

// The optimum run at the verify fidelity into out/verify (through
// verify.partial), and its metrics beside the prediction's: result.json's
// "verify". A run that fails leaves no verify/ and says why.
nlohmann::json verifyOptimum(const OptimizationStudy& study, const ModelDocument& optimum,
                             const Evaluation& predicted, const std::string& fidelity, const std::string& out,
                             OptimizeResult& result) {
    ModelDocument doc = optimum;
    doc.set("simulation@fidelity", fidelity);
    const fs::path dir = fs::path(out) / "verify", partial = fs::path(out) / "verify.partial";
    fs::remove_all(partial);
    try {
        const LaunchResult r = runLaunch(readModel(doc));
        writeRunFolder(partial.string(), r, doc.text());
        fs::remove_all(dir);
        fs::rename(partial, dir);
        result.verified = true;
        nlohmann::json verify = {{"fidelity", fidelity}, {"summary", summaryOf(r)}};
        nlohmann::json compare = nlohmann::json::array();
        std::string why;
        std::size_t k = 0;
        const auto add = [&](const Metric& m, std::optional<double> reduced) {
            const std::optional<double> full = metricValue(r, m, why);
            compare.push_back({{"metric", m.describe()}, {"unit", m.unit},
                               {"predicted", reduced ? nlohmann::json(*reduced) : nlohmann::json(nullptr)},
                               {"verified", full ? nlohmann::json(*full) : nlohmann::json(nullptr)}});
        };
        for (const ObjectiveTerm& t : study.objective)
            for (const Metric& m : t.metrics) {
                add(m, predicted.ok ? std::optional<double>(predicted.terms[k]) : std::nullopt);
                ++k;
            }
        for (std::size_t j = 0; j < study.constraints.size(); ++j)
            add(study.constraints[j].metric, predicted.ok ? std::optional<double>(predicted.constraints[j]) : std::nullopt);
        verify["metrics"] = compare;
        return verify;
    } catch (const StoppedRun& err) {
        fs::remove_all(partial);
        if (err.signal) throw Interrupted(err.signal, err.what());  // not a verdict on the optimum
        result.verify_error = err.what();
        return {{"fidelity", fidelity}, {"error", result.verify_error}};
    } catch (const std::exception& err) {
        fs::remove_all(partial);
        result.verify_error = err.what();
        return {{"fidelity", fidelity}, {"error", result.verify_error}};
    }
}

// result.json's variables: bounds, start and optimum in their units, and the
// bound the optimum sits on.
nlohmann::json variablesJson(const OptimizationStudy& study, const std::vector<double>& x) {
    nlohmann::json vars = nlohmann::json::array();
    for (std::size_t i = 0; i < study.variables.size(); ++i) {
        const DesignVariable& v = study.variables[i];
        const double u = units::parseUnit(v.unit).scale;
        const double tol = 1e-6 * (v.upper - v.lower);
        vars.push_back({{"path", v.path}, {"unit", v.unit}, {"lower", v.lower / u}, {"upper", v.upper / u},
                        {"start", v.start / u}, {"optimum", x[i] / u},
                        {"at_bound", x[i] <= v.lower + tol ? "lower" : x[i] >= v.upper - tol ? "upper" : ""}});
    }
    return vars;
}

// result.json's constraints: bounds, the optimum's value and whether active.
nlohmann::json constraintsJson(const OptimizationStudy& study, const Evaluation& predicted) {
    nlohmann::json cons = nlohmann::json::array();
    for (std::size_t c = 0; c < study.constraints.size(); ++c) {
        const OptimizationConstraint& k = study.constraints[c];
        nlohmann::json row = {{"metric", k.metric.describe()}, {"unit", k.metric.unit},
                              {"lower", std::isfinite(k.lower) ? nlohmann::json(k.lower) : nlohmann::json(nullptr)},
                              {"upper", std::isfinite(k.upper) ? nlohmann::json(k.upper) : nlohmann::json(nullptr)}};
        if (predicted.ok) {
            const double v = predicted.constraints[c];
            const double tol = 1e-3 * k.scale;
            row["value"] = v;
            row["active"] = (std::isfinite(k.lower) && v <= k.lower + tol) || (std::isfinite(k.upper) && v >= k.upper - tol);
        }
        cons.push_back(row);
    }
    return cons;
}

}  // namespace

OptimizeResult runOptimization(const OptimizationStudy& study, const OptimizeOptions& options) {
    const auto wall_start = std::chrono::steady_clock::now();
    const auto wall_time = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
    const LaunchEvaluator evaluator(study, options.fidelity);
    const std::size_t n = study.variables.size();

    // The problem the launches answer: the study file, and the model they
    // start from (its overrides, accuracy and fidelity written in).
    LaunchBook book((fs::path(options.out) / "launches.json").string(),
                    fnv1a64Hex(readXmlFile(study.file, "optimisation study") + "\n" + evaluator.base().text()));
    const std::vector<std::pair<std::vector<double>, Evaluation>> resumed =
        options.resume ? book.load() : std::vector<std::pair<std::vector<double>, Evaluation>>{};

    std::vector<double> start(n);
    for (std::size_t i = 0; i < n; ++i) start[i] = study.variables[i].start;
    Evaluation first;
    const auto earlier_start = std::find_if(resumed.begin(), resumed.end(), [&](const auto& r) { return r.first == start; });
    if (earlier_start != resumed.end()) {
        first = earlier_start->second;
    } else {
        first = evaluator.evaluate(start);
        if (first.signal) throw Interrupted(first.signal, "the launch at the study's start: " + first.message);
    }
    if (!first.ran) throw RunError("the launch at the study's start does not run: " + first.message);
    if (!first.ok)
        throw InputError(study.file, first.line, "the run at the start never reaches it: " + first.message);

    fs::create_directories(options.out);
    // A folder of an earlier optimisation is this one's now: its verify/
    // must not stand beside a result that did not make it.
    fs::remove_all(fs::path(options.out) / "verify");
    fs::remove(fs::path(options.out) / "result.json");
    History history(study, (fs::path(options.out) / "history.csv").string());
    history.add(1, "start", start, first);
    EvaluationCache cache(study, evaluator, history, book, start, first, resumed, options.progress);

    std::vector<NlpVariable> variables;
    for (const DesignVariable& v : study.variables) variables.push_back({v.path, v.lower, v.upper, v.start, v.scale});
    std::vector<NlpConstraint> constraints;
    for (const OptimizationConstraint& c : study.constraints)
        constraints.push_back({c.metric.describe(), c.lower / c.scale, c.upper / c.scale});
    NlpSettings settings = study.settings;
    settings.jobs = std::max(1, options.jobs);
    OptimizeResult out;

    nlohmann::json j;
    j["study"] = study.file;
    j["jobs"] = settings.jobs;
    // Stopped by a signal: result.json says so, with the launches made
    // (history.csv, launches.json) and how to go on.
    const auto interrupted = [&](const Interrupted& stop, const std::string& during) {
        cache.endProgress();
        j["status"] = "interrupted";
        j["status_message"] = fmt::format("{} during {}; catapult optimize {} --resume --out {} goes on from there",
                                          stop.what(), during, study.file, options.out);
        j["success"] = false;
        j["evaluations"] = cache.recorded();
        j["resumed_evaluations"] = cache.resumed();
        j["wall_time_s"] = wall_time();
        writeFileAtomic((fs::path(options.out) / "result.json").string(), j.dump(2) + "\n");
    };
    try {
        out.nlp = solveNlp(variables, constraints, cache.evaluator(), settings, cache.recorder());
    } catch (const Interrupted& stop) {
        interrupted(stop, "the solve");
        throw;
    }
    cache.endProgress();
    out.nlp.evaluations = cache.recorded();

    // The optimum: its model, its run at the study's fidelity (the prediction)
    // and at the verify fidelity.
    const std::vector<double>& x = out.nlp.x.empty() ? start : out.nlp.x;
    ModelDocument optimum = evaluator.documentAt(x);
    j["variables"] = variablesJson(study, x);
    j["iterations"] = out.nlp.iterations;
    const Evaluation predicted = evaluator.evaluate(x);
    if (predicted.signal) {
        const Interrupted stop(predicted.signal, predicted.message);
        interrupted(stop, "the launch of the optimum");
        throw stop;
    }
    const std::string verify_fidelity = options.verify.empty() ? study.verify : options.verify;
    nlohmann::json verify;
    try {
        verify = verify_fidelity == "none" ? nlohmann::json(nullptr)
                                           : verifyOptimum(study, optimum, predicted, verify_fidelity, options.out, out);
    } catch (const Interrupted& stop) {
        interrupted(stop, "the verification run of the optimum");
        throw;
    }

    j["status"] = out.nlp.status_name;
    j["status_code"] = out.nlp.status;
    j["status_message"] = out.nlp.status_message;
    j["success"] = out.nlp.success;
    j["objective"] = predicted.ok ? nlohmann::json(predicted.objective) : nlohmann::json(nullptr);
    j["constraints"] = constraintsJson(study, predicted);
    j["evaluations"] = out.nlp.evaluations;
    j["resumed_evaluations"] = cache.resumed();
    j["wall_time_s"] = wall_time();
    j["prediction"] = predicted.ok ? nlohmann::json{{"fidelity", predicted.run.fidelity}, {"summary", summaryOf(predicted.run)}}
                                   : nlohmann::json{{"error", predicted.message}};
    j["verify"] = verify;

    optimum.save((fs::path(options.out) / "optimum.xml").string());
    writeFileAtomic((fs::path(options.out) / "result.json").string(), j.dump(2) + "\n");
    return out;
}

}  // namespace catapult
