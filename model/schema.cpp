#include "model/schema.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace catapult::schema {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Range ends, written in the attribute's display unit.
constexpr Bound gt(double v) { return {v, true}; }
constexpr Bound ge(double v) { return {v, false}; }
constexpr Bound lt(double v) { return {v, true}; }
constexpr Bound le(double v) { return {v, false}; }
constexpr Bound kAnyLow{-kInf, false};
constexpr Bound kAnyHigh{kInf, false};

template <class T>
double& slot(const Member<T>& m, T& t, double& scratch) {
    if (auto p = std::get_if<double T::*>(&m)) return t.**p;
    if (auto f = std::get_if<double& (*)(T&)>(&m)) return (*f)(t);
    scratch = static_cast<double>(t.*std::get<int T::*>(m));
    return scratch;
}

// Builds one element's table, binding attributes to the fields of T; the
// defaults come from T's own initialisers.
template <class T>
class Builder {
public:
    Builder(std::string name, std::string meaning) {
        b_.element.name = std::move(name);
        b_.element.meaning = std::move(meaning);
    }

    // A number with a unit stored in member m; bounds in the display unit.
    Builder& real(std::string name, Member<T> m, std::string unit, Bound lo, Bound hi,
                  std::string meaning) {
        double scratch = 0;
        const double def = slot(m, b_.defaults, scratch);
        add(std::move(name), Kind::Real, std::move(unit), def, lo, hi, std::move(meaning));
        b_.fields.push_back({b_.element.attributes.size() - 1, m});
        return *this;
    }

    // A whole number stored in member m.
    Builder& integer(std::string name, int T::*m, int lo, int hi, std::string meaning) {
        add(std::move(name), Kind::Integer, "", b_.defaults.*m, ge(lo), le(hi), std::move(meaning));
        b_.fields.push_back({b_.element.attributes.size() - 1, m});
        return *this;
    }

    // A number read by hand in the reader (no struct field of its own).
    Builder& unbound(std::string name, std::string unit, double default_si, Bound lo, Bound hi,
                     std::string meaning) {
        add(std::move(name), Kind::Real, std::move(unit), default_si, lo, hi, std::move(meaning));
        return *this;
    }

    Builder& choice(std::string name, std::vector<std::string> choices, std::string def,
                    std::string meaning) {
        Attribute& a = add(std::move(name), Kind::Choice, "", 0, kAnyLow, kAnyHigh, std::move(meaning));
        a.choices = std::move(choices);
        a.default_choice = std::move(def);
        return *this;
    }

    // A word read by hand in the reader ("" default: not written).
    Builder& text(std::string name, std::string meaning) {
        add(std::move(name), Kind::Text, "", 0, kAnyLow, kAnyHigh, std::move(meaning));
        return *this;
    }

    Builder& key(std::vector<std::string> choices, std::string meaning) {
        Attribute& a = add("name", Kind::Key, "", 0, kAnyLow, kAnyHigh, std::move(meaning));
        a.choices = std::move(choices);
        a.required = true;
        b_.element.keyed = true;
        b_.element.repeated = true;
        return *this;
    }

    // The last attribute must be written.
    Builder& required() {
        b_.element.attributes.back().required = true;
        return *this;
    }

    // The last (bound, real) attribute defaults to `display_value` instead
    // of the struct's initialiser.
    Builder& defaultsTo(double display_value) {
        Attribute& a = b_.element.attributes.back();
        a.default_value = display_value * units::parseUnit(a.unit).scale;
        double scratch = 0;
        slot(b_.fields.back().member, b_.defaults, scratch) = a.default_value;
        return *this;
    }

    Builder& children(std::vector<std::string> names) {
        b_.element.children = std::move(names);
        return *this;
    }

    Builder& repeated() {
        b_.element.repeated = true;
        return *this;
    }

    Binding<T> build() { return std::move(b_); }

private:
    Attribute& add(std::string name, Kind kind, std::string unit, double def, Bound lo, Bound hi,
                   std::string meaning) {
        const units::Unit u = units::parseUnit(unit);
        Attribute a;
        a.name = std::move(name);
        a.kind = kind;
        a.unit = std::move(unit);
        a.dimension = u.dimension;
        a.default_value = def;
        a.min = {lo.value * u.scale, lo.open};
        a.max = {hi.value * u.scale, hi.open};
        a.meaning = std::move(meaning);
        b_.element.attributes.push_back(std::move(a));
        return b_.element.attributes.back();
    }

