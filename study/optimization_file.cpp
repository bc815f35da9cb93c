#include "study/optimization_file.h"

#include "model/strict_xml.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "model/errors.h"
#include "model/reader.h"
#include "model/schema.h"
#include "model/units.h"
#include "study/study_schema.h"
#include "study/xml_input.h"

namespace catapult {

const std::vector<std::string>& optimizableSummaryKeys() {
    static const std::vector<std::string> keys{
        "release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps", "stroke_length_m",
        "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m", "max_mlg_stroke_m", "min_pitch_deg_first_1s",
        "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end", "climb_speed_end_mps", "height_end_m",
        "release_load_N", "separation_time_s", "nlg_liftoff_time_s", "min_tail_clearance_m",
        "max_tail_bumper_force_N", "hookup_nlg_stroke_m", "hookup_holdback_force_N", "sink_off_bow_m",
        "sink_off_bow_time_s", "bow_airspeed_mps", "work_catapult_J", "motor_power_limited_time_s",
        "motor_voltage_limited_time_s"};
    return keys;
}

const std::vector<std::string>& optimizableSeriesColumns() {
    static const std::vector<std::string> columns{
        "x_m", "h_m", "vx_mps", "vz_mps", "ax_mps2", "pitch_deg", "pitch_rate_dps", "nlg_force_N", "mlg_force_N",
        "nlg_stroke_m", "mlg_stroke_m", "holdback_force_N", "launch_bar_force_N", "catapult_force_N",
        "airspeed_mps", "alpha_deg", "az_mps2", "nlg_strut_force_N", "nlg_tyre_deflection_m",
        "mlg_tyre_deflection_m", "launch_bar_angle_deg", "shuttle_x_m", "shuttle_v_mps", "lift_N", "drag_N",
        "tail_clearance_m"};
    return columns;
}

const std::vector<std::string>& optimizationEvents() {
    static const std::vector<std::string> names{"start", "release", "stroke_end", "separation", "nlg_liftoff", "liftoff"};
    return names;
}

namespace {

using tinyxml2::XMLElement;

const std::vector<std::string>& summaryKeys() { return optimizableSummaryKeys(); }
const std::vector<std::string>& seriesColumns() { return optimizableSeriesColumns(); }

const std::vector<std::string>& events() { return optimizationEvents(); }

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

class OptimizationReader : XmlInput {
public:
    explicit OptimizationReader(std::string file) : XmlInput(std::move(file)) {}

    // A value of dimension `unit`'s, returned in `unit` (a bare number is in `unit`).
    double quantity(const XMLElement* e, const char* attribute, const std::string& unit, const std::string& meaning) const {
        const std::string text = required(e, attribute, meaning);
        try {
            const units::Unit u = units::parseUnit(unit);
            return units::toSI(text, u.dimension, unit) / u.scale;
        } catch (const units::ValueError& err) {
            fail(e, fmt::format("<{}> attribute '{}': {} (in {}{})", e->Name(), attribute, err.what(),
                                unit.empty() ? "a plain number" : unit, unit.empty() ? "" : " or another unit of its kind"));
        }
    }

    double positiveQuantity(const XMLElement* e, const char* attribute, const std::string& unit, const std::string& meaning) const {
        const double v = quantity(e, attribute, unit, meaning);
        if (!(v > 0)) fail(e, fmt::format("<{}> attribute '{}': {} is not > 0", e->Name(), attribute, required(e, attribute, meaning)));
        return v;
    }

    // A series column at a time after an event: `series` and `event` read
    // from `where`, `at` from `when` (the same element, or a profile's point).
    Metric seriesMetric(const XMLElement* where, const XMLElement* when) const {
        Metric m;
        m.line = when->GetLineNum();
        m.series = true;
        m.key = required(where, "series", "a time-series column, e.g. pitch_rate_dps");
        if (std::find(seriesColumns().begin(), seriesColumns().end(), m.key) == seriesColumns().end())
            fail(where, fmt::format("<{}> series '{}' is not a column of the run{}", where->Name(), m.key,
                                    schema::suggest(m.key, seriesColumns())));
        m.event = where->Attribute("event") ? trimmed(where->Attribute("event")) : std::string("start");
        if (std::find(events().begin(), events().end(), m.event) == events().end())
            fail(where, fmt::format("<{}> event '{}' is not one of: {}", where->Name(), m.event, join(events())));
        m.at = quantity(when, "at", "s", "the time after the event, e.g. 0.3 s");
        if (m.event == "start" && m.at < 0)
            fail(when, fmt::format("<{}> attribute 'at': {} s is before the start of the run", when->Name(), m.at));
        m.unit = metricUnit(m.key);
        return m;
    }

