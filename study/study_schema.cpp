#include "study/study_schema.h"

#include <limits>
#include <stdexcept>

#include "model/schema_xsd.h"
#include "study/optimization_file.h"

namespace catapult::study_schema {
namespace {

// A study's largest number of cases (every one's model is read and checked
// before any runs: about a millisecond each).
constexpr double kMaxCases = 10000;

using schema::Attribute;
using schema::Element;
using schema::Kind;

// The fields every kind shares.
Attribute attribute(std::string name, Kind kind, std::string meaning, bool required, std::string default_note = {}) {
    Attribute a;
    a.name = std::move(name);
    a.kind = kind;
    a.required = required;
    a.meaning = std::move(meaning);
    a.default_note = std::move(default_note);
    return a;
}

Attribute text(std::string name, std::string meaning, bool required = false) {
    return attribute(std::move(name), Kind::Text, std::move(meaning), required);
}

// A number whose unit the context sets (a model path's, a metric's).
Attribute quantity(std::string name, std::string meaning, std::string unit_note, bool required,
                   std::string default_note = {}) {
    Attribute a = attribute(std::move(name), Kind::Real, std::move(meaning), required, std::move(default_note));
    a.unit_note = std::move(unit_note);
    return a;
}

// A dimensionless number > 0 (a solver's setting).
Attribute positive(std::string name, std::string meaning, std::string default_note, double max = 0) {
    Attribute a = attribute(std::move(name), Kind::Real, std::move(meaning), false, std::move(default_note));
    a.min = {0, true};
    if (max > 0) a.max = {max, false};
    return a;
}

Attribute integer(std::string name, std::string meaning, double min, double max, bool required,
                  std::string default_note = {}) {
    Attribute a = attribute(std::move(name), Kind::Integer, std::move(meaning), required, std::move(default_note));
    a.min = {min, false};
    if (max < std::numeric_limits<double>::infinity()) a.max = {max, false};
    return a;
}

Attribute choice(std::string name, std::vector<std::string> words, std::string meaning, bool required,
                 std::string default_word = {}) {
    Attribute a = attribute(std::move(name), Kind::Choice, std::move(meaning), required);
    a.choices = std::move(words);
    a.default_choice = std::move(default_word);
    return a;
}

Element element(std::string name, std::string meaning, std::vector<Attribute> attributes,
                std::vector<std::string> children = {}) {
    Element e;
    e.name = std::move(name);
    e.meaning = std::move(meaning);
    e.attributes = std::move(attributes);
    e.children = std::move(children);
    return e;
}

Attribute modelFile() {
    return text("model", "The base model file, relative to this file", true);
}

Attribute fidelity(const char* meaning) {
    Attribute a = choice("fidelity", {"full", "reduced"}, meaning, false);
    a.default_note = "the model's simulation@fidelity";
    return a;
}

Attribute studyName() {
    return text("name", "A name for the study, for whoever reads the file (the runs do not use it)");
}

Element setElement(const char* meaning) {
    return element("set", meaning,
                   {text("path", "A model path, e.g. launch_bar@angle or gear[nose]/oleo@orifice_area", true),
                    text("value", "The value with its unit, e.g. 45 deg", true)});
}

// The metric's three forms' attributes: a summary key, or a series column
// at a time after an event.
std::vector<Attribute> metricAttributes(std::vector<Attribute> more) {
    std::vector<Attribute> a{
        choice("metric", optimizableSummaryKeys(),
               "A numeric summary key of the run (summary.json); or give series, event and at instead", false),
        choice("series", optimizableSeriesColumns(),
               "A time-series column of the run (timeseries.csv), taken at time 'at' after 'event'", false),
        choice("event", optimizationEvents(), "The event the series' time 'at' counts from", false, "start"),
        quantity("at", "The time after the event at which the series is taken (with series)", "s or another time unit",
                 false, "required with series")};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

const std::vector<Element>& studyStore() {
    static const std::vector<Element> store{
        element("study",
                "A sweep study: a base model and its cases, as a list of <case>, one <grid> or one "
                "<latin_hypercube> (catapult sweep)",
                {modelFile(), fidelity("The fidelity of every case's launch"),
                 studyName()},
                {"set", "case", "grid", "latin_hypercube", "monte_carlo", "envelope"}),
        setElement("A model value for every case (or, inside a <case>, for that case): a model path and its value"),
        element("case", "One case: its name (its folder under cases/) and the values it sets",
                {text("name", "The case's name: letters, digits, '_', '-' and '.' (it names the case's folder)", true)},
                {"set"}),
        element("grid", "Every combination of its axes' points (cases grid_001, grid_002, ...)", {}, {"axis"}),
        element("latin_hypercube",
                "A Latin hypercube sample of its axes' ranges (cases lhs_001, ...): each axis's range cut into "
                "'samples' strata, one sample in each, paired at random",
                {integer("samples", "The number of cases (each is checked before any runs)", 1, kMaxCases, true),
                 integer("seed", "The random generator's seed: the same seed gives the same cases", 0, 2147483647.0,
                         false, "1")},
                {"axis"}),
        element("monte_carlo",
                "A Monte Carlo study (cases mc_001, ...): each <vary>'s path drawn from its distribution, and "
                "limits on summary keys whose exceedance probability the statistics give",
                {integer("samples", "The number of cases (each is checked before any runs)", 1, kMaxCases, true),
                 integer("seed", "The random generator's seed: the same seed gives the same cases", 0, 2147483647.0,
                         false, "1"),
                 choice("sampling", {"latin_hypercube", "random"},
                        "The uniform numbers behind the draws: a Latin hypercube (each path's samples one in each of "
                        "as many strata) or plain random ones",
                        false, "latin_hypercube")},
                {"vary", "limit"}),
        element("vary",
                "One model path drawn from a distribution, its parameters in the path's own unit; min and max "
                "truncate it",
                {text("path", "A real-valued model path, e.g. aircraft@mass", true),
                 choice("distribution", {"normal", "lognormal", "uniform", "triangular"},
                        "normal (mean, sigma), lognormal (mean, sigma of the value itself), uniform (lower, upper) "
                        "or triangular (lower, mode, upper)",
                        true),
                 quantity("mean", "The mean (normal, lognormal)", "the path's", false, "the model's value"),
                 text("sigma", "The standard deviation (normal, lognormal), in the path's unit or as a percentage "
                               "of the mean, e.g. 3 %"),
                 quantity("lower", "The lower end (uniform, triangular)", "the path's", false, "required there"),
                 quantity("mode", "The most likely value (triangular)", "the path's", false, "required there"),
                 quantity("upper", "The upper end (uniform, triangular)", "the path's", false, "required there"),
                 quantity("min", "The truncation's lower bound", "the path's", false, "none"),
                 quantity("max", "The truncation's upper bound", "the path's", false, "none")}),
        element("envelope",
                "A launch envelope (catapult sweep): over the grid of its two axes (a mass path, then the wind over "
                "deck), the lowest and the highest catapult setting that meet every limit, found by a scan and a "
                "root finder on the study's fidelity",
                {[] {
                     Attribute a = text("speed_path", "The catapult setting searched");
                     a.default_note = "catapult@end_speed";
                     return a;
                 }(),
                 quantity("from", "The lowest setting searched", "the speed path's", true),
                 quantity("to", "The highest setting searched", "the speed path's", true),
                 quantity("tolerance", "The search's resolution", "the speed path's", false, "0.05 m/s"),
                 integer("scan", "Evenly spaced settings tried first, from ... to, to bracket the limits", 3, 50, false,
                         "6"),
                 choice("verify", {"full", "none"}, "Run the envelope's corners at full fidelity", false, "full")},
                {"axis", "limit"}),
        element("limit", "A limit on a summary key: a Monte Carlo study gives the probability of exceeding it, an envelope the settings that meet it",
                {choice("metric", optimizableSummaryKeys(), "A numeric summary key of the run (summary.json)", true),
                 quantity("lower", "The lowest allowed value", "the key's (its suffix)", false, "none"),
                 quantity("upper", "The highest allowed value", "the key's (its suffix)", false, "none"),
                 text("reason", "Why this limit: its source, shown with its result")}),
        element("axis",
                "One model path varied: in a grid, a list of values or from, to and points; in a Latin "
                "hypercube, from and to",
                {text("path", "A model path, e.g. launch_bar@angle", true),
                 text("values", "In a grid: the path's values, separated by ';', each with its unit (e.g. 35 deg; 40 deg)"),
                 quantity("from", "The first point or the range's lower end", "the path's (the same for from and to)",
                          false, "required unless values"),
                 quantity("to", "The last point or the range's upper end", "the path's (the same for from and to)",
                          false, "required unless values"),
                 integer("points", "In a grid: the number of evenly spaced points from 'from' to 'to'", 1,
                         kMaxCases, false, "required with from and to")}),
    };
    return store;
}

const std::vector<Element>& optimizationStore() {
    static const std::vector<Element> store{
        element("optimization",
                "An optimisation study: a base model, design variables, an objective, constraints and the "
                "solver's settings (catapult optimize)",
                {modelFile(),
                 fidelity("The fidelity of the optimiser's launches"),
                 choice("verify", {"full", "reduced", "none"},
                        "The fidelity of the run of the optimum into verify/ (none: no such run)", false, "full"),
                 studyName()},
                {"set", "variable", "objective", "constraint", "finite_differences", "ipopt"}),
        setElement("A model value for every launch of the study: a model path and its value"),
        element("variable", "A design variable: a real-valued model path the optimiser may change, within bounds",
                {text("path", "A real-valued model path, e.g. launch_bar@angle", true),
                 quantity("lower", "The lower bound", "the path's", true),
                 quantity("upper", "The upper bound", "the path's", true),
                 quantity("start", "The start of the search", "the path's", false, "the model's value"),
                 quantity("scale", "The variable's typical change (the solver works in variable/scale)", "the path's",
                          false, "a tenth of upper - lower")}),
        element("objective", "The objective: the sum of its terms, each dimensionless",
                {}, {"target", "profile", "minimize", "maximize"}),
        element("target", "A term ((metric - value)/tolerance)^2",
                metricAttributes({quantity("value", "The target value", "the metric's (its key's suffix)", true),
                                  quantity("tolerance", "The miss that counts as 1 in the objective",
                                           "the metric's (its key's suffix)", true)})),
        element("profile",
                "A term: the mean of ((series - value)/tolerance)^2 over its points, each at its own time after "
                "the event",
                {choice("series", optimizableSeriesColumns(), "A time-series column of the run (timeseries.csv)", true),
                 choice("event", optimizationEvents(), "The event the points' times count from", false, "start"),
                 quantity("tolerance", "The miss that counts as 1 in the objective", "the series' (its suffix)", true)},
                {"point"}),
        element("point", "One time of a profile and the series' target value then",
                {quantity("at", "The time after the profile's event", "s or another time unit", true),
                 quantity("value", "The target value at that time", "the series' (its suffix)", true)}),
        element("minimize", "A term metric/scale",
                metricAttributes({quantity("scale", "The metric's typical magnitude", "the metric's (its key's suffix)",
                                           true)})),
        element("maximize", "A term -metric/scale",
                metricAttributes({quantity("scale", "The metric's typical magnitude", "the metric's (its key's suffix)",
                                           true)})),
        element("constraint", "A bound on a metric: lower, upper or both",
                metricAttributes({quantity("lower", "The lowest allowed value", "the metric's (its key's suffix)", false,
                                           "none"),
                                  quantity("upper", "The highest allowed value", "the metric's (its key's suffix)",
                                           false, "none"),
                                  quantity("scale", "The metric's typical magnitude (Ipopt sees metric/scale)",
                                           "the metric's (its key's suffix)", false,
                                           "the larger bound's magnitude")})),
        element("finite_differences", "How the gradients of the launch metrics are taken",
                {choice("scheme", {"central", "forward"}, "The difference scheme", false, "central"),
                 positive("relative_step", "The step over each variable's scale", "0.01", 0.5)}),
        element("ipopt", "Ipopt's settings",
                {positive("tolerance", "Ipopt's tol (scaled optimality error)", "1e-4"),
                 positive("acceptable_tolerance", "Ipopt's acceptable_tol", "1e-3"),
                 integer("acceptable_iterations", "Ipopt's acceptable_iter", 1, std::numeric_limits<double>::infinity(),
                         false, "3"),
                 positive("acceptable_objective_change", "Ipopt's acceptable_obj_change_tol", "Ipopt's"),
                 positive("constraint_tolerance", "Ipopt's constr_viol_tol, of each constraint's scale", "1e-4"),
                 integer("max_iterations", "Ipopt's max_iter", 1, std::numeric_limits<double>::infinity(), false,
                         "Ipopt's"),
                 integer("print_level", "Ipopt's print_level", 0, 12, false, "Ipopt's")}),
    };
    return store;
}

std::vector<const Element*> pointers(const std::vector<Element>& store) {
    std::vector<const Element*> p;
    for (const Element& e : store) p.push_back(&e);
    return p;
}

const Element& find(const std::vector<Element>& store, std::string_view name, const char* file) {
    for (const Element& e : store)
        if (e.name == name) return e;
    throw std::logic_error(std::string("no table for <") + std::string(name) + "> in the " + file + " file's schema");
}

}  // namespace

const std::vector<const Element*>& studyTables() {
    static const std::vector<const Element*> p = pointers(studyStore());
    return p;
}

const std::vector<const Element*>& optimizationTables() {
    static const std::vector<const Element*> p = pointers(optimizationStore());
    return p;
}

const Element& studyElement(std::string_view name) { return find(studyStore(), name, "study"); }

const Element& optimizationElement(std::string_view name) { return find(optimizationStore(), name, "optimization"); }

std::string studyXsd() { return schema::xsd(studyTables(), "study"); }

std::string optimizationXsd() { return schema::xsd(optimizationTables(), "optimization"); }

}  // namespace catapult::study_schema