    Binding<T> b_;
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::string boundText(const Attribute& a, double v) {
    return v == 0 || a.unit.empty() ? units::formatNumber(v / units::parseUnit(a.unit).scale)
                                    : units::format(v, a.unit);
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
    std::string out;
    for (const std::string& w : words) {
        if (!out.empty()) out += sep;
        out += w;
    }
    return out;
}

// Optimal string alignment distance (Levenshtein plus adjacent transposition),
// case-insensitive: "gaer" is one edit from "gear".
std::size_t editDistance(std::string_view a, std::string_view b) {
    const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[a.size()][b.size()];
}

// "; did you mean 'gear'?" when one of `allowed` is close to `word`: a few
// edits away, or starting with it (`wind` for `wind_over_deck`).
std::string didYouMean(std::string_view word, const std::vector<std::string>& allowed, bool tags) {
    const std::string* best = nullptr;
    std::size_t best_distance = 0;
    for (const std::string& a : allowed) {
        const std::size_t d = editDistance(word, a);
        if (!best || d < best_distance) {
            best = &a;
            best_distance = d;
        }
    }
    // Within a third of the word's length (and at least 2 edits) a typo is likely.
    if (best && best_distance > std::max<std::size_t>(2, word.size() / 3)) {
        best = nullptr;
        for (const std::string& a : allowed) {
            if (word.size() >= 2 && a.size() > word.size() && editDistance(word, a.substr(0, word.size())) == 0) {
                best = &a;
                break;
            }
        }
    }
    if (!best) return {};
    return "; did you mean " + (tags ? "<" + *best + ">" : "'" + *best + "'") + "?";
}

// --- The tables -----------------------------------------------------------

using Gear = GearSpec;
using Oleo = OleoStrutParams;
using Tyre = AnalyticTyreParams;
using Release = ReleaseElementParams;

double& barStiffness(HoldbackSpec& h) { return h.element.bar_stiffness; }

struct MaterialValue {
    std::string_view attribute;
    double value;  // SI
};
struct Material {
    std::string_view name;
    std::vector<MaterialValue> values;
};

const std::vector<Material>& materials() {
    static const std::vector<Material> m = {
        {"steel",
         {{"density", 7850}, {"E", 205e9}, {"nu", 0.29}, {"yield", 450e6}, {"ultimate", 585e6},
          {"hardening", 450e6}, {"uniform_strain", 0.12}}},
        // The seed's Table 1 (density, E, nu, yield); the rest as the steel.
        {"seed_replica",
         {{"density", 2700}, {"E", 70e9}, {"nu", 0.3}, {"yield", 450e6}, {"ultimate", 585e6},
          {"hardening", 450e6}, {"uniform_strain", 0.12}}},
    };
    return m;
}

std::vector<std::string> materialNames() {
    std::vector<std::string> names;
    for (const Material& m : materials()) names.emplace_back(m.name);
    return names;
}

}  // namespace

// --- Attribute and Element ------------------------------------------------

std::string_view Attribute::bareUnit() const {
    return dimension == units::Dimension::of(0, 0, 0, 0, 1) ? std::string_view(unit) : std::string_view();
}

std::string Attribute::allowed() const {
    if (kind == Kind::Choice || kind == Kind::Key) return join(choices, " | ");
    if (kind == Kind::Text) return "text";
    const bool low = std::isfinite(min.value), high = std::isfinite(max.value);
    const std::string suffix = unit.empty() ? "" : " " + unit;
    const double scale = units::parseUnit(unit).scale;
    if (low && high) {
        const int digits = kind == Kind::Integer ? 10 : 6;  // a whole number's bound in full
        return std::string(min.open ? "(" : "[") + units::formatNumber(min.value / scale, digits) + ", " +
               units::formatNumber(max.value / scale, digits) + (max.open ? ")" : "]") + suffix;
    }
    if (low) return std::string(min.open ? "> " : ">= ") + boundText(*this, min.value);
    if (high) return std::string(max.open ? "< " : "<= ") + boundText(*this, max.value);
    return "any";
}

std::string Attribute::defaultText() const {
    if (required) return "required";
    if (!default_note.empty()) return default_note;
    switch (kind) {
        case Kind::Choice: return default_choice;
        case Kind::Key: return "required";
        case Kind::Text: return "none";
        case Kind::Integer: return units::formatNumber(default_value, 10);
        case Kind::Real: break;
    }
    return units::format(default_value, unit);
}

const Attribute* Element::attribute(std::string_view n) const {
    for (const Attribute& a : attributes)
        if (a.name == n) return &a;
    return nullptr;
}

bool Element::allowsChild(std::string_view n) const {
    return std::find(children.begin(), children.end(), n) != children.end();
}

std::vector<std::string> Element::attributeNames() const {
    std::vector<std::string> names;
    for (const Attribute& a : attributes) names.push_back(a.name);
    return names;
}

// --- Typed readers --------------------------------------------------------

double readReal(const Attribute& a, std::string_view text) {
    const double v = units::toSI(text, a.dimension, a.bareUnit());
    const bool below = a.min.open ? !(v > a.min.value) : !(v >= a.min.value);
    const bool above = a.max.open ? !(v < a.max.value) : !(v <= a.max.value);
    if (below || above) {
        std::string why = below ? std::string("is not ") + (a.min.open ? "> " : ">= ") + boundText(a, a.min.value)
                                : std::string("is not ") + (a.max.open ? "< " : "<= ") + boundText(a, a.max.value);
        if (std::isfinite(a.min.value) && std::isfinite(a.max.value)) why += "; allowed " + a.allowed();
        throw units::ValueError(std::string(trim(text)) + " " + why);
    }
    return v;
}

int readInteger(const Attribute& a, std::string_view text) {
    const std::string_view t = trim(text);
    int v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
        throw units::ValueError("'" + std::string(t) + "' is not a whole number");
    if (v < a.min.value || v > a.max.value) {
        // "3 is not in [1, 2]"; with one end only, "0 is not >= 1".
        const bool both = std::isfinite(a.min.value) && std::isfinite(a.max.value);
        throw units::ValueError(std::string(t) + (both ? " is not in " : " is not ") + a.allowed());
    }
    return v;
}

std::string readChoice(const Attribute& a, std::string_view text) {
    const std::string t(trim(text));
    if (std::find(a.choices.begin(), a.choices.end(), t) != a.choices.end()) return t;
    throw units::ValueError("'" + t + "' is not one of " + join(a.choices, ", ") + didYouMean(t, a.choices, false));
}

void validate(const Attribute& a, std::string_view text) {
    switch (a.kind) {
        case Kind::Real: readReal(a, text); return;
        case Kind::Integer: readInteger(a, text); return;
        case Kind::Choice:
        case Kind::Key: readChoice(a, text); return;
        case Kind::Text:
            if (trim(text).empty()) throw units::ValueError("an empty value; write the text or leave the attribute out");
            return;
    }
}

