// Units at the input boundary: every form the model files and the command
// line use, prefixes, knots, and the wrong dimension rejected with both
// dimensions named.
#include <gtest/gtest.h>

#include <string>

#include "model/units.h"

namespace catapult::units {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr Dimension kNone{};
constexpr Dimension kLength = Dimension::of(0, 1, 0);
constexpr Dimension kArea = Dimension::of(0, 2, 0);
constexpr Dimension kVolume = Dimension::of(0, 3, 0);
constexpr Dimension kMass = Dimension::of(1, 0, 0);
constexpr Dimension kTime = Dimension::of(0, 0, 1);
constexpr Dimension kAngle = Dimension::of(0, 0, 0, 0, 1);
constexpr Dimension kSpeed = Dimension::of(0, 1, -1);
constexpr Dimension kForce = Dimension::of(1, 1, -2);
constexpr Dimension kPressure = Dimension::of(1, -1, -2);
constexpr Dimension kPower = Dimension::of(1, 2, -3);

// Conversions are products of exact decimal factors: a few ulps.
constexpr double kRel = 1e-14;

void expectSI(std::string_view text, const Dimension& d, double expected, std::string_view bare = "") {
    const double got = toSI(text, d, bare);
    EXPECT_NEAR(got, expected, kRel * std::abs(expected)) << "value '" << text << "'";
}

TEST(Units, AnglesWithAndWithoutSpaceAndBareDegrees) {
    expectSI("45deg", kAngle, kPi / 4);
    expectSI("45 deg", kAngle, kPi / 4);
    expectSI("45", kAngle, kPi / 4, "deg");  // bare angle: the attribute's documented unit
    expectSI("0.5 rad", kAngle, 0.5);
    expectSI("45\xC2\xB0", kAngle, kPi / 4);  // 45°
    expectSI("-6 deg", kAngle, -6 * kPi / 180);
}

TEST(Units, BareNumbersAreSI) {
    expectSI("0.3", kNone, 0.3);
    expectSI("1e-5", kNone, 1e-5);
    expectSI("20000", kMass, 20000);
    expectSI("+2.5", kLength, 2.5);
}

TEST(Units, PowersProductsAndQuotients) {
    expectSI("2.1e-4 m^2", kArea, 2.1e-4);
    expectSI("1.40e5 kg*m^2", Dimension::of(1, 2, 0), 1.4e5);
    expectSI("3 kN*s/m", Dimension::of(1, 0, -1), 3000);
    expectSI("850 kg/m^3", Dimension::of(1, -3, 0), 850);
    expectSI("1.0e8 N/m", Dimension::of(1, 0, -2), 1e8);
    expectSI("2.5 MN/m", Dimension::of(1, 0, -2), 2.5e6);
    expectSI("1.0e-3 s/m", Dimension::of(0, -1, 1), 1e-3);
    expectSI("0.50 /rad", Dimension::of(0, 0, 0, 0, -1), 0.5);
    expectSI("2e4 N*m/rad", Dimension::of(1, 2, -2, 0, -1), 2e4);
    expectSI("9.80665 m/s^2", Dimension::of(0, 1, -2), 9.80665);
    expectSI("1 m s^-1", kSpeed, 1.0);        // a space multiplies
    expectSI("5 kg/(m*s^2)", kPressure, 5.0);  // parentheses group
    expectSI("1 m\xC2\xB2", kArea, 1.0);       // m²
    expectSI("50 1/s", Dimension::of(0, 0, -1), 50);
}

TEST(Units, SIPrefixes) {
    expectSI("180 kN", kForce, 180e3);
    expectSI("12 MPa", kPressure, 12e6);
    expectSI("205 GPa", kPressure, 205e9);
    expectSI("20 mm", kLength, 0.020);
    expectSI("5 mOhm", Dimension::of(1, 2, -3, -2), 5e-3);
    expectSI("20 uH", Dimension::of(1, 2, -2, -2), 20e-6);
    expectSI("20 \xC2\xB5H", Dimension::of(1, 2, -2, -2), 20e-6);  // µH
    expectSI("60 MW", kPower, 60e6);
    expectSI("2 ms", kTime, 2e-3);
    expectSI("15 kg", kMass, 15);
    expectSI("2 cm", kLength, 0.02);
}

TEST(Units, NamedUnits) {
    expectSI("0.20 Wb", Dimension::of(1, 2, -2, -1), 0.2);
    expectSI("1520 V", Dimension::of(1, 2, -3, -1), 1520);
    expectSI("644 Hz", Dimension::of(0, 0, -1), 644);
    expectSI("3 L", kVolume, 3e-3);
    expectSI("6.25 L", kVolume, 6.25e-3);
    expectSI("100 mL", kVolume, 1e-4);
    expectSI("10 bar", kPressure, 1e6);
    expectSI("2 min", kTime, 120);
    expectSI("20 t", kMass, 20000);
    expectSI("30 %", kNone, 0.3);
}

TEST(Units, KnotsAndKilometresPerHour) {
    expectSI("15 kn", kSpeed, 15 * 1852.0 / 3600.0);
    expectSI("0 kn", kSpeed, 0.0);
    expectSI("36 km/h", kSpeed, 10.0);
}

TEST(Units, WrongDimensionNamesBoth) {
    try {
        toSI("180 kN", kArea);
        FAIL() << "a force accepted for an area";
    } catch (const ValueError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("force"), std::string::npos) << m;
        EXPECT_NE(m.find("area"), std::string::npos) << m;
        EXPECT_NE(m.find("kN"), std::string::npos) << m;
    }
    EXPECT_THROW(toSI("45 deg", kLength), ValueError);
    EXPECT_THROW(toSI("0.3 m", kNone), ValueError);
    EXPECT_THROW(toSI("15 kn", kForce), ValueError);
    EXPECT_THROW(toSI("1 rad", kNone), ValueError);  // angle is a dimension of its own
    EXPECT_THROW(toSI("3", kLength, "deg"), ValueError);
}

