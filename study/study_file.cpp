#include "study/study_file.h"

#include "model/strict_xml.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "model/errors.h"
#include "model/reader.h"
#include "study/study_schema.h"
#include "study/xml_input.h"

namespace catapult {
namespace {

using tinyxml2::XMLElement;

struct Override {
    std::string path, value;
    int line = 0;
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
                          (root->FirstChildElement("latin_hypercube") ? 1 : 0);
        if (kinds != 1)
            fail(root, "<study> needs exactly one of: <case> elements (a list), one <grid>, one <latin_hypercube>");

        struct Draft {
            std::string name;
            std::vector<Override> overrides;
            int line;
        };
        std::vector<Draft> drafts;
        if (root->FirstChildElement("case")) {
            for (const XMLElement* c = root->FirstChildElement("case"); c; c = c->NextSiblingElement("case")) {
                allow(c, study_schema::studyElement("case"));
                Draft d{required(c, "name", "the case's name, its folder under cases/"), {}, c->GetLineNum()};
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
            for (const Axis& a : axes) total *= a.values.size();
            for (std::size_t k = 0; k < total; ++k) {
                Draft d{fmt::format("grid_{:03d}", k + 1), {}, g->GetLineNum()};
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
                Draft d{fmt::format("lhs_{:03d}", k + 1), {}, h->GetLineNum()};
                for (std::size_t i = 0; i < axes.size(); ++i) d.overrides.push_back({axes[i].path, values[i][k], axes[i].line});
                drafts.push_back(std::move(d));
            }
        }
        if (drafts.empty()) fail(root, "<study> has no case to run");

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
        for (const Draft& d : drafts) {
            ModelDocument doc = base_doc;
            StudyCase c{d.name, {}, d.line};
            std::vector<Override> all = common;
            all.insert(all.end(), d.overrides.begin(), d.overrides.end());
            for (const Override& o : all) {
                const std::string assignment = o.path + "=" + o.value;
                try {
                    applyOverrides(doc, {assignment});
                } catch (const InputError& e) {
                    throw InputError(file_, o.line, fmt::format("case '{}': {}", d.name, e.detail));
                }
                c.overrides.push_back(assignment);
                if (std::find(s.paths.begin(), s.paths.end(), o.path) == s.paths.end()) s.paths.push_back(o.path);
            }
            if (!s.fidelity.empty()) doc.set("simulation@fidelity", s.fidelity);
            try {
                readModel(doc);
            } catch (const InputError& e) {
                throw InputError(file_, d.line, fmt::format("case '{}': the model with its overrides: {}", d.name, e.detail));
            }
            s.cases.push_back(std::move(c));
        }
        return s;
    }

};

}  // namespace

Study readStudy(const std::string& path) { return StudyReader(path).read(); }

bool isStudyFile(const std::string& path) { return xmlRootName(path) == "study"; }

}  // namespace catapult