std::string suggest(std::string_view word, const std::vector<std::string>& allowed, bool tags) {
    if (allowed.empty()) return {};
    std::vector<std::string> shown;
    for (const std::string& a : allowed) shown.push_back(tags ? "<" + a + ">" : a);
    const std::string hint = didYouMean(word, allowed, tags);
    return hint + (hint.empty() ? "; allowed: " : " allowed: ") + join(shown, ", ");
}

// --- Element tables ---------------------------------------------------------

template <>
const Binding<ModelSpec>& binding<ModelSpec>() {
    static const Binding<ModelSpec> b =
        Builder<ModelSpec>("catapult_model", "a catapult launch: aircraft, gear, launch bar, holdback, catapult, deck")
            .unbound("version", "", 1, ge(1), le(1), "file format version (1)")
            .children({"aircraft", "gear", "launch_bar", "holdback", "catapult", "deck", "simulation"})
            .build();
    return b;
}

template <>
const Binding<AircraftSpec>& binding<AircraftSpec>() {
    using A = AircraftSpec;
    static const Binding<A> b =
        Builder<A>("aircraft", "the airframe as one rigid body: mass and inertia about the CG, gear and wheels included")
            .real("mass", &A::mass, "kg", gt(0), le(200000), "total mass, gear and wheels included")
            .real("Ixx", &A::Ixx, "kg*m^2", gt(0), kAnyHigh, "roll inertia about the CG")
            .real("Iyy", &A::Iyy, "kg*m^2", gt(0), kAnyHigh, "pitch inertia about the CG")
            .real("Izz", &A::Izz, "kg*m^2", gt(0), kAnyHigh, "yaw inertia about the CG")
            .real("Ixz", &A::Ixz, "kg*m^2", kAnyLow, kAnyHigh, "product of inertia about the CG")
            .real("cg_x", &A::cg_x, "m", ge(-2), le(2),
                  "CG along body x (forward) from the reference point the body positions are given from (gears, "
                  "thrust point, tail bumper, aerodynamic moment centre, bow distance); 0: they are from the CG")
            .children({"aero", "engine", "tail_bumper"})
            .build();
    return b;
}

template <>
const Binding<AeroParams>& binding<AeroParams>() {
    using P = AeroParams;
    static const Binding<P> b =
        Builder<P>("aero", "aerodynamic coefficients (Eq. 18), tabulated against angle of attack in <point> rows")
            .real("area", &P::area, "m^2", gt(0), le(1000), "reference wing area S")
            .real("chord", &P::chord, "m", gt(0), le(50), "mean aerodynamic chord c")
            .real("span", &P::span, "m", gt(0), le(100), "wing span b")
            .real("air_density", &P::air_density, "kg/m^3", gt(0), le(2), "air density rho")
            .real("CLde", &P::CLde, "/rad", ge(-10), le(10), "lift per radian of elevator")
            .real("Cmde", &P::Cmde, "/rad", ge(-10), le(10), "pitching moment per radian of elevator")
            .real("Cmq", &P::Cmq, "/rad", ge(-100), le(0), "pitch damping per unit q*c/(2V)")
            .real("elevator", &P::elevator, "deg", ge(-30), le(30), "preset elevator, negative trailing edge up")
            .children({"point"})
            .build();
    return b;
}

template <>
const Binding<AeroPoint>& binding<AeroPoint>() {
    using P = AeroPoint;
    static const Binding<P> b =
        Builder<P>("point", "one row of the aerodynamic table; alpha strictly increasing, at least 2 rows")
            .real("alpha", &P::alpha, "deg", ge(-90), le(90), "angle of attack").required()
            .real("CL", &P::CL, "", ge(-5), le(5), "lift coefficient").required()
            .real("CD", &P::CD, "", ge(0), le(5), "drag coefficient").required()
            .real("Cm", &P::Cm, "", ge(-5), le(5), "pitching moment coefficient, nose up positive").required()
            .repeated()
            .build();
    return b;
}

template <>
const Binding<EngineParams>& binding<EngineParams>() {
    using P = EngineParams;
    static const Binding<P> b =
        Builder<P>("engine", "engine thrust F = T0*(1 - lapse*V) along a tilted thrust line")
            .real("thrust", &P::static_thrust, "kN", ge(0), le(1000), "static thrust T0")
            .real("lapse", &P::lapse, "s/m", ge(0), le(0.01), "fractional thrust loss per m/s of airspeed")
            .real("thrust_angle", &P::thrust_angle, "deg", ge(-30), le(30), "nose-up tilt of the thrust line from body x")
            .real("x", &P::x, "m", ge(-50), le(50), "thrust point, body x")
            .real("z", &P::z, "m", ge(-10), le(10), "thrust point, body z")
            .build();
    return b;
}

template <>
const Binding<TailBumperParams>& binding<TailBumperParams>() {
    using P = TailBumperParams;
    static const Binding<P> b =
        Builder<P>("tail_bumper", "lowest point of the aft fuselage: penalty contact with the deck (tail strike); omit for none")
            .real("x", &P::x, "m", ge(-50), le(50), "contact point, body x from the CG").required()
            .real("y", &P::y, "m", ge(-20), le(20), "contact point, body y from the CG")
            .real("z", &P::z, "m", ge(-10), le(10), "contact point, body z from the CG").required()
            .real("stiffness", &P::stiffness, "MN/m", gt(0), le(1e4), "contact stiffness k")
            .real("damping", &P::damping, "kN*s/m", ge(0), le(1e4), "contact damping c")
            .real("friction", &P::friction, "", ge(0), le(2), "friction coefficient on the deck")
            .real("friction_velocity", &P::friction_velocity, "m/s", gt(0), le(10), "sliding speed at which friction is fully developed")
            .build();
    return b;
}

