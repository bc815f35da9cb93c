#include "study/study_file.h"

#include "model/strict_xml.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <random>
#include <set>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "model/errors.h"
#include "model/reader.h"
#include "model/schema.h"
#include "model/units.h"
#include "study/distributions.h"
#include "study/optimization_file.h"
#include "study/study_schema.h"
#include "study/xml_input.h"

namespace catapult {
namespace {

using tinyxml2::XMLElement;

struct Override {
    std::string path, value;
    int line = 0;
};

struct Draft {
    std::string name;
    std::vector<Override> overrides;
    int line;
    std::vector<double> sample;  // a Monte Carlo case's draws, SI
};

struct Axis {
    std::string path;
    std::vector<std::string> values;  // a list or evenly spaced points
    double from = 0, to = 0;          // Latin hypercube: the range, in `unit`
    std::string unit;
    int line = 0;
};

class StudyReader : XmlInput {
public:
    explicit StudyReader(std::string file) : XmlInput(std::move(file)) {}

    Override set(const XMLElement* e) const {
        allow(e, study_schema::studyElement("set"));
        return {required(e, "path", "a model path, e.g. launch_bar@angle"),
                required(e, "value", "the value with its unit, e.g. 45 deg"), e->GetLineNum()};
    }

    // "35 deg" → 35 and "deg".
    std::pair<double, std::string> number(const XMLElement* e, const char* attribute) const {
        const std::string text = required(e, attribute, "a number with the path's unit, e.g. 35 deg");
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(text, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || !std::isfinite(v))
            fail(e, fmt::format("<{}> attribute '{}': '{}' is not a number (with a unit, e.g. 35 deg)", e->Name(),
                                attribute, text));
        return {v, trimmed(text.substr(used))};
    }

    static std::string valueText(double v, const std::string& unit) {
        const std::string n = fmt::format("{:.6g}", v);
        return unit.empty() ? n : n + " " + unit;
    }

    // from/to (same unit), and points unless a Latin hypercube's axis.
    Axis axis(const XMLElement* e, bool with_points) const {
        const schema::Element& table = study_schema::studyElement("axis");
        allow(e, table);
        Axis a;
        a.line = e->GetLineNum();
        a.path = required(e, "path", "a model path, e.g. launch_bar@angle");
        if (const char* list = e->Attribute("values")) {
            if (!with_points) fail(e, "<axis> of a <latin_hypercube> takes from and to, not values");
            for (const char* range : {"from", "to", "points"})
                if (e->Attribute(range))
                    fail(e, fmt::format("<axis> takes values, or from, to and points, not both (drop '{}')", range));
            std::string item;
            const std::string text = list;
            for (std::size_t i = 0; i <= text.size(); ++i) {
                if (i == text.size() || text[i] == ';') {
                    if (!trimmed(item).empty()) a.values.push_back(trimmed(item));
                    item.clear();
                } else {
                    item += text[i];
                }
            }
            if (a.values.empty()) fail(e, "<axis> values: no value (give one or more, separated by ';')");
            return a;
        }
        if (!with_points && e->Attribute("points"))
            fail(e, "<axis> of a <latin_hypercube> takes from and to, not points (its samples are the points)");
        const auto [from, unit] = number(e, "from");
        const auto [to, unit_to] = number(e, "to");
        if (unit != unit_to)
            fail(e, fmt::format("<axis> from and to must be in the same unit ('{}' and '{}')", unit, unit_to));
        a.from = from;
        a.to = to;
        a.unit = unit;
        if (with_points) {
            const int points = integer(e, table, "points", "a grid of no points runs nothing");
            if (points == 1 && from != to) fail(e, "<axis> one point needs from = to");
            for (int i = 0; i < points; ++i)
                a.values.push_back(valueText(points == 1 ? from : from + (to - from) * i / (points - 1), unit));
        }
        return a;
    }