TEST(Units, MalformedValuesAndUnknownSymbols) {
    EXPECT_THROW(toSI("", kLength), ValueError);
    EXPECT_THROW(toSI("m", kLength), ValueError);
    EXPECT_THROW(toSI("abc", kNone), ValueError);
    EXPECT_THROW(toSI("nan", kNone), ValueError);
    EXPECT_THROW(toSI("inf", kNone), ValueError);
    EXPECT_THROW(toSI("3 furlong", kLength), ValueError);
    EXPECT_THROW(toSI("3 m^", kLength), ValueError);
    EXPECT_THROW(toSI("3 (m", kLength), ValueError);
    EXPECT_THROW(toSI("3 m/", kLength), ValueError);
    EXPECT_THROW(toSI("3 kdeg", kAngle), ValueError);  // deg takes no prefix
    try {
        toSI("3 xyz", kLength);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown unit 'xyz'"), std::string::npos) << e.what();
    }
}

TEST(Units, ExactSymbolsWinOverPrefixes) {
    // `min` is minutes, not milli-inch; `Pa` is pascal; `kn` knots; `ft` feet.
    EXPECT_EQ(parseUnit("min").scale, 60.0);
    EXPECT_EQ(parseUnit("kn").dimension, kSpeed);
    EXPECT_EQ(parseUnit("Pa").dimension, kPressure);
    EXPECT_DOUBLE_EQ(parseUnit("ft").scale, 0.3048);
    EXPECT_DOUBLE_EQ(parseUnit("mm").scale, 1e-3);
}

TEST(Units, DimensionDescriptions) {
    EXPECT_EQ(kForce.describe(), "force (N)");
    EXPECT_EQ(kArea.describe(), "area (m^2)");
    EXPECT_EQ(kNone.describe(), "dimensionless (1)");
    EXPECT_EQ(Dimension::of(2, 1, 0).describe(), "kg^2*m");
}

TEST(Units, FormatInDisplayUnit) {
    EXPECT_EQ(format(3e-4, "m^2"), "0.0003 m^2");
    EXPECT_EQ(format(35 * kPi / 180, "deg"), "35 deg");
    EXPECT_EQ(format(0.6108652, "deg"), "35 deg");  // 6 significant digits hide the rounding of spec.h
    EXPECT_EQ(format(180e3, "kN"), "180 kN");
    EXPECT_EQ(format(1e-5, ""), "1e-5");
    EXPECT_EQ(format(0.3, ""), "0.3");
    EXPECT_EQ(format(2e-3, "L"), "2 L");
    EXPECT_EQ(format(15 * 1852.0 / 3600.0, "kn"), "15 kn");
    EXPECT_EQ(formatNumber(-0.0), "0");
    EXPECT_EQ(formatNumber(1.5e7), "1.5e7");
}

TEST(Units, FormatThenParseRoundTrips) {
    for (const double v : {3e-4, 0.61, 205e9, 1e-5, 12.5, -6.0}) {
        for (const char* unit : {"m^2", "deg", "GPa", "", "kN*s/m"}) {
            const Unit u = parseUnit(unit);
            const std::string text = format(v, unit, 15);
            EXPECT_NEAR(toSI(text, u.dimension), v, 1e-12 * std::abs(v)) << text;
        }
    }
}

}  // namespace
}  // namespace catapult::units