template <>
const Binding<GearSpec>& binding<GearSpec>() {
    static const Binding<Gear> b =
        Builder<Gear>("gear", "one landing gear: strut attachment, piston and wheels, with <oleo> and <tyre>")
            .key({"nose", "main_left", "main_right"}, "which gear")
            .real("x", &Gear::x, "m", ge(-50), le(50), "strut top, body x (forward)").required()
            .real("y", &Gear::y, "m", ge(-20), le(20), "strut top, body y (port)").required()
            .real("z", &Gear::z, "m", ge(-10), le(10), "strut top, body z (up)").required()
            .real("length", &Gear::length, "m", gt(0), le(5), "strut top to axle, fully extended").required()
            .real("rake", &Gear::rake, "deg", ge(-30), le(30), "strut tilt from body -z, top leaning aft positive")
            .real("unsprung_mass", &Gear::unsprung_mass, "kg", gt(0), le(5000), "piston, axle and brakes, wheels excluded")
            .integer("wheels", &Gear::wheels, 1, 2, "wheels on the axle (2: twin)")
            .real("wheel_spacing", &Gear::wheel_spacing, "m", ge(0), le(3), "between twin wheel centres")
            .children({"oleo", "tyre"})
            .build();
    return b;
}

template <>
const Binding<OleoStrutParams>& binding<OleoStrutParams>() {
    static const Binding<Oleo> b =
        Builder<Oleo>("oleo", "oleo-pneumatic strut: air spring (Eq. 20), orifice damping (Eq. 21), friction, end stops")
            .real("piston_area", &Oleo::piston_area, "m^2", gt(0), le(1), "air piston area A_a")
            .real("stroke", &Oleo::stroke, "m", gt(0), le(3), "usable stroke")
            .real("p0", &Oleo::p0, "MPa", gt(0), le(100), "absolute gas pressure fully extended")
            .real("V0", &Oleo::V0, "L", gt(0), le(1000), "gas volume fully extended")
            .real("p0_high", &Oleo::p0_high, "MPa", ge(0), le(200), "high-pressure chamber precharge (two-stage)")
            .real("V0_high", &Oleo::V0_high, "L", ge(0), le(1000), "high-pressure chamber volume; 0: single stage")
            .real("gamma", &Oleo::gamma, "", ge(1), le(1.67), "polytropic exponent")
            .real("p_atm", &Oleo::p_atm, "kPa", ge(0), le(200), "atmospheric pressure")
            .real("oil_density", &Oleo::oil_density, "kg/m^3", ge(500), le(1500), "hydraulic oil density")
            .real("hydraulic_area", &Oleo::hydraulic_area, "m^2", gt(0), le(1), "area pumping oil through the main orifice A_h")
            .real("orifice_area", &Oleo::orifice_area, "m^2", gt(0), le(1), "main orifice area A_d")
            .real("Cd_compression", &Oleo::Cd_compression, "", gt(0), le(1), "main orifice discharge coefficient, compression")
            .real("Cd_extension", &Oleo::Cd_extension, "", gt(0), le(1), "main orifice discharge coefficient, extension")
            .real("return_hydraulic_area", &Oleo::return_hydraulic_area, "m^2", ge(0), le(1), "area pumping oil through the return holes A_hl; 0: none")
            .real("return_area_compression", &Oleo::return_area_compression, "m^2", ge(0), le(1), "return orifice area in compression; 0: check valve open")
            .real("return_area_extension", &Oleo::return_area_extension, "m^2", ge(0), le(1), "return orifice area in extension")
            .real("Cd_return_compression", &Oleo::Cd_return_compression, "", gt(0), le(1), "return orifice discharge coefficient, compression")
            .real("Cd_return_extension", &Oleo::Cd_return_extension, "", gt(0), le(1), "return orifice discharge coefficient, extension")
            .real("friction_coefficient", &Oleo::friction_coefficient, "", ge(0), le(1), "bearing friction per unit side load")
            .real("friction_velocity", &Oleo::friction_velocity, "m/s", gt(0), le(1), "stroke rate at which friction is fully developed")
            .real("stop_stiffness", &Oleo::stop_stiffness, "MN/m", gt(0), le(1e4), "end stop penalty stiffness")
            .real("stop_damping", &Oleo::stop_damping, "kN*s/m", ge(0), le(1e5), "end stop damping")
            .build();
    return b;
}

template <>
const Binding<AnalyticTyreParams>& binding<AnalyticTyreParams>() {
    static const Binding<Tyre> b =
        Builder<Tyre>("tyre", "aircraft tyre: size, inflation, radial stiffness, slip and rolling")
            .real("outer_radius", &Tyre::outer_radius, "m", gt(0), le(2), "unloaded outer radius R")
            .real("rim_radius", &Tyre::rim_radius, "m", gt(0), le(2), "rim radius (deflection limit R - r_rim)")
            .real("section_width", &Tyre::section_width, "m", gt(0), le(1), "section width")
            .real("pressure", &Tyre::pressure, "MPa", gt(0), le(10), "inflation pressure")
            .real("stiffness", &Tyre::stiffness, "MN/m", gt(0), le(1000), "radial stiffness at small deflection k")
            .real("stiffening_deflection", &Tyre::stiffening_deflection, "m", gt(0), le(1), "deflection scale of the stiffening, F = k*d*(1 + d/d_s)")
            .real("damping", &Tyre::damping, "kN*s/m", ge(0), le(1000), "radial damping c")
            .real("rolling_resistance", &Tyre::rolling_resistance, "", ge(0), le(0.5), "rolling resistance coefficient f_rr")
            .real("friction", &Tyre::friction, "", ge(0), le(2), "peak tyre-deck friction mu")
            .real("slip_stiffness", &Tyre::slip_stiffness, "", gt(0), le(100), "longitudinal force per unit slip per N of load")
            .real("cornering_stiffness", &Tyre::cornering_stiffness, "/rad", gt(0), le(100), "lateral force per radian of slip per N of load")
            .real("relaxation_length", &Tyre::relaxation_length, "m", gt(0), le(5), "slip relaxation length sigma")
            .real("mass", &Tyre::mass, "kg", gt(0), le(1000), "wheel and tyre mass")
            .real("spin_inertia", &Tyre::spin_inertia, "kg*m^2", gt(0), le(100), "wheel and tyre inertia about the axle")
            .real("load_radius", &Tyre::load_radius, "m", ge(0), le(2), "unloaded radius the load_point rows are measured from (catapult calibrate writes the FE tyre's inflated radius); 0: outer_radius")
            .children({"load_point", "fe"})
            .build();
    return b;
}

