#pragma once
/// Physical units at the input/output boundary: parse `45 deg`, `2.1e-4 m^2`,
/// `180 kN`, `15 kn`, `kN*s/m`, `/rad`, ... into SI, and format SI values in a
/// display unit. Inside the program everything is SI (kg, m, s, A, rad).
///
/// A unit expression is a product or quotient of symbols, each with an
/// optional SI prefix (p n u µ m c d k M G) and an integer power:
///   unit   := ['/'] factor { ('*' | '·' | ' ' | '/') factor }
///   factor := (symbol | '1' | '(' unit ')') ['^' [±]digits | '²' | '³']
/// evaluated left to right (`kN*s/m` = kN·s·m⁻¹, `kg/m^3` = kg·m⁻³).
/// Symbols: m g t s min h A rad deg ° N Pa bar psi J W V Ohm Ω H Wb T Hz L l
/// kn (knot) in ft lbf %. Prefixes apply to the SI symbols and to L and bar;
/// `kn`, `min`, `h`, `t`, `deg` take none.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace catapult::units {

/// A value, unit or attribute that cannot be read. The message says what is
/// wrong (without a file location: the caller adds it).
struct ValueError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// Exponents of the base dimensions mass, length, time, current and angle.
/// Angle is kept as a dimension so that `deg` cannot be given for a length.
struct Dimension {
    enum Base : std::size_t { Mass, Length, Time, Current, Angle, Count };
    std::array<int, Count> exponent{};

    static constexpr Dimension of(int mass, int length, int time, int current = 0, int angle = 0) {
        Dimension d;
        d.exponent[Mass] = mass;
        d.exponent[Length] = length;
        d.exponent[Time] = time;
        d.exponent[Current] = current;
        d.exponent[Angle] = angle;
        return d;
    }

    constexpr Dimension operator*(const Dimension& o) const {
        Dimension d;
        for (std::size_t i = 0; i < Count; ++i) d.exponent[i] = exponent[i] + o.exponent[i];
        return d;
    }
    constexpr Dimension operator/(const Dimension& o) const {
        Dimension d;
        for (std::size_t i = 0; i < Count; ++i) d.exponent[i] = exponent[i] - o.exponent[i];
        return d;
    }
    constexpr Dimension pow(int p) const {
        Dimension d;
        for (std::size_t i = 0; i < Count; ++i) d.exponent[i] = exponent[i] * p;
        return d;
    }
    constexpr bool operator==(const Dimension& o) const {
        for (std::size_t i = 0; i < Count; ++i)
            if (exponent[i] != o.exponent[i]) return false;
        return true;
    }
    constexpr bool operator!=(const Dimension& o) const { return !(*this == o); }
    constexpr bool dimensionless() const { return *this == Dimension{}; }

    /// SI base expression, e.g. "kg*m*s^-2"; "1" when dimensionless.
    std::string base() const;
    /// Name and unit for messages, e.g. "force (N)", "area (m^2)", or the
    /// base expression for a dimension without a name.
    std::string describe() const;
};

/// A unit: value_SI = number · scale.
struct Unit {
    double scale = 1.0;
    Dimension dimension;
};

/// Parses a unit expression; the empty string is the dimensionless unit 1.
/// Throws ValueError naming the unknown symbol or the syntax error.
Unit parseUnit(std::string_view expression);

/// A value split into its number and its unit text ("" when bare).
struct Written {
    double number = 0;
    std::string unit;
};

/// Splits `45deg`, `45 deg`, `2.1e-4 m^2`, `0.3` into number and unit.
/// Throws ValueError when there is no finite number at the start.
Written split(std::string_view text);

/// SI value of `text`, which must have dimension `expected`. A bare number is
/// read in `bare_unit` ("" = SI). Throws ValueError naming both dimensions
/// when the unit has the wrong one.
double toSI(std::string_view text, const Dimension& expected, std::string_view bare_unit = "");

/// A number with `digits` significant digits, shortest form: 0.0003, 1e-05 as
/// 1e-5, 140000.
std::string formatNumber(double value, int digits = 6);

/// An SI value expressed in `unit`: format(3e-4, "m^2") is "0.0003 m^2",
/// format(0.61086524, "deg") is "35 deg"; a dimensionless "" gives the number.
std::string format(double si, std::string_view unit, int digits = 6);

}  // namespace catapult::units
