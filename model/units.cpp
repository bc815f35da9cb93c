#include "model/units.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

namespace catapult::units {
namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr Dimension kNone{};
constexpr Dimension kMass = Dimension::of(1, 0, 0);
constexpr Dimension kLength = Dimension::of(0, 1, 0);
constexpr Dimension kTime = Dimension::of(0, 0, 1);
constexpr Dimension kCurrent = Dimension::of(0, 0, 0, 1);
constexpr Dimension kAngle = Dimension::of(0, 0, 0, 0, 1);
constexpr Dimension kForce = Dimension::of(1, 1, -2);
constexpr Dimension kPressure = Dimension::of(1, -1, -2);
constexpr Dimension kEnergy = Dimension::of(1, 2, -2);
constexpr Dimension kPower = Dimension::of(1, 2, -3);
constexpr Dimension kVoltage = Dimension::of(1, 2, -3, -1);
constexpr Dimension kResistance = Dimension::of(1, 2, -3, -2);
constexpr Dimension kInductance = Dimension::of(1, 2, -2, -2);
constexpr Dimension kFlux = Dimension::of(1, 2, -2, -1);
constexpr Dimension kFluxDensity = Dimension::of(1, 0, -2, -1);
constexpr Dimension kFrequency = Dimension::of(0, 0, -1);
constexpr Dimension kVolume = Dimension::of(0, 3, 0);
constexpr Dimension kSpeed = Dimension::of(0, 1, -1);

struct Symbol {
    std::string_view name;
    double scale;
    Dimension dimension;
    bool prefixable;
};

// Exact symbols are tried before prefix + symbol, so `min`, `kn`, `Pa`, `ft`
// never split into a prefix and something else.
const Symbol kSymbols[] = {
    {"m", 1.0, kLength, true},
    {"g", 1e-3, kMass, true},
    {"t", 1e3, kMass, false},
    {"s", 1.0, kTime, true},
    {"min", 60.0, kTime, false},
    {"h", 3600.0, kTime, false},
    {"A", 1.0, kCurrent, true},
    {"rad", 1.0, kAngle, true},
    {"deg", kPi / 180.0, kAngle, false},
    {"\xC2\xB0", kPi / 180.0, kAngle, false},  // °
    {"N", 1.0, kForce, true},
    {"Pa", 1.0, kPressure, true},
    {"bar", 1e5, kPressure, true},
    {"psi", 6894.757293168361, kPressure, false},
    {"J", 1.0, kEnergy, true},
    {"W", 1.0, kPower, true},
    {"V", 1.0, kVoltage, true},
    {"Ohm", 1.0, kResistance, true},
    {"ohm", 1.0, kResistance, true},
    {"\xCE\xA9", 1.0, kResistance, true},  // Ω
    {"H", 1.0, kInductance, true},
    {"Wb", 1.0, kFlux, true},
    {"T", 1.0, kFluxDensity, true},
    {"Hz", 1.0, kFrequency, true},
    {"L", 1e-3, kVolume, true},
    {"l", 1e-3, kVolume, true},
    {"kn", 1852.0 / 3600.0, kSpeed, false},
    {"knot", 1852.0 / 3600.0, kSpeed, false},
    {"in", 0.0254, kLength, false},
    {"ft", 0.3048, kLength, false},
    {"lbf", 4.4482216152605, kForce, false},
    {"%", 0.01, kNone, false},
};

struct Prefix {
    std::string_view name;
    double scale;
};

const Prefix kPrefixes[] = {
    {"p", 1e-12}, {"n", 1e-9}, {"u", 1e-6}, {"\xC2\xB5", 1e-6} /* µ */, {"\xCE\xBC", 1e-6} /* μ */,
    {"m", 1e-3},  {"c", 1e-2}, {"d", 1e-1}, {"k", 1e3},  {"M", 1e6},  {"G", 1e9},
};

struct NamedDimension {
    Dimension dimension;
    std::string_view name;
    std::string_view unit;
};

const NamedDimension kNamed[] = {
    {kNone, "dimensionless", "1"},
    {kMass, "mass", "kg"},
    {kLength, "length", "m"},
    {kTime, "time", "s"},
    {kCurrent, "current", "A"},
    {kAngle, "angle", "rad"},
    {Dimension::of(0, 2, 0), "area", "m^2"},
    {kVolume, "volume", "m^3"},
    {kSpeed, "speed", "m/s"},
    {Dimension::of(0, 1, -2), "acceleration", "m/s^2"},
    {Dimension::of(0, -1, 1), "inverse speed", "s/m"},
    {kFrequency, "frequency", "Hz"},
    {kForce, "force", "N"},
    {kPressure, "pressure", "Pa"},
    {kEnergy, "energy or moment", "J"},
    {kPower, "power", "W"},
    {Dimension::of(1, -3, 0), "density", "kg/m^3"},
    {Dimension::of(1, 0, -2), "stiffness", "N/m"},
    {Dimension::of(1, 0, -1), "damping", "N*s/m"},
    {Dimension::of(1, 2, 0), "moment of inertia", "kg*m^2"},
    {Dimension::of(0, 0, 0, 0, -1), "per angle", "/rad"},
    {Dimension::of(1, 2, -2, 0, -1), "rotational stiffness", "N*m/rad"},
    {Dimension::of(1, 2, -1, 0, -1), "rotational damping", "N*m*s/rad"},
    {kVoltage, "voltage", "V"},
    {kResistance, "resistance", "Ohm"},
    {kInductance, "inductance", "H"},
    {kFlux, "magnetic flux", "Wb"},
    {kFluxDensity, "magnetic flux density", "T"},
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

Unit power(const Unit& u, int p) { return {std::pow(u.scale, p), u.dimension.pow(p)}; }

std::optional<Unit> lookupSymbol(std::string_view name) {
    for (const Symbol& s : kSymbols)
        if (s.name == name) return Unit{s.scale, s.dimension};
    for (const Prefix& p : kPrefixes) {
        if (name.size() <= p.name.size() || name.substr(0, p.name.size()) != p.name) continue;
        const std::string_view rest = name.substr(p.name.size());
        for (const Symbol& s : kSymbols)
            if (s.prefixable && s.name == rest) return Unit{p.scale * s.scale, s.dimension};
    }
    return std::nullopt;
}

std::string knownSymbols() {
    std::string list;
    for (const Symbol& s : kSymbols) {
        if (!list.empty()) list += ' ';
        list += s.name;
    }
    return list;
}

// Recursive-descent parser of the grammar in units.h.
class UnitParser {
public:
    explicit UnitParser(std::string_view text) : s_(text) {}

    Unit parse() {
        skipSpace();
        if (atEnd()) return {};
        Unit u = expression();
        skipSpace();
        if (!atEnd()) fail("unexpected '" + std::string(s_.substr(i_)) + "'");
        return u;
    }

private:
    Unit expression() {
        Unit u;
        bool first = true;
        for (;;) {
            skipSpace();
            bool divide = false;
            if (consume("/")) {
                divide = true;
            } else if (!first) {
                if (consume("*") || consume("\xC2\xB7")) {  // ·
                } else if (!startsFactor()) {
                    break;  // end, or ')' of the enclosing factor
                }
            }
            const Unit f = factor();
            u.scale = divide ? u.scale / f.scale : u.scale * f.scale;
            u.dimension = divide ? u.dimension / f.dimension : u.dimension * f.dimension;
            first = false;
        }
        return u;
    }

    Unit factor() {
        skipSpace();
        Unit base;
        if (consume("(")) {
            base = expression();
            skipSpace();
            if (!consume(")")) fail("missing ')'");
        } else if (consume("1")) {
            base = Unit{};
        } else {
            base = symbol();
        }
        return power(base, exponent());
    }

    int exponent() {
        if (consume("\xC2\xB2")) return 2;  // ²
        if (consume("\xC2\xB3")) return 3;  // ³
        if (!consume("^")) return 1;
        int sign = 1;
        if (consume("-")) sign = -1;
        else consume("+");
        const std::size_t start = i_;
        while (!atEnd() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
        if (i_ == start) fail("'^' needs an integer power");
        int p = 0;
        std::from_chars(s_.data() + start, s_.data() + i_, p);
        return sign * p;
    }

    Unit symbol() {
        const std::size_t start = i_;
        if (consume("%") || consume("\xC2\xB0")) return *lookupSymbol(s_.substr(start, i_ - start));
        while (!atEnd() && symbolChar()) {
        }
        if (i_ == start) {
            if (atEnd()) fail("a unit symbol is missing at the end");
            fail("unexpected '" + std::string(s_.substr(i_)) + "'");
        }
        const std::string_view name = s_.substr(start, i_ - start);
        if (auto u = lookupSymbol(name)) return *u;
        const std::string known = " (known: " + knownSymbols() + ", with prefixes p n u m c d k M G)";
        if (name == trim(s_)) throw ValueError("unknown unit '" + std::string(name) + "'" + known);
        fail("unknown symbol '" + std::string(name) + "'" + known);
    }

    // Advances over one character of a symbol name: an ASCII letter, µ, μ or Ω.
    bool symbolChar() {
        const unsigned char c = static_cast<unsigned char>(s_[i_]);
        if (std::isalpha(c)) {
            ++i_;
            return true;
        }
        return consume("\xC2\xB5") || consume("\xCE\xBC") || consume("\xCE\xA9");
    }

    bool startsFactor() const {
        if (atEnd()) return false;
        const unsigned char c = static_cast<unsigned char>(s_[i_]);
        return std::isalpha(c) || c == '(' || c == '1' || c == '%' || c >= 0x80;
    }

    bool consume(std::string_view token) {
        if (s_.substr(i_, token.size()) != token) return false;
        i_ += token.size();
        return true;
    }
    void skipSpace() {
        while (!atEnd() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    bool atEnd() const { return i_ >= s_.size(); }
    [[noreturn]] void fail(const std::string& what) const {
        throw ValueError("unit '" + std::string(s_) + "': " + what);
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

}  // namespace

std::string Dimension::base() const {
    static constexpr std::string_view kBase[Count] = {"kg", "m", "s", "A", "rad"};
    std::string out;
    for (std::size_t i = 0; i < Count; ++i) {
        if (exponent[i] == 0) continue;
        if (!out.empty()) out += '*';
        out += kBase[i];
        if (exponent[i] != 1) out += "^" + std::to_string(exponent[i]);
    }
    return out.empty() ? "1" : out;
}

std::string Dimension::describe() const {
    for (const NamedDimension& n : kNamed)
        if (n.dimension == *this) return std::string(n.name) + " (" + std::string(n.unit) + ")";
    return base();
}

Unit parseUnit(std::string_view expression) { return UnitParser(expression).parse(); }

Written split(std::string_view text) {
    const std::string_view t = trim(text);
    if (t.empty()) throw ValueError("empty value");
    std::size_t start = 0;
    if (t.front() == '+') start = 1;  // from_chars takes no '+'
    double number = 0;
    const auto [end, ec] = std::from_chars(t.data() + start, t.data() + t.size(), number);
    if (ec != std::errc() || (start == 1 && t.size() > 1 && t[1] == '-'))
        throw ValueError("'" + std::string(t) + "' does not start with a number");
    if (!std::isfinite(number)) throw ValueError("'" + std::string(t) + "' is not a finite number");
    return {number, std::string(trim(std::string_view(end, t.data() + t.size() - end)))};
}

double toSI(std::string_view text, const Dimension& expected, std::string_view bare_unit) {
    const Written w = split(text);
    if (w.unit.empty() && bare_unit.empty()) return w.number;  // a bare number is SI
    const std::string_view unit_text = w.unit.empty() ? bare_unit : std::string_view(w.unit);
    const Unit u = parseUnit(unit_text);
    if (u.dimension != expected) {
        throw ValueError(std::string(trim(text)) + ": unit '" + std::string(unit_text) + "' is " +
                         u.dimension.describe() + ", expected " + expected.describe());
    }
    return w.number * u.scale;
}

std::string formatNumber(double value, int digits) {
    if (value == 0) return "0";  // also −0
    std::string s = fmt::format("{:.{}g}", value, digits);
    // 1e-05 → 1e-5, 1e+07 → 1e7
    const std::size_t e = s.find('e');
    if (e == std::string::npos) return s;
    std::string mantissa = s.substr(0, e);
    const bool negative = s[e + 1] == '-';
    std::string power = s.substr(e + 2);
    power.erase(0, std::min(power.find_first_not_of('0'), power.size() - 1));
    return mantissa + "e" + (negative ? "-" : "") + power;
}

std::string format(double si, std::string_view unit, int digits) {
    const Unit u = parseUnit(unit);
    const std::string number = formatNumber(si / u.scale, digits);
    return unit.empty() ? number : number + " " + std::string(unit);
}

}  // namespace catapult::units