template <>
const Binding<FeTyreSpec>& binding<FeTyreSpec>() {
    using P = FeTyreSpec;
    static const Binding<P> b =
        Builder<P>("fe", "the finite-element tyre (full fidelity): mesh, thicknesses, tread contact; with <rubber> and <fabric>")
            .real("rim_width", &P::rim_width, "m", ge(0), le(2), "between the rim flanges (0: 0.7 of the section width)")
            .real("tread_thickness", &P::tread_thickness, "mm", gt(0), le(500), "rubber thickness at the crown")
            .real("carcass_thickness", &P::carcass_thickness, "mm", gt(0), le(500), "sidewall rubber thickness")
            .real("bead_thickness", &P::bead_thickness, "mm", ge(0), le(500), "axial rubber thickness of each bead on the rim seat, tapering to the sidewall's at the widest point (0: carcass_thickness)")
            .integer("elements_around", &P::elements_around, 3, 2000, "hexahedra around the circumference")
            .integer("elements_across", &P::elements_across, 2, 500, "hexahedra along the section from bead to bead")
            .integer("elements_through", &P::elements_through, 1, 20, "hexahedra through the rubber thickness")
            .real("rubber_damping", &P::rubber_damping, "s", ge(0), le(1e-2), "stiffness-proportional damping beta of the rubber (hysteresis)")
            .real("penalty_scale", &P::penalty_scale, "", gt(0), le(4), "tread-deck penalty scale n of Eq. 13")
            .real("stiffening", &P::stiffening, "", ge(1), le(100), "nonlinear penalty parameter epsilon of Eq. 11 (1: linear)")
            .real("contact_thickness", &P::contact_thickness, "mm", gt(0), le(100), "contact thickness H_cont of Eq. 11")
            .real("contact_damping", &P::contact_damping, "", ge(0), le(1), "contact damping ratio xi of Eq. 12")
            .real("flange_height", &P::flange_height, "mm", ge(0), le(500), "rim flange height above the bead seat; the tyre's surfaces then bear on the rim's seat and flanges (0: only the beads hold the tyre)")
            .real("flange_thickness", &P::flange_thickness, "mm", gt(0), le(100), "rim flange axial thickness, its top fully rounded")
            .real("bead_height", &P::bead_height, "mm", ge(0), le(500), "the bead region (bead bundle, apex, chafer) above the bead seat: the rubber elements within it are of <bead_rubber> (0: none)")
            .children({"rubber", "fabric", "bead_rubber"})
            .build();
    return b;
}

template <>
const Binding<fe::MooneyRivlinParams>& binding<fe::MooneyRivlinParams>() {
    using P = fe::MooneyRivlinParams;
    static const Binding<P> b =
        Builder<P>("rubber", "the tyre's rubber, compressible Mooney-Rivlin (Eq. 23); shear modulus 2(A + B)")
            .real("A", &P::A, "MPa", ge(-100), le(100), "Mooney-Rivlin A (C10)")
            .real("B", &P::B, "MPa", ge(-100), le(100), "Mooney-Rivlin B (C01)")
            .real("nu", &P::nu, "", ge(0), le(0.4999), "Poisson's ratio at small strain")
            .real("density", &P::density, "kg/m^3", gt(0), le(5000), "rubber density")
            .build();
    return b;
}

template <>
const Binding<BeadRubberSpec>& binding<BeadRubberSpec>() {
    using P = BeadRubberSpec;
    using M = fe::MooneyRivlinParams;
    static const Binding<P> b =
        Builder<P>("bead_rubber", "the FE tyre's bead region (bead bundle, apex filler, chafer) homogenised, compressible Mooney-Rivlin as <rubber>; at least as stiff as the tread rubber")
            .real("A", static_cast<double P::*>(&M::A), "MPa", ge(-1000), le(1000), "Mooney-Rivlin A (C10)")
            .real("B", static_cast<double P::*>(&M::B), "MPa", ge(-1000), le(1000), "Mooney-Rivlin B (C01)")
            .real("nu", static_cast<double P::*>(&M::nu), "", ge(0), le(0.4999), "Poisson's ratio at small strain")
            .real("density", static_cast<double P::*>(&M::density), "kg/m^3", gt(0), le(10000), "density (rubber and the bundle's steel)")
            .build();
    return b;
}

template <>
const Binding<fe::MembraneMaterial>& binding<fe::MembraneMaterial>() {
    using P = fe::MembraneMaterial;
    static const Binding<P> b =
        Builder<P>("fabric", "the tyre's inner cord layer as an isotropic membrane (St Venant-Kirchhoff)")
            .real("E", &P::youngs_modulus, "GPa", gt(0), le(1000), "homogenised Young's modulus")
            .real("nu", &P::poisson_ratio, "", gt(-1), le(0.5), "Poisson's ratio")
            .real("thickness", &P::thickness, "mm", gt(0), le(100), "layer thickness")
            .real("density", &P::density, "kg/m^3", gt(0), le(20000), "layer density")
            .build();
    return b;
}