    // metric="KEY", or series="COLUMN" event="E" at="T"; `extra` are the element's other attributes.
    // The element's table admits both forms; a mixture is refused here.
    Metric metric(const XMLElement* e) const {
        allow(e, study_schema::optimizationElement(e->Name()));
        if (e->Attribute("series")) {
            if (e->Attribute("metric"))
                fail(e, fmt::format("<{}> takes metric=\"...\", or series=\"...\" with event and at, not both", e->Name()));
            return seriesMetric(e, e);
        }
        for (const char* timed : {"event", "at"})
            if (e->Attribute(timed))
                fail(e, fmt::format("<{}> attribute '{}' goes with series=\"...\", not with metric=\"...\"", e->Name(), timed));
        Metric m;
        m.line = e->GetLineNum();
        m.key = required(e, "metric", "a summary key such as max_nlg_force_N, or series=\"...\" with event and at");
        if (std::find(summaryKeys().begin(), summaryKeys().end(), m.key) == summaryKeys().end())
            fail(e, fmt::format("<{}> metric '{}' is not a numeric summary key of the run{}", e->Name(), m.key,
                                schema::suggest(m.key, summaryKeys())));
        m.unit = metricUnit(m.key);
        return m;
    }

    DesignVariable variable(const XMLElement* e, const ModelDocument& doc) const {
        allow(e, study_schema::optimizationElement("variable"));
        DesignVariable v;
        v.line = e->GetLineNum();
        v.path = required(e, "path", "a model path, e.g. launch_bar@angle");
        const schema::Attribute* a = nullptr;
        try {
            a = &doc.attribute(v.path);
        } catch (const InputError& err) {
            fail(e, fmt::format("variable '{}': {}", v.path, err.detail));
        }
        if (a->kind != schema::Kind::Real)
            fail(e, fmt::format("variable '{}' is not a number (an optimiser varies real-valued attributes only)", v.path));
        v.unit = a->unit;
        const auto read = [&](const char* attribute, const std::string& text) {
            try {
                return schema::readReal(*a, text);
            } catch (const units::ValueError& err) {
                fail(e, fmt::format("variable '{}' attribute '{}': {} (allowed: {})", v.path, attribute, err.what(), a->allowed()));
            }
        };
        v.lower = read("lower", required(e, "lower", "the lower bound, in the path's unit"));
        v.upper = read("upper", required(e, "upper", "the upper bound, in the path's unit"));
        if (!(v.lower < v.upper))
            fail(e, fmt::format("variable '{}': lower {} is not below upper {}", v.path, units::format(v.lower, v.unit),
                                units::format(v.upper, v.unit)));
        if (const char* s = e->Attribute("start")) {
            v.start = read("start", trimmed(s));
        } else {
            try {
                v.start = schema::readReal(*a, doc.get(v.path));
            } catch (const std::exception& err) {
                fail(e, fmt::format("variable '{}': no start given and the model's value cannot be read: {}", v.path, err.what()));
            }
        }
        if (v.start < v.lower || v.start > v.upper)
            fail(e, fmt::format("variable '{}': start {} is outside its bounds [{}, {}]", v.path, units::format(v.start, v.unit),
                                units::format(v.lower, v.unit), units::format(v.upper, v.unit)));
        v.scale = (v.upper - v.lower) / 10;
        if (const char* s = e->Attribute("scale")) {
            try {
                v.scale = units::toSI(trimmed(s), a->dimension, a->bareUnit());
            } catch (const units::ValueError& err) {
                fail(e, fmt::format("variable '{}' attribute 'scale': {}", v.path, err.what()));
            }
            if (!(v.scale > 0) || !std::isfinite(v.scale))
                fail(e, fmt::format("variable '{}' attribute 'scale': {} is not > 0", v.path, trimmed(s)));
        }
        return v;
    }

    ObjectiveTerm term(const XMLElement* e) const {
        ObjectiveTerm t;
        t.line = e->GetLineNum();
        const std::string name = e->Name();
        if (name == "target") {
            t.kind = ObjectiveTerm::Kind::Target;
            t.metrics.push_back(metric(e));
            const std::string& unit = t.metrics[0].unit;
            t.values.push_back(quantity(e, "value", unit, "the target value"));
            t.scale = positiveQuantity(e, "tolerance", unit, "the miss that counts as 1 in the objective");
        } else if (name == "profile") {
            t.kind = ObjectiveTerm::Kind::Profile;
            allow(e, study_schema::optimizationElement("profile"));
            for (const XMLElement* p = e->FirstChildElement("point"); p; p = p->NextSiblingElement("point")) {
                allow(p, study_schema::optimizationElement("point"));
                // Each point is the profile's series at its own time after the profile's event.
                const Metric m = seriesMetric(e, p);
                t.values.push_back(quantity(p, "value", m.unit, "the target value at that time"));
                t.metrics.push_back(m);
            }
            if (t.metrics.empty()) fail(e, "<profile> has no <point> (give the target values over the window)");
            t.scale = positiveQuantity(e, "tolerance", t.metrics[0].unit, "the miss that counts as 1 in the objective");
        } else {
            t.kind = name == "minimize" ? ObjectiveTerm::Kind::Minimize : ObjectiveTerm::Kind::Maximize;
            t.metrics.push_back(metric(e));
            t.scale = positiveQuantity(e, "scale", t.metrics[0].unit, "the metric's typical magnitude");
        }
        return t;
    }