    // A number in the path's unit (a bare number in its display unit for
    // angles, as the model reads it), SI.
    double pathValue(const XMLElement* e, const char* attribute, const schema::Attribute& a, const std::string& path) const {
        const std::string text = required(e, attribute, "a value in the path's unit");
        try {
            return units::toSI(text, a.dimension, a.bareUnit());
        } catch (const units::ValueError& err) {
            fail(e, fmt::format("<vary> '{}' attribute '{}': {} (in {} or another unit of its kind)", path, attribute,
                                err.what(), a.unit.empty() ? "a plain number" : a.unit));
        }
    }

    // A Monte Carlo study's draws (drafts mc_001, ...) and its limits.
    MonteCarlo monteCarlo(const XMLElement* mc, const ModelDocument& doc, std::vector<Draft>& drafts) const {
        const schema::Element& table = study_schema::studyElement("monte_carlo");
        allow(mc, table);
        MonteCarlo m;
        m.samples = integer(mc, table, "samples", "a study of no samples runs nothing");
        m.seed = mc->Attribute("seed") ? static_cast<unsigned>(integer(mc, table, "seed")) : 1u;
        m.sampling = mc->Attribute("sampling") ? trimmed(mc->Attribute("sampling")) : std::string("latin_hypercube");
        if (m.sampling != "latin_hypercube" && m.sampling != "random")
            fail(mc, fmt::format("<monte_carlo> attribute 'sampling': '{}' is not latin_hypercube or random", m.sampling));

        std::vector<Distribution> laws;
        std::set<std::string> seen;
        for (const XMLElement* v = mc->FirstChildElement("vary"); v; v = v->NextSiblingElement("vary")) {
            allow(v, study_schema::studyElement("vary"));
            MonteCarloVary vary;
            vary.line = v->GetLineNum();
            vary.path = required(v, "path", "a model path, e.g. aircraft@mass");
            if (!seen.insert(vary.path).second) fail(v, fmt::format("<vary> '{}' is varied twice", vary.path));
            const schema::Attribute* a = nullptr;
            try {
                a = &doc.attribute(vary.path);
            } catch (const InputError& err) {
                fail(v, fmt::format("<vary> '{}': {}", vary.path, err.detail));
            }
            if (a->kind != schema::Kind::Real)
                fail(v, fmt::format("<vary> '{}' is not a number (a Monte Carlo study varies real-valued attributes only)",
                                    vary.path));
            vary.unit = a->unit;
            vary.distribution = required(v, "distribution", "normal, lognormal, uniform or triangular");
            const auto only = [&](std::initializer_list<const char*> allowed) {
                for (const char* name : {"mean", "sigma", "lower", "upper", "mode"}) {
                    bool ok = false;
                    for (const char* x : allowed) ok = ok || std::string(x) == name;
                    if (!ok && v->Attribute(name))
                        fail(v, fmt::format("<vary> '{}': a {} distribution takes no '{}' (it takes {})", vary.path,
                                            vary.distribution, name, allowedList(allowed)));
                }
            };
            const auto show = [&](const char* name, double si) {
                vary.parameters += (vary.parameters.empty() ? "" : ", ") + std::string(name) + " " + units::format(si, a->unit);
            };
            const auto meanValue = [&]() -> double {
                if (v->Attribute("mean")) return pathValue(v, "mean", *a, vary.path);
                try {
                    return schema::readReal(*a, doc.get(vary.path));
                } catch (const std::exception& err) {
                    fail(v, fmt::format("<vary> '{}': no mean given and the model's value cannot be read: {}", vary.path,
                                        err.what()));
                }
            };
            // sigma in the path's unit, or "3 %" of the mean.
            const auto sigmaValue = [&](double mean) -> double {
                const std::string text = required(v, "sigma", "the standard deviation, in the path's unit or as '3 %' of the mean");
                double sigma = 0;
                if (!text.empty() && text.back() == '%') {
                    const std::string number = trimmed(text.substr(0, text.size() - 1));
                    std::size_t used = 0;
                    double pct = 0;
                    try {
                        pct = std::stod(number, &used);
                    } catch (const std::exception&) {
                        used = 0;
                    }
                    if (used == 0 || used != number.size() || !std::isfinite(pct))
                        fail(v, fmt::format("<vary> '{}' attribute 'sigma': '{}' is not a percentage", vary.path, text));
                    sigma = std::abs(mean) * pct / 100;
                    vary.parameters += (vary.parameters.empty() ? "" : ", ") + std::string("sigma ") + text;
                } else {
                    sigma = pathValue(v, "sigma", *a, vary.path);
                    show("sigma", sigma);
                }
                if (!(sigma > 0)) fail(v, fmt::format("<vary> '{}' attribute 'sigma': {} is not > 0", vary.path, text));
                return sigma;
            };
            std::optional<Distribution> law;
            try {
                if (vary.distribution == "normal") {
                    only({"mean", "sigma"});
                    const double mean = meanValue();
                    show("mean", mean);
                    law = Distribution::normal(mean, sigmaValue(mean));
                } else if (vary.distribution == "lognormal") {
                    only({"mean", "sigma"});
                    const double mean = meanValue();
                    show("mean", mean);
                    if (!(mean > 0)) fail(v, fmt::format("<vary> '{}': a lognormal distribution needs a mean > 0", vary.path));
                    const double sigma = sigmaValue(mean);
                    const double s2 = std::log1p(sigma * sigma / (mean * mean));
                    law = Distribution::lognormal(mean / std::sqrt(1 + sigma * sigma / (mean * mean)), std::sqrt(s2));
                } else if (vary.distribution == "uniform") {
                    only({"lower", "upper"});
                    const double lo = pathValue(v, "lower", *a, vary.path), hi = pathValue(v, "upper", *a, vary.path);
                    show("lower", lo);
                    show("upper", hi);
                    law = Distribution::uniform(lo, hi);
                } else if (vary.distribution == "triangular") {
                    only({"lower", "mode", "upper"});
                    const double lo = pathValue(v, "lower", *a, vary.path), mode = pathValue(v, "mode", *a, vary.path),
                                 hi = pathValue(v, "upper", *a, vary.path);
                    show("lower", lo);
                    show("mode", mode);
                    show("upper", hi);
                    law = Distribution::triangular(lo, mode, hi);
                } else {
                    fail(v, fmt::format("<vary> '{}' attribute 'distribution': '{}' is not normal, lognormal, uniform or "
                                        "triangular",
                                        vary.path, vary.distribution));
                }
                const double lo = v->Attribute("min") ? pathValue(v, "min", *a, vary.path) : -std::numeric_limits<double>::infinity();
                const double hi = v->Attribute("max") ? pathValue(v, "max", *a, vary.path) : std::numeric_limits<double>::infinity();
                if (v->Attribute("min")) show("min", lo);
                if (v->Attribute("max")) show("max", hi);
                if (v->Attribute("min") || v->Attribute("max")) law = law->truncated(lo, hi);
            } catch (const std::invalid_argument& err) {
                fail(v, fmt::format("<vary> '{}': {}", vary.path, err.what()));
            }
            laws.push_back(*law);
            m.vary.push_back(std::move(vary));
        }
        if (m.vary.empty()) fail(mc, "<monte_carlo> has no <vary> (the paths whose scatter it studies)");

        for (const XMLElement* l = mc->FirstChildElement("limit"); l; l = l->NextSiblingElement("limit"))
            m.limits.push_back(limit(l));

        // The uniform numbers, then the draws, variable by variable.
        std::mt19937_64 rng(m.seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const auto open01 = [&] {
            double u = 0;
            while (!(u > 0)) u = unit(rng);
            return u;
        };
        const std::size_t n = static_cast<std::size_t>(m.samples);
        const int width = std::max(3, static_cast<int>(std::to_string(n).size()));
        std::vector<std::vector<double>> draws(m.vary.size(), std::vector<double>(n));
        for (std::size_t i = 0; i < m.vary.size(); ++i) {
            std::vector<std::size_t> strata(n);
            std::iota(strata.begin(), strata.end(), 0);
            if (m.sampling == "latin_hypercube") std::shuffle(strata.begin(), strata.end(), rng);
            for (std::size_t k = 0; k < n; ++k) {
                const double u = m.sampling == "latin_hypercube" ? (static_cast<double>(strata[k]) + open01()) / static_cast<double>(n)
                                                                 : open01();
                draws[i][k] = laws[i].quantile(std::min(u, std::nextafter(1.0, 0.0)));
            }
            double mean = 0, ss = 0;
            for (double d : draws[i]) mean += d / static_cast<double>(n);
            for (double d : draws[i]) ss += (d - mean) * (d - mean);
            m.vary[i].mean = mean;
            m.vary[i].sd = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
        }
        for (std::size_t k = 0; k < n; ++k) {
            Draft d{fmt::format("mc_{:0{}d}", k + 1, width), {}, mc->GetLineNum(), {}};
            for (std::size_t i = 0; i < m.vary.size(); ++i) {
                d.overrides.push_back({m.vary[i].path, units::format(draws[i][k], m.vary[i].unit, 12), m.vary[i].line});
                d.sample.push_back(draws[i][k]);
            }
            drafts.push_back(std::move(d));
        }
        return m;
    }

    // <limit metric="KEY" lower="..." upper="..." reason="..."/>, the bounds in the key's unit.
    StudyLimit limit(const XMLElement* l) const {
        allow(l, study_schema::studyElement("limit"));
        StudyLimit limit;
        limit.line = l->GetLineNum();
        limit.metric = required(l, "metric", "a numeric summary key, e.g. max_nlg_force_N");
        const auto& keys = optimizableSummaryKeys();
        if (std::find(keys.begin(), keys.end(), limit.metric) == keys.end())
            fail(l, fmt::format("<limit> metric '{}' is not a numeric summary key of the run{}", limit.metric,
                                schema::suggest(limit.metric, keys)));
        limit.unit = metricUnit(limit.metric);
        const units::Unit u = units::parseUnit(limit.unit);
        const auto bound = [&](const char* attribute) {
            try {
                return units::toSI(required(l, attribute, "a bound in the key's unit"), u.dimension, limit.unit) / u.scale;
            } catch (const units::ValueError& err) {
                fail(l, fmt::format("<limit> attribute '{}': {} (in {})", attribute, err.what(),
                                    limit.unit.empty() ? "a plain number" : limit.unit));
            }
        };
        if (!l->Attribute("lower") && !l->Attribute("upper"))
            fail(l, fmt::format("<limit> on {} needs lower, upper or both", limit.metric));
        if (l->Attribute("lower")) limit.lower = bound("lower");
        if (l->Attribute("upper")) limit.upper = bound("upper");
        if (!(limit.lower < limit.upper)) fail(l, fmt::format("<limit> on {}: lower is not below upper", limit.metric));
        if (l->Attribute("reason")) limit.reason = trimmed(l->Attribute("reason"));
        return limit;
    }

    // A launch envelope: its range, its two axes and its limits.
    Envelope envelope(const XMLElement* e, const ModelDocument& doc) const {
        const schema::Element& table = study_schema::studyElement("envelope");
        allow(e, table);
        Envelope env;
        env.line = e->GetLineNum();
        if (const char* p = e->Attribute("speed_path")) env.speed_path = trimmed(p);
        const schema::Attribute* a = nullptr;
        try {
            a = &doc.attribute(env.speed_path);
        } catch (const InputError& err) {
            fail(e, fmt::format("<envelope> speed_path '{}': {}", env.speed_path, err.detail));
        }
        if (a->kind != schema::Kind::Real)
            fail(e, fmt::format("<envelope> speed_path '{}' is not a number", env.speed_path));
        env.speed_unit = a->unit;
        const auto speed = [&](const char* attribute) {
            const std::string text = required(e, attribute, "a speed setting in the path's unit");
            try {
                return schema::readReal(*a, text);
            } catch (const units::ValueError& err) {
                fail(e, fmt::format("<envelope> attribute '{}': {} (allowed: {})", attribute, err.what(), a->allowed()));
            }
        };
        env.from = speed("from");
        env.to = speed("to");
        if (!(env.from < env.to)) fail(e, "<envelope> from must be below to (the speeds searched)");
        env.tolerance = e->Attribute("tolerance") ? pathValue(e, "tolerance", *a, env.speed_path) : 0.05;
        if (!(env.tolerance > 0) || env.tolerance > (env.to - env.from) / 4)
            fail(e, "<envelope> tolerance must be > 0 and at most a quarter of to - from");
        env.scan = e->Attribute("scan") ? integer(e, table, "scan") : 6;
        env.verify = e->Attribute("verify") ? trimmed(e->Attribute("verify")) : std::string("full");
        if (env.verify != "full" && env.verify != "none")
            fail(e, fmt::format("<envelope> attribute 'verify': '{}' is not full or none", env.verify));
        for (const XMLElement* x = e->FirstChildElement("axis"); x; x = x->NextSiblingElement("axis")) {
            const Axis ax = axis(x, true);
            if (ax.path == env.speed_path) fail(x, "<axis> cannot vary the envelope's own speed_path");
            env.axes.push_back({ax.path, ax.values, ax.line});
        }
        if (env.axes.size() != 2)
            fail(e, fmt::format("<envelope> needs two <axis> (a mass path, then the wind over deck), found {}",
                                env.axes.size()));
        if (env.axes[0].path == env.axes[1].path) fail(e, "<envelope> axes must vary two different paths");
        if (env.axes[0].values.size() * env.axes[1].values.size() > 1000)
            fail(e, "<envelope> has more than 1000 points (each a search of some ten launches): split the study");
        for (const XMLElement* l = e->FirstChildElement("limit"); l; l = l->NextSiblingElement("limit"))
            env.limits.push_back(limit(l));
        if (env.limits.empty())
            fail(e, "<envelope> has no <limit> (the sink off the bow sets its lowest speed, the loads its highest)");
        return env;
    }

    static std::string allowedList(std::initializer_list<const char*> names) {
        std::string out;
        for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
        return out;
    }

    Study read() {
        tinyxml2::XMLDocument doc;
        const std::string text = readStrictXmlFile(file_, "study file");
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
            throw InputError(file_, doc.ErrorLineNum(),
                             fmt::format("cannot read the study file: {}", doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
        }
        const XMLElement* root = doc.RootElement();
        if (!root || std::string(root->Name()) != "study")
            fail(root, "the root element must be <study> (a study file: a model and its cases)");
        allow(root, study_schema::studyElement("study"));
        Study s;
        s.file = file_;
        s.model = besideFile(required(root, "model", "the base model file, relative to the study file"));
        if (const char* f = root->Attribute("fidelity")) {
            s.fidelity = trimmed(f);
            if (s.fidelity != "full" && s.fidelity != "reduced")
                fail(root, fmt::format("<study> attribute 'fidelity': '{}' is not full or reduced", s.fidelity));
        }
        std::vector<Override> common;
        for (const XMLElement* e = root->FirstChildElement("set"); e; e = e->NextSiblingElement("set"))
            common.push_back(set(e));

        const int kinds = (root->FirstChildElement("case") ? 1 : 0) + (root->FirstChildElement("grid") ? 1 : 0) +
                          (root->FirstChildElement("latin_hypercube") ? 1 : 0) +
                          (root->FirstChildElement("monte_carlo") ? 1 : 0) + (root->FirstChildElement("envelope") ? 1 : 0);
        if (kinds != 1)
            fail(root, "<study> needs exactly one of: <case> elements (a list), one <grid>, one <latin_hypercube>, "
                       "one <monte_carlo>, one <envelope>");

        // The base model, read now: a Monte Carlo study's draws need its
        // paths' units and values.
        ModelDocument base_doc = [&] {
            try {
                return ModelDocument::load(s.model);
            } catch (const InputError& e) {
                throw InputError(file_, root->GetLineNum(), fmt::format("the study's model {}: {}", s.model, e.detail));
            }
        }();
        try {
            readModel(base_doc);
        } catch (const InputError& e) {
            throw InputError(file_, root->GetLineNum(), fmt::format("the study's model: {}", e.what()));
        }

        std::vector<Draft> drafts;
        std::vector<Draft> envelope_checks;  // an envelope's grid points at its range's ends: checked, not run
        if (root->FirstChildElement("case")) {
            for (const XMLElement* c = root->FirstChildElement("case"); c; c = c->NextSiblingElement("case")) {
                allow(c, study_schema::studyElement("case"));
                Draft d{required(c, "name", "the case's name, its folder under cases/"), {}, c->GetLineNum(), {}};
                for (const XMLElement* e = c->FirstChildElement("set"); e; e = e->NextSiblingElement("set"))
                    d.overrides.push_back(set(e));
                drafts.push_back(std::move(d));
            }
        } else if (const XMLElement* g = root->FirstChildElement("grid")) {
            if (g->NextSiblingElement("grid")) fail(g->NextSiblingElement("grid"), "a study has one <grid>");
            allow(g, study_schema::studyElement("grid"));
            std::vector<Axis> axes;
            for (const XMLElement* e = g->FirstChildElement("axis"); e; e = e->NextSiblingElement("axis"))
                axes.push_back(axis(e, true));
            if (axes.empty()) fail(g, "<grid> has no <axis>: a grid of no points runs nothing");
            std::size_t total = 1;
            for (const Axis& a : axes) {
                total *= a.values.size();
                if (total > 10000)
                    fail(g, "<grid> has more than 10000 points (every case is checked before any runs): split the study");
            }
            for (std::size_t k = 0; k < total; ++k) {
                Draft d{fmt::format("grid_{:03d}", k + 1), {}, g->GetLineNum(), {}};
                std::size_t rest = k;
                std::vector<Override> o(axes.size());
                for (std::size_t i = axes.size(); i-- > 0;) {
                    const Axis& a = axes[i];
                    o[i] = {a.path, a.values[rest % a.values.size()], a.line};
                    rest /= a.values.size();
                }
                d.overrides = o;
                drafts.push_back(std::move(d));
            }
        } else if (const XMLElement* env = root->FirstChildElement("envelope")) {
            if (env->NextSiblingElement("envelope")) fail(env->NextSiblingElement("envelope"), "a study has one <envelope>");
            s.envelope = envelope(env, base_doc);
            // Each grid point's model at both ends of the range, checked now.
            const Envelope& e = *s.envelope;
            for (const std::string& v0 : e.axes[0].values)
                for (const std::string& v1 : e.axes[1].values)
                    for (const double speed : {e.from, e.to}) {
                        Draft d{fmt::format("envelope point {} = {}, {} = {}", e.axes[0].path, v0, e.axes[1].path, v1),
                                {{e.axes[0].path, v0, e.axes[0].line},
                                 {e.axes[1].path, v1, e.axes[1].line},
                                 {e.speed_path, units::format(speed, e.speed_unit, 12), e.line}},
                                e.line,
                                {}};
                        envelope_checks.push_back(std::move(d));
                    }
        } else if (const XMLElement* mc = root->FirstChildElement("monte_carlo")) {
            if (mc->NextSiblingElement("monte_carlo")) fail(mc->NextSiblingElement("monte_carlo"), "a study has one <monte_carlo>");
            ModelDocument doc = base_doc;  // the mean's default: the model's value with the common overrides
            for (const Override& o : common) {
                try {
                    applyOverrides(doc, {o.path + "=" + o.value});
                } catch (const InputError& e) {
                    throw InputError(file_, o.line, e.detail);
                }
            }
            s.monte_carlo = monteCarlo(mc, doc, drafts);
        } else {
            const XMLElement* h = root->FirstChildElement("latin_hypercube");
            if (h->NextSiblingElement("latin_hypercube")) fail(h->NextSiblingElement("latin_hypercube"), "a study has one <latin_hypercube>");
            const schema::Element& table = study_schema::studyElement("latin_hypercube");
            allow(h, table);
            const int samples = integer(h, table, "samples");
            const unsigned seed = h->Attribute("seed") ? static_cast<unsigned>(integer(h, table, "seed")) : 1u;
            std::vector<Axis> axes;
            for (const XMLElement* e = h->FirstChildElement("axis"); e; e = e->NextSiblingElement("axis"))
                axes.push_back(axis(e, false));
            if (axes.empty()) fail(h, "<latin_hypercube> has no <axis>");
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            std::vector<std::vector<std::string>> values(axes.size());
            for (std::size_t i = 0; i < axes.size(); ++i) {
                std::vector<int> strata(samples);
                std::iota(strata.begin(), strata.end(), 0);
                std::shuffle(strata.begin(), strata.end(), rng);
                for (int k = 0; k < samples; ++k) {
                    const double u = (strata[k] + unit(rng)) / samples;
                    values[i].push_back(valueText(axes[i].from + (axes[i].to - axes[i].from) * u, axes[i].unit));
                }
            }
            for (int k = 0; k < samples; ++k) {
                Draft d{fmt::format("lhs_{:03d}", k + 1), {}, h->GetLineNum(), {}};
                for (std::size_t i = 0; i < axes.size(); ++i) d.overrides.push_back({axes[i].path, values[i][k], axes[i].line});
                drafts.push_back(std::move(d));
            }
        }
        if (drafts.empty() && !s.envelope) fail(root, "<study> has no case to run");

        // Names: unique, and usable as folder names.
        std::map<std::string, int> seen;
        for (const Draft& d : drafts) {
            for (char ch : d.name)
                if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
                    throw InputError(file_, d.line, fmt::format("case name '{}': use letters, digits, '_', '-' and '.' (it names the case's folder)", d.name));
            if (d.name == "." || d.name == "..") throw InputError(file_, d.line, fmt::format("case name '{}' is not a folder name", d.name));
            const auto [it, fresh] = seen.emplace(d.name, d.line);
            if (!fresh)
                throw InputError(file_, d.line, fmt::format("case '{}' is defined twice (first at line {})", d.name, it->second));
        }

        // Every case's model, checked now: nothing runs on a bad study.
        for (const Draft& d : drafts) {
            ModelDocument doc = base_doc;
            StudyCase c{d.name, {}, d.line, d.sample};
            std::vector<Override> all = common;
            all.insert(all.end(), d.overrides.begin(), d.overrides.end());
            for (const Override& o : all) {
                const std::string assignment = o.path + "=" + o.value;
                try {
                    applyOverrides(doc, {assignment});
                } catch (const InputError& e) {
                    throw InputError(file_, o.line,
                                     fmt::format("case '{}': {}{}", d.name, e.detail,
                                                 d.sample.empty() ? ""
                                                                  : " (a draw outside the path's range: truncate the "
                                                                    "distribution with min and max inside it)"));
                }
                c.overrides.push_back(assignment);
                if (std::find(s.paths.begin(), s.paths.end(), o.path) == s.paths.end()) s.paths.push_back(o.path);
            }
            if (!s.fidelity.empty()) doc.set("simulation@fidelity", s.fidelity);
            try {
                readModel(doc);
            } catch (const InputError& e) {
                throw InputError(file_, d.line,
                                 fmt::format("case '{}': the model with its overrides: {}{}", d.name, e.detail,
                                             d.sample.empty() ? ""
                                                              : " (draws the model does not take: truncate the "
                                                                "distributions with min and max)"));
            }
            s.cases.push_back(std::move(c));
        }
        for (const Draft& d : envelope_checks) {
            ModelDocument doc = base_doc;
            std::vector<Override> all = common;
            all.insert(all.end(), d.overrides.begin(), d.overrides.end());
            for (const Override& o : all) {
                try {
                    applyOverrides(doc, {o.path + "=" + o.value});
                } catch (const InputError& e) {
                    throw InputError(file_, o.line, fmt::format("{}: {}", d.name, e.detail));
                }
            }
            if (!s.fidelity.empty()) doc.set("simulation@fidelity", s.fidelity);
            try {
                readModel(doc);
            } catch (const InputError& e) {
                throw InputError(file_, d.line, fmt::format("{}, {}: the model: {}", d.name, d.overrides.back().value, e.detail));
            }
        }
        if (s.envelope)
            for (const Override& o : common) s.envelope->overrides.push_back(o.path + "=" + o.value);
        return s;
    }

};

}  // namespace

Study readStudy(const std::string& path) { return StudyReader(path).read(); }

bool isStudyFile(const std::string& path) { return xmlRootName(path) == "study"; }

}  // namespace catapult