template <>
const Binding<TyreLoadPoint>& binding<TyreLoadPoint>() {
    using P = TyreLoadPoint;
    static const Binding<P> b =
        Builder<P>("load_point", "one row of the tyre's radial load-deflection curve (measured or calibrated from the FE tyre); "
                                 "when given (at least 2 rows, deflection strictly increasing, load not decreasing) it replaces stiffness and stiffening_deflection")
            .real("deflection", &P::deflection, "mm", ge(0), le(1000), "radial deflection").required()
            .real("load", &P::load, "kN", ge(0), le(1e5), "radial load at that deflection").required()
            .repeated()
            .build();
    return b;
}

template <>
const Binding<LaunchBarSpec>& binding<LaunchBarSpec>() {
    using L = LaunchBarSpec;
    static const Binding<L> b =
        Builder<L>("launch_bar", "the bar from the nose gear piston to the catapult shuttle")
            .real("angle", &L::angle, "deg", ge(30), le(55), "bar angle to the deck in the tensioned hook-up")
            .real("length", &L::length, "m", gt(0), le(5), "pivot to shuttle engagement")
            .real("mass", &L::mass, "kg", gt(0), le(1000), "bar mass")
            .real("pivot_x", &L::pivot_x, "m", ge(-5), le(5), "pivot ahead of the nose axle, body x")
            .real("pivot_z", &L::pivot_z, "m", ge(-5), le(5), "pivot above the nose axle")
            .real("retract_stiffness", &L::retract_stiffness, "N*m/rad", ge(0), le(1e8), "uplock spring after separation")
            .real("retract_damping", &L::retract_damping, "N*m*s/rad", ge(0), le(1e7), "uplock damping after separation")
            .build();
    return b;
}

template <>
const Binding<HoldbackSpec>& binding<HoldbackSpec>() {
    using H = HoldbackSpec;
    static const Binding<H> b =
        Builder<H>("holdback", "the holdback from the nose gear fitting to a deck anchor, through the release element")
            .real("fitting_x", &H::fitting_x, "m", ge(-5), le(5), "fitting behind (negative) the nose axle, body x")
            .real("fitting_z", &H::fitting_z, "m", ge(-5), le(5), "fitting above the nose axle")
            .real("length", &H::length, "m", gt(0), le(10), "fitting to the deck anchor")
            .real("bar_stiffness", &barStiffness, "MN/m", gt(0), le(1e6), "holdback bar and fittings in series with the element")
            .children({"release_element"})
            .build();
    return b;
}

template <>
const Binding<ReleaseElementParams>& binding<ReleaseElementParams>() {
    static const Binding<Release> b = [] {
        const double neck_diameter = std::sqrt(4.0 * Release{}.neck_area / kPi);
        return Builder<Release>("release_element", "the necked breaking pin: elastic-plastic bar that fractures at strain eps_m (the lumped element's law; with <pull_point> and <fracture_point> rows, the FE pin's measured curve)")
            .choice("material", materialNames(), "steel", "sets density, E, nu, yield, ultimate, hardening, uniform_strain (explicit attributes override)")
            .unbound("neck_diameter", "mm", neck_diameter, gt(0), le(200), "neck diameter d (neck area pi*d^2/4)")
            .real("neck_length", &Release::neck_length, "mm", gt(0), le(500), "neck length L_n")
            .real("density", &Release::density, "kg/m^3", gt(0), le(25000), "density (default from material)")
            .real("E", &Release::E, "GPa", gt(0), le(1000), "Young's modulus (default from material)")
            .real("nu", &Release::nu, "", ge(0), lt(0.5), "Poisson's ratio (default from material)")
            .real("yield", &Release::yield, "MPa", gt(0), le(5000), "yield strength sigma_y (default from material)")
            .real("ultimate", &Release::ultimate, "MPa", gt(0), le(5000), "tensile strength sigma_u, the largest engineering stress of a tensile test (lumped element: its stress cap; default from material)")
            .real("hardening", &Release::hardening, "MPa", ge(0), le(1e6), "lumped element: plastic hardening modulus H (default from material)")
            .real("uniform_strain", &Release::uniform_strain, "", gt(0), lt(1), "FE pin: plastic log strain at the tensile test's largest load, where necking starts (default from material)")
            .real("damage_onset", &Release::damage_onset, "", ge(0), le(10), "FE pin: equivalent strain (Eq. 26) where the isotropic damage starts")
            .real("damage_at_fracture", &Release::damage_at_fracture, "", ge(0), lt(1), "FE pin: damage D at the fracture strain (the stress scaled by 1 - D, rising linearly from the onset)")
            .real("fracture_strain", &Release::fracture_strain, "", gt(0), le(1), "fracture strain eps_m (Eq. 26 equivalent strain)")
            .real("removal_time", &Release::removal_time, "ms", gt(0), le(1000), "lumped element: time over which the broken element lets go (the FE pin removes a failed element over 100 steps)")
            .text("pin_calibration", "the FE pin the <pull_point> and <fracture_point> rows were written from (catapult calibrate): a hash of its shape, mesh, material and integration, eps_m excluded; other rows are stale and a run recalibrates in process")
            .children({"pull_point", "fracture_point", "fe_pin"})
            .build();
    }();
    return b;
}