    OptimizationConstraint constraint(const XMLElement* e) const {
        OptimizationConstraint c;
        c.line = e->GetLineNum();
        c.metric = metric(e);
        const std::string& unit = c.metric.unit;
        if (!e->Attribute("lower") && !e->Attribute("upper"))
            fail(e, fmt::format("<constraint> on {} needs lower, upper or both", c.metric.describe()));
        if (e->Attribute("lower")) c.lower = quantity(e, "lower", unit, "the lowest allowed value");
        if (e->Attribute("upper")) c.upper = quantity(e, "upper", unit, "the highest allowed value");
        if (c.lower > c.upper)
            fail(e, fmt::format("<constraint> on {}: lower {} is above upper {}", c.metric.describe(), c.lower, c.upper));
        double bound = 0;
        if (std::isfinite(c.lower)) bound = std::max(bound, std::abs(c.lower));
        if (std::isfinite(c.upper)) bound = std::max(bound, std::abs(c.upper));
        c.scale = bound > 0 ? bound : 1.0;
        if (e->Attribute("scale")) c.scale = positiveQuantity(e, "scale", unit, "the metric's typical magnitude");
        return c;
    }

    OptimizationStudy read() {
        tinyxml2::XMLDocument xml;
        const std::string text = readStrictXmlFile(file_, "optimisation study");
        if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw InputError(file_, xml.ErrorLineNum(),
                             fmt::format("cannot read the optimisation study: {}", xml.ErrorStr() ? xml.ErrorStr() : "unknown error"));
        const XMLElement* root = xml.RootElement();
        if (!root || std::string(root->Name()) != "optimization")
            fail(root, "the root element must be <optimization> (a model, design variables, an objective)");
        allow(root, study_schema::optimizationElement("optimization"));
        OptimizationStudy s;
        s.file = file_;
        s.line = root->GetLineNum();
        // Defaults for launch metrics: their finite-difference gradients and
        // constraint values carry the integrator's noise (a dual
        // infeasibility floor of 1e-5 to 1e-4, peak forces jittering by 1e-6
        // of themselves from one launch to the next at 1e-7 accuracy), so
        // Ipopt's 1e-8-like defaults would never be met.
        s.settings.tolerance = 1e-4;
        s.settings.acceptable_tolerance = 1e-3;
        s.settings.acceptable_iterations = 3;
        s.settings.constraint_tolerance = 1e-4;
        // Steps of 1e-2 of each variable's scale: the truncation error of
        // central differences is still negligible (O(h²)), and the noise of
        // a metric divided by 2h is ten times less than at 1e-3 (an active
        // peak-force constraint converged in 4 iterations, against none in 15).
        s.settings.relative_step = 1e-2;
        s.model = besideFile(required(root, "model", "the base model file, relative to the study file"));
        if (const char* f = root->Attribute("fidelity")) {
            s.fidelity = trimmed(f);
            if (s.fidelity != "full" && s.fidelity != "reduced")
                fail(root, fmt::format("<optimization> attribute 'fidelity': '{}' is not full or reduced", s.fidelity));
        }
        if (const char* v = root->Attribute("verify")) {
            s.verify = trimmed(v);
            if (s.verify != "full" && s.verify != "reduced" && s.verify != "none")
                fail(root, fmt::format("<optimization> attribute 'verify': '{}' is not full, reduced or none", s.verify));
        }

        ModelDocument doc = [&] {
            try {
                return ModelDocument::load(s.model);
            } catch (const InputError& err) {
                fail(root, fmt::format("the study's model {}: {}", s.model, err.detail));
            }
        }();
        for (const XMLElement* e = root->FirstChildElement("set"); e; e = e->NextSiblingElement("set")) {
            allow(e, study_schema::optimizationElement("set"));
            const std::string assignment = required(e, "path", "a model path") + "=" + required(e, "value", "the value with its unit");
            try {
                applyOverrides(doc, {assignment});
            } catch (const InputError& err) {
                fail(e, err.detail);
            }
            s.overrides.push_back(assignment);
        }
        if (!s.fidelity.empty()) doc.set("simulation@fidelity", s.fidelity);
        ModelSpec spec;
        try {
            spec = readModel(doc);
        } catch (const InputError& err) {
            fail(root, fmt::format("the study's model with its overrides: {}", err.what()));
        }

        std::set<std::string> paths;
        for (const XMLElement* e = root->FirstChildElement("variable"); e; e = e->NextSiblingElement("variable")) {
            DesignVariable v = variable(e, doc);
            if (!paths.insert(v.path).second) fail(e, fmt::format("variable '{}' is given twice", v.path));
            s.variables.push_back(std::move(v));
        }
        if (s.variables.empty()) fail(root, "<optimization> has no <variable> (the model paths the optimiser may change)");

        const XMLElement* objective = root->FirstChildElement("objective");
        if (!objective) fail(root, "<optimization> has no <objective>");
        if (objective->NextSiblingElement("objective")) fail(objective->NextSiblingElement("objective"), "an optimisation has one <objective>");
        allow(objective, study_schema::optimizationElement("objective"));
        for (const XMLElement* e = objective->FirstChildElement(); e; e = e->NextSiblingElement()) s.objective.push_back(term(e));
        if (s.objective.empty()) fail(objective, "<objective> has no term (target, profile, minimize or maximize)");

        for (const XMLElement* e = root->FirstChildElement("constraint"); e; e = e->NextSiblingElement("constraint"))
            s.constraints.push_back(constraint(e));

        // A window past the end of the run can never be reached.
        const double t_end = spec.simulation.t_end;
        const auto check_window = [&](const Metric& m) {
            if (m.series && m.at > t_end)
                throw InputError(file_, m.line, fmt::format("{} is past the end of the run (simulation@t_end = {} s)", m.describe(), t_end));
        };
        for (const ObjectiveTerm& t : s.objective)
            for (const Metric& m : t.metrics) check_window(m);
        for (const OptimizationConstraint& c : s.constraints) check_window(c.metric);

        if (const XMLElement* e = root->FirstChildElement("finite_differences")) {
            const schema::Element& table = study_schema::optimizationElement("finite_differences");
            allow(e, table);
            if (const char* scheme = e->Attribute("scheme")) {
                const std::string sch = trimmed(scheme);
                if (sch == "central") s.settings.scheme = DifferenceScheme::Central;
                else if (sch == "forward") s.settings.scheme = DifferenceScheme::Forward;
                else fail(e, fmt::format("<finite_differences> scheme '{}' is not central or forward", sch));
            }
            if (e->Attribute("relative_step")) s.settings.relative_step = plainNumber(e, table, "relative_step");
        }
        if (const XMLElement* e = root->FirstChildElement("ipopt")) {
            const schema::Element& table = study_schema::optimizationElement("ipopt");
            allow(e, table);
            if (e->Attribute("acceptable_iterations"))
                s.settings.acceptable_iterations = integer(e, table, "acceptable_iterations");
            if (e->Attribute("acceptable_objective_change"))
                s.settings.acceptable_objective_change = plainNumber(e, table, "acceptable_objective_change");
            if (e->Attribute("tolerance")) s.settings.tolerance = plainNumber(e, table, "tolerance");
            if (e->Attribute("acceptable_tolerance"))
                s.settings.acceptable_tolerance = plainNumber(e, table, "acceptable_tolerance");
            if (e->Attribute("constraint_tolerance"))
                s.settings.constraint_tolerance = plainNumber(e, table, "constraint_tolerance");
            if (e->Attribute("max_iterations")) s.settings.max_iterations = integer(e, table, "max_iterations");
            if (e->Attribute("print_level")) s.settings.print_level = integer(e, table, "print_level");
        }
        return s;
    }

};

}  // namespace

std::string Metric::describe() const {
    if (!series) return key;
    return fmt::format("{} at {} + {} s", key, event, at);
}

std::string metricUnit(const std::string& key) {
    static const std::vector<std::pair<std::string, std::string>> suffixes{
        {"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_dps", "deg/s"}, {"_deg", "deg"}, {"_N", "N"},
        {"_m", "m"},        {"_s", "s"},     {"_J", "J"}};
    for (const auto& [suffix, unit] : suffixes)
        if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) return unit;
    return "";
}

OptimizationStudy readOptimization(const std::string& path) { return OptimizationReader(path).read(); }

bool isOptimizationFile(const std::string& path) { return xmlRootName(path) == "optimization"; }

}  // namespace catapult