template <>
const Binding<ReleasePullPoint>& binding<ReleasePullPoint>() {
    using P = ReleasePullPoint;
    static const Binding<P> b =
        Builder<P>("pull_point", "one row of the release element's backbone, the FE pin's pull against its own elongation on monotonic "
                                 "loading (catapult calibrate); with <fracture_point> rows (at least 2 rows, from 0 mm and 0 kN, elongation "
                                 "strictly increasing) it replaces the lumped element's bilinear law")
            .real("elongation", &P::elongation, "mm", ge(0), le(1000), "the pin's own elongation u (the holdback bar excluded)").required()
            .real("force", &P::force, "kN", ge(0), le(1e5), "the pin's pull at that elongation").required()
            .repeated()
            .build();
    return b;
}

template <>
const Binding<ReleaseFracturePoint>& binding<ReleaseFracturePoint>() {
    using P = ReleaseFracturePoint;
    static const Binding<P> b =
        Builder<P>("fracture_point", "the FE pin's own elongation at fracture for one fracture strain (catapult calibrate); the "
                                     "element breaks at the elongation interpolated at its fracture_strain (rows: fracture_strain "
                                     "strictly increasing, elongation increasing)")
            .real("fracture_strain", &P::fracture_strain, "", gt(0), le(1), "the fracture strain eps_m of the pull").required()
            .real("elongation", &P::elongation, "mm", gt(0), le(1000), "the pin's own elongation at its first element failure").required()
            .repeated()
            .build();
    return b;
}

template <>
const Binding<FePinSpec>& binding<FePinSpec>() {
    using P = FePinSpec;
    static const Binding<P> b =
        Builder<P>("fe_pin", "the finite-element breaking pin (full fidelity): shank and transition either side of the neck, its mesh and integration")
            .real("bar_diameter", &P::bar_diameter, "mm", gt(0), le(500), "diameter of the shanks either side of the neck (> neck_diameter)")
            .real("transition_length", &P::transition_length, "mm", gt(0), le(500), "neck to shank, a cosine profile with no kink at either end")
            .real("shank_length", &P::shank_length, "mm", gt(0), le(1000), "each shank, from the transition to the grip")
            .integer("core", &P::core, 2, 50, "section: elements along each edge of the core square of a quarter section")
            .integer("ring", &P::ring, 1, 50, "section: elements from the core square out to the surface")
            .integer("along_neck", &P::along_neck, 4, 500, "elements along the neck")
            .integer("along_transition", &P::along_transition, 2, 200, "elements along each transition")
            .integer("along_shank", &P::along_shank, 1, 200, "elements along each shank")
            .choice("section", {"quarter", "full"}, "quarter", "quarter: a quarter of the section with symmetry planes (axial load); full: the whole section")
            .real("time_step", &P::time_step, "us", ge(0), lt(1000), "mass-scaling target step while tensioning (quasi-static; the added mass is reported); 0: no scaling")
            .real("necking_time_step", &P::necking_time_step, "us", ge(0), lt(1000), "mass-scaling target step from the necking onset on (the largest plastic strain reaching uniform_strain); 0: the physical mass")
            .real("hourglass", &P::hourglass, "", ge(0), le(0.5), "hourglass stiffness coefficient of the one-point elements")
            .real("damping", &P::damping, "", ge(0), lt(0.5), "viscous damping of the highest mode, fraction of critical")
            .real("regularisation_length", &P::regularisation_length, "mm", ge(0), le(100), "radius of the sphere the equivalent strain is averaged over for damage and failure (0: each element its own)")
            .build();
    return b;
}

template <>
const Binding<CatapultSpec>& binding<CatapultSpec>() {
    using C = CatapultSpec;
    static const Binding<C> b =
        Builder<C>("catapult", "electromagnetic catapult: track, shuttle, launch setting")
            .real("power_stroke", &C::power_stroke, "m", gt(0), le(500), "powered stroke of the shuttle")
            .real("track_length", &C::track_length, "m", gt(0), le(500), "track length, brake run included")
            .real("shuttle_mass", &C::shuttle_mass, "kg", gt(0), le(100000), "moving mass of the shuttle")
            .real("end_speed", &C::end_speed, "m/s", gt(0), le(150), "launch setting: commanded end speed")
            .real("shuttle_friction", &C::shuttle_friction, "N", ge(0), le(1e6), "shuttle rolling resistance")
            .children({"motor", "profile", "brake"})
            .build();
    return b;
}

template <>
const Binding<LinearMotorParams>& binding<LinearMotorParams>() {
    using M = LinearMotorParams;
    static const Binding<M> b =
        Builder<M>("motor", "linear synchronous motor (Eqs. 24-25), per stator block")
            .integer("blocks", &M::blocks, 1, 100, "parallel stator blocks acting on the shuttle")
            .integer("phases", &M::phases, 1, 12, "phases m")
            .real("pole_pitch", &M::pole_pitch, "m", gt(0), le(1), "pole pitch tau")
            .real("flux_linkage", &M::flux_linkage, "Wb", gt(0), le(100), "peak flux linkage lambda")
            .real("resistance", &M::resistance, "mOhm", gt(0), le(10000), "phase resistance R")
            .real("inductance", &M::inductance, "uH", gt(0), le(1e6), "phase inductance L")
            .real("voltage_limit", &M::voltage_limit, "V", gt(0), le(1e6), "line-to-line peak voltage limit")
            .real("power_limit", &M::power_limit, "MW", gt(0), le(1000), "electromagnetic power limit, all blocks")
            .build();
    return b;
}

template <>
const Binding<ThrustProfileParams>& binding<ThrustProfileParams>() {
    using P = ThrustProfileParams;
    static const Binding<P> b =
        Builder<P>("profile", "programmed thrust: take-tension, linear rise from fire time, hold")
            .real("take_tension", &P::take_tension, "kN", ge(0), le(10000), "shuttle pre-tension")
            .real("fire_time", &P::fire_time, "s", ge(0), le(10), "start of the rise")
            .real("rise_time", &P::rise_time, "s", gt(0), le(10), "duration of the rise")
            .real("hold_force", &P::hold_force, "kN", ge(0), le(10000), "held thrust; 0 or absent: derived from end_speed")
            .defaultsTo(0)
            .build();
    return b;
}

template <>
const Binding<ShuttleBrakeParams>& binding<ShuttleBrakeParams>() {
    using P = ShuttleBrakeParams;
    static const Binding<P> b =
        Builder<P>("brake", "shuttle brake after the power stroke")
            .real("force", &P::force, "MN", gt(0), le(100), "braking force")
            .real("velocity", &P::velocity, "m/s", gt(0), le(10), "speed over which the force fades to zero at rest")
            .build();
    return b;
}

template <>
const Binding<DeckSpec>& binding<DeckSpec>() {
    using D = DeckSpec;
    static const Binding<D> b =
        Builder<D>("deck", "the flight deck and the air over it")
            .real("wind_over_deck", &D::wind_over_deck, "m/s", ge(-30), le(30), "headwind along the track")
            .real("bow_x", &D::bow_x, "m", gt(0), le(1000), "bow edge along the track from the CG at hook-up")
            .real("bow_radius", &D::bow_radius, "m", ge(0), le(50), "rounding of the bow edge")
            .real("gravity", &D::gravity, "m/s^2", gt(0), le(20), "gravitational acceleration")
            .build();
    return b;
}

template <>
const Binding<SimulationSpec>& binding<SimulationSpec>() {
    using S = SimulationSpec;
    static const Binding<S> b =
        Builder<S>("simulation", "run settings")
            .real("t_end", &S::t_end, "s", gt(0), le(100), "end of the run")
            .real("output_interval", &S::output_interval, "ms", gt(0), le(1000), "time between output rows")
            .real("accuracy", &S::accuracy, "", gt(0), le(0.1), "integrator relative accuracy")
            .real("max_step", &S::max_step, "ms", gt(0), le(1000), "largest integrator step")
            .real("coupling_step", &S::coupling_step, "ms", gt(0), le(10), "macro step H of the FE-multibody coupling (full fidelity)")
            .real("fe_step_safety", &S::fe_step_safety, "", gt(0), le(1), "FE time step over the stable step of Eq. 5 (full fidelity)")
            .choice("fidelity", {"reduced", "full"}, "reduced", "reduced: analytic tyres, lumped release element; full: FE")
            .choice("fe_subcycling", {"beads", "off"}, "beads", "beads: each FE tyre's stiff bead region at its own shorter stable step inside the rest's (multiple time stepping); off: one step for every element")
            .build();
    return b;
}

const std::vector<const Element*>& elements() {
    static const std::vector<const Element*> all = {
        &binding<ModelSpec>().element,        &binding<AircraftSpec>().element,
        &binding<AeroParams>().element,       &binding<AeroPoint>().element,
        &binding<EngineParams>().element,     &binding<TailBumperParams>().element,
        &binding<GearSpec>().element,
        &binding<OleoStrutParams>().element,  &binding<AnalyticTyreParams>().element,
        &binding<TyreLoadPoint>().element,    &binding<FeTyreSpec>().element,
        &binding<fe::MooneyRivlinParams>().element, &binding<BeadRubberSpec>().element,
        &binding<fe::MembraneMaterial>().element,
        &binding<LaunchBarSpec>().element,    &binding<HoldbackSpec>().element,
        &binding<ReleaseElementParams>().element, &binding<ReleasePullPoint>().element,
        &binding<ReleaseFracturePoint>().element, &binding<FePinSpec>().element,
        &binding<CatapultSpec>().element,
        &binding<LinearMotorParams>().element, &binding<ThrustProfileParams>().element,
        &binding<ShuttleBrakeParams>().element, &binding<DeckSpec>().element,
        &binding<SimulationSpec>().element,
    };
    return all;
}

const Element& root() { return binding<ModelSpec>().element; }

const Element* find(std::string_view name) {
    for (const Element* e : elements())
        if (e->name == name) return e;
    return nullptr;
}

// --- Release element materials ------------------------------------------

ReleaseElementParams releaseElementDefaults(std::string_view material) {
    const Binding<Release>& b = binding<Release>();
    const auto m = std::find_if(materials().begin(), materials().end(),
                                [&](const Material& x) { return x.name == material; });
    if (m == materials().end())
        throw units::ValueError("unknown material '" + std::string(material) + "'" + suggest(material, materialNames()));
    Release p = b.defaults;
    for (const MaterialValue& v : m->values) {
        for (const Field<Release>& f : b.fields) {
            if (b.element.attributes[f.attribute].name != v.attribute) continue;
            double scratch = 0;
            slot(f.member, p, scratch) = v.value;
        }
    }
    return p;
}

double releaseElementDefault(std::string_view material, std::string_view attribute) {
    const Binding<Release>& b = binding<Release>();
    Release p = releaseElementDefaults(material);
    for (const Field<Release>& f : b.fields) {
        if (b.element.attributes[f.attribute].name != attribute) continue;
        double scratch = 0;
        return slot(f.member, p, scratch);
    }
    const Attribute* a = b.element.attribute(attribute);
    if (!a) throw std::invalid_argument("release_element has no attribute '" + std::string(attribute) + "'");
    return a->default_value;
}

double neckArea(double diameter) { return kPi * diameter * diameter / 4.0; }

}  // namespace catapult::schema
