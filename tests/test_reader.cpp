// Reading the model file: the default model against the reference sheet
// (../shared/reference/parameters.md) in SI, and bad models, each of which
// must fail with the file, the right line, the element and the attribute.
#include <gtest/gtest.h>

#include "tests/model_input_errors.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/errors.h"
#include "model/reader.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using namespace test_models;  // defaultText, replaced, lineOf, expectInputError

// Values are decimal numbers times unit factors such as 1e-3: EXPECT_DOUBLE_EQ's
// 4 ulps cover the rounding of that one product.
TEST(ReadModel, DefaultModelMatchesTheReferenceSheet) {
    const ModelSpec m = loadModel(kModel);
    EXPECT_EQ(m.source, kModel);

    // Aircraft
    EXPECT_DOUBLE_EQ(m.aircraft.mass, 20000.0);
    EXPECT_DOUBLE_EQ(m.aircraft.Ixx, 1.40e5);
    EXPECT_DOUBLE_EQ(m.aircraft.Iyy, 1.70e5);
    EXPECT_DOUBLE_EQ(m.aircraft.Izz, 2.95e5);
    EXPECT_EQ(m.aircraft.Ixz, 0.0);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.span, 18.9);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.area, 90.0);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.chord, 5.3);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.air_density, 1.225);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.CLde, 0.50);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.Cmde, -0.40);
    EXPECT_DOUBLE_EQ(m.aircraft.aero.Cmq, -2.0);
    EXPECT_DOUBLE_EQ(m.aircraft.engine.static_thrust, 71.2e3);
    EXPECT_DOUBLE_EQ(m.aircraft.engine.lapse, 1.0e-3);  // −10 % per 100 m/s

    // Aero table: CL0 0.05 at alpha 0, strictly increasing alpha, 21 rows.
    const AeroTable& t = m.aircraft.aero.table;
    ASSERT_EQ(t.alpha.size(), 21u);
    ASSERT_EQ(t.CL.size(), 21u);
    ASSERT_EQ(t.CD.size(), 21u);
    ASSERT_EQ(t.Cm.size(), 21u);
    EXPECT_DOUBLE_EQ(t.alpha.front(), -10 * kDeg);
    EXPECT_DOUBLE_EQ(t.alpha.back(), 30 * kDeg);
    EXPECT_DOUBLE_EQ(t.CL[5], 0.05);
    EXPECT_EQ(t.alpha[5], 0.0);
    EXPECT_DOUBLE_EQ(t.CD[5], 0.0353);
    for (std::size_t i = 1; i < t.alpha.size(); ++i) EXPECT_GT(t.alpha[i], t.alpha[i - 1]);

    // Gears in the order nose, main_left, main_right.
    ASSERT_EQ(m.gears.size(), 3u);
    EXPECT_EQ(m.gears[0].name, "nose");
    EXPECT_EQ(m.gears[1].name, "main_left");
    EXPECT_EQ(m.gears[2].name, "main_right");
    const GearSpec& n = m.gear("nose");
    const GearSpec& l = m.gear("main_left");
    const GearSpec& r = m.gear("main_right");
    EXPECT_DOUBLE_EQ(n.x, 4.675);    // CG to nose gear
    EXPECT_DOUBLE_EQ(l.x, -0.825);   // CG to main gear
    EXPECT_DOUBLE_EQ(n.x - l.x, 5.50);  // wheelbase
    EXPECT_DOUBLE_EQ(l.y - r.y, 3.20);  // track
    EXPECT_DOUBLE_EQ(n.z, -0.20);
    EXPECT_DOUBLE_EQ(n.unsprung_mass, 60.0);
    EXPECT_DOUBLE_EQ(l.unsprung_mass, 120.0);
    EXPECT_EQ(n.wheels, 2);
    EXPECT_EQ(l.wheels, 1);

    // Nose strut: two-stage.
    EXPECT_DOUBLE_EQ(n.oleo.piston_area, 0.0113);
    EXPECT_DOUBLE_EQ(n.oleo.stroke, 0.45);
    EXPECT_DOUBLE_EQ(n.oleo.p0, 0.90e6);
    EXPECT_DOUBLE_EQ(n.oleo.V0, 3.0e-3);
    EXPECT_DOUBLE_EQ(n.oleo.p0_high, 12.0e6);
    EXPECT_GT(n.oleo.V0_high, 0.0);
    EXPECT_DOUBLE_EQ(n.oleo.gamma, 1.1);
    EXPECT_DOUBLE_EQ(n.oleo.oil_density, 850.0);
    EXPECT_DOUBLE_EQ(n.oleo.orifice_area, 3.0e-4);
    EXPECT_DOUBLE_EQ(n.oleo.Cd_compression, 0.8);
    EXPECT_DOUBLE_EQ(n.oleo.return_area_extension, 1.2e-4);
    EXPECT_DOUBLE_EQ(n.oleo.Cd_return_extension, 0.7);
    EXPECT_DOUBLE_EQ(n.oleo.friction_coefficient, 0.10);
    EXPECT_DOUBLE_EQ(n.oleo.p_atm, 101325.0);  // not in the file: the struct default

    // Main struts: single stage.
    for (const GearSpec* g : {&l, &r}) {
        EXPECT_DOUBLE_EQ(g->oleo.piston_area, 0.0143);
        EXPECT_DOUBLE_EQ(g->oleo.stroke, 0.40);
        EXPECT_DOUBLE_EQ(g->oleo.p0, 1.46e6);
        EXPECT_DOUBLE_EQ(g->oleo.V0, 6.25e-3);
        EXPECT_EQ(g->oleo.V0_high, 0.0);
        EXPECT_DOUBLE_EQ(g->oleo.orifice_area, 4.0e-4);
        EXPECT_DOUBLE_EQ(g->oleo.Cd_compression, 0.8);
        EXPECT_DOUBLE_EQ(g->oleo.return_area_extension, 2.0e-4);
        EXPECT_DOUBLE_EQ(g->oleo.Cd_return_extension, 0.7);
        EXPECT_DOUBLE_EQ(g->fe_tyre.mesh_outer_radius, 0.381);  // as written; the analytic tyre's is its load_radius
        EXPECT_FALSE(g->tyre.table_load.empty()) << "the reduced tyre follows the FE tyre's calibrated rows";
        EXPECT_DOUBLE_EQ(g->tyre.section_width, 0.292);
        EXPECT_DOUBLE_EQ(g->tyre.pressure, 2.1e6);
        EXPECT_DOUBLE_EQ(g->tyre.stiffness, 1.6e6);
        EXPECT_DOUBLE_EQ(g->tyre.damping, 4e3);
    }

    // Tyres. The nose tyres are not the sheet's 22x6.6-10 at 2.4 MPa: the
    // model fits 24x7.7-10 at 2.6 MPa for the loads of the seed's steep
    // launch bars (its comment and the README say why), on the same airframe
    // (the strut and the launch bar's pivot by the 25.8 mm the radius grew).
    EXPECT_DOUBLE_EQ(n.fe_tyre.mesh_outer_radius, 0.3048);
    EXPECT_FALSE(n.tyre.table_load.empty());
    EXPECT_DOUBLE_EQ(n.tyre.section_width, 0.1956);
    EXPECT_DOUBLE_EQ(n.tyre.pressure, 2.6e6);
    EXPECT_DOUBLE_EQ(n.tyre.stiffness, 2.5e6);
    EXPECT_DOUBLE_EQ(n.tyre.damping, 3e3);
    EXPECT_DOUBLE_EQ(n.tyre.rolling_resistance, 0.02);
    EXPECT_DOUBLE_EQ(n.tyre.friction, 0.8);

    // Launch bar, holdback, release element (steel).
    EXPECT_DOUBLE_EQ(m.launch_bar.angle, 35 * kDeg);
    EXPECT_DOUBLE_EQ(m.launch_bar.length, 0.90);
    EXPECT_DOUBLE_EQ(m.launch_bar.mass, 40.0);
    const ReleaseElementParams& e = m.holdback.element;
    EXPECT_DOUBLE_EQ(e.neck_area, kPi * 0.020 * 0.020 / 4);
    EXPECT_DOUBLE_EQ(e.neck_length, 0.025);
    EXPECT_DOUBLE_EQ(e.density, 7850.0);
    EXPECT_DOUBLE_EQ(e.E, 205e9);
    EXPECT_DOUBLE_EQ(e.nu, 0.29);
    EXPECT_DOUBLE_EQ(e.yield, 450e6);
    EXPECT_DOUBLE_EQ(e.ultimate, 585e6);
    EXPECT_DOUBLE_EQ(e.fracture_strain, 0.30);
    EXPECT_DOUBLE_EQ(e.bar_stiffness, 1.0e8);
    EXPECT_DOUBLE_EQ(e.removal_time, 1e-3);

    // Catapult
    const CatapultSpec& c = m.catapult;
    EXPECT_DOUBLE_EQ(c.power_stroke, 91.0);
    EXPECT_DOUBLE_EQ(c.track_length, 103.0);
    EXPECT_DOUBLE_EQ(c.end_speed, 75.0);
    EXPECT_DOUBLE_EQ(c.shuttle_mass, 3000.0);
    EXPECT_DOUBLE_EQ(c.profile.take_tension, 40e3);
    EXPECT_DOUBLE_EQ(c.profile.rise_time, 0.2);
    EXPECT_LE(c.profile.hold_force, 0.0);  // absent: derived from end_speed
    EXPECT_EQ(c.motor.blocks, 8);
    EXPECT_EQ(c.motor.phases, 3);
    EXPECT_DOUBLE_EQ(c.motor.pole_pitch, 0.08);
    EXPECT_DOUBLE_EQ(c.motor.flux_linkage, 0.20);
    EXPECT_DOUBLE_EQ(c.motor.resistance, 5e-3);
    EXPECT_DOUBLE_EQ(c.motor.inductance, 20e-6);
    EXPECT_DOUBLE_EQ(c.motor.voltage_limit, 1520.0);
    EXPECT_DOUBLE_EQ(c.motor.power_limit, 60e6);
    EXPECT_DOUBLE_EQ(c.brake.force, 1.0e6);

    // Deck and run settings
    EXPECT_EQ(m.deck.wind_over_deck, 0.0);
    EXPECT_DOUBLE_EQ(m.deck.gravity, 9.80665);
    EXPECT_DOUBLE_EQ(m.deck.bow_x, 110.0);
    EXPECT_DOUBLE_EQ(m.simulation.t_end, 5.0);
    EXPECT_DOUBLE_EQ(m.simulation.output_interval, 1e-3);
    EXPECT_DOUBLE_EQ(m.simulation.accuracy, 1e-5);
    EXPECT_DOUBLE_EQ(m.simulation.max_step, 5e-3);
    EXPECT_EQ(m.simulation.fidelity, Fidelity::Full);  // the default run is full fidelity
}

TEST(ReadModel, GearLookupByName) {
    const ModelSpec m = loadModel(kModel);
    EXPECT_EQ(m.gear("main_right").name, "main_right");
    EXPECT_THROW(m.gear("tail"), std::out_of_range);
}

TEST(ReadModel, OverridesAppliedBeforeReading) {
    const ModelSpec m = loadModel(kModel, {"launch_bar@angle=45deg", "gear[nose]/oleo@orifice_area=2.1e-4 m^2",
                                           "deck@wind_over_deck=15 kn"});
    EXPECT_DOUBLE_EQ(m.launch_bar.angle, 45 * kDeg);
    EXPECT_DOUBLE_EQ(m.gear("nose").oleo.orifice_area, 2.1e-4);
    EXPECT_DOUBLE_EQ(m.gear("main_left").oleo.orifice_area, 4.0e-4);  // untouched
    EXPECT_DOUBLE_EQ(m.deck.wind_over_deck, 15 * 1852.0 / 3600.0);
}

TEST(ReadModel, BareAngleOverrideIsInDegrees) {
    const ModelSpec m = loadModel(kModel, {"launch_bar@angle=50"});
    EXPECT_DOUBLE_EQ(m.launch_bar.angle, 50 * kDeg);
}

TEST(ReadModel, FidelityAndHoldForceOverrides) {
    const ModelSpec m = loadModel(kModel, {"simulation@fidelity=full", "catapult/profile@hold_force=640 kN"});
    EXPECT_EQ(m.simulation.fidelity, Fidelity::Full);
    EXPECT_DOUBLE_EQ(m.catapult.profile.hold_force, 640e3);
}

TEST(ReadModel, FeSubcyclingDefaultsToTheBeadsAndCanBeOff) {
    EXPECT_TRUE(loadModel(kModel).simulation.fe_subcycle_beads);
    EXPECT_FALSE(loadModel(kModel, {"simulation@fe_subcycling=off"}).simulation.fe_subcycle_beads);
    EXPECT_TRUE(loadModel(kModel, {"simulation@fe_subcycling=beads"}).simulation.fe_subcycle_beads);
}

TEST(ReadModel, BadOverridesNameTheOverride) {
    const auto expectOverrideError = [](const std::string& o, const std::string& fragment) {
        try {
            loadModel(kModel, {o});
            ADD_FAILURE() << "override '" << o << "' accepted";
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("override '" + o + "'"), std::string::npos) << m;
            EXPECT_NE(m.find(fragment), std::string::npos) << m;
        }
    };
    expectOverrideError("launch_bar@angle=70deg", "70deg is not <= 55 deg");
    expectOverrideError("launch_bar@angle=0.9 m", "length");
    expectOverrideError("launch_bar@angel=40deg", "did you mean 'angle'?");
    expectOverrideError("gear[tail]/oleo@orifice_area=1e-4 m^2", "main_left");
    expectOverrideError("launch_bar@angle", "PATH=VALUE");
    expectOverrideError("deck@wind_over_deck=15 kN", "speed");
}

TEST(ReadModel, SeedReplicaMaterialSetsDefaultsAndAttributesOverride) {
    std::string text = defaultText();
    text = replaced(text, "material=\"steel\"", "material=\"seed_replica\"");
    text = replaced(text, "density=\"7850 kg/m^3\" E=\"205 GPa\" nu=\"0.29\"", "E=\"72 GPa\"");
    const ReleaseElementParams e = readModel(ModelDocument::parse(text, "replica.xml")).holdback.element;
    EXPECT_DOUBLE_EQ(e.density, 2700.0);  // from the material
    EXPECT_DOUBLE_EQ(e.nu, 0.3);          // from the material
    EXPECT_DOUBLE_EQ(e.E, 72e9);          // written: overrides the material's 70 GPa
    EXPECT_DOUBLE_EQ(e.yield, 450e6);
}

TEST(ReadModel, AbsentElementsTakeDefaults) {
    std::string text = defaultText();
    text = replaced(text, "<deck wind_over_deck=\"0 kn\" bow_x=\"110 m\" bow_radius=\"2 m\"/>", "");
    const ModelSpec m = readModel(ModelDocument::parse(text, "nodeck.xml"));
    EXPECT_EQ(m.deck.bow_x, DeckSpec{}.bow_x);
    EXPECT_EQ(m.deck.gravity, DeckSpec{}.gravity);
}

// --- Bad models -------------------------------------------------------------

TEST(ReadModelErrors, MalformedXmlGivesTheParserLine) {
    const std::string text = "<catapult_model version=\"1\">\n  <deck bow_x=\"110 m\"\n</catapult_model>\n";
    try {
        ModelDocument::parse(text, "bad.xml");
        FAIL() << "malformed XML accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, 2) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("bad.xml:2: error: malformed XML", 0), 0u) << e.what();
    }
}

TEST(ReadModelErrors, WrongRootAndTrailingElement) {
    EXPECT_THROW(ModelDocument::parse("<model/>", "bad.xml"), InputError);
    EXPECT_THROW(ModelDocument::parse("<catapult_model/>\n<deck/>", "bad.xml"), InputError);
    EXPECT_THROW(ModelDocument::parse("", "bad.xml"), InputError);
    EXPECT_THROW(ModelDocument::load("/nonexistent/model.xml"), InputError);
}

TEST(ReadModelErrors, UnknownElementWithDidYouMean) {
    const std::string text = replaced(defaultText(), "<deck ", "<dekc ");
    expectInputError(text, lineOf(text, "<dekc "),
                     {"unknown element <dekc> in <catapult_model>", "did you mean <deck>?", "allowed:", "<simulation>"});
}

TEST(ReadModelErrors, ElementInTheWrongPlace) {
    const std::string text = replaced(defaultText(), "<deck ", "<tyre/>\n  <deck ");
    expectInputError(text, lineOf(text, "<tyre/>"), {"<tyre> is not allowed in <catapult_model>", "belongs in <gear>"});
}

TEST(ReadModelErrors, MisspelledAttributeWithDidYouMean) {
    const std::string text = replaced(defaultText(), "orifice_area=\"3.0e-4 m^2\"", "orifce_area=\"3.0e-4 m^2\"");
    expectInputError(text, lineOf(text, "orifce_area"),
                     {"<gear name=\"nose\"><oleo> unknown attribute 'orifce_area'", "did you mean 'orifice_area'?",
                      "allowed: piston_area, stroke"});
}

TEST(ReadModelErrors, WrongUnitNamesBothDimensions) {
    const std::string text = replaced(defaultText(), "stroke=\"0.45 m\"", "stroke=\"0.45 kN\"");
    expectInputError(text, lineOf(text, "stroke=\"0.45 kN\""),
                     {"<gear name=\"nose\"><oleo> attribute 'stroke'", "force (N)", "expected length (m)"});
}

TEST(ReadModelErrors, OutOfRangeInTheDocumentedStyle) {
    const std::string text = replaced(defaultText(), "orifice_area=\"3.0e-4 m^2\"", "orifice_area=\"-3e-4 m^2\"");
    const int line = lineOf(text, "orifice_area=\"-3e-4");
    expectInputError(text, line,
                     {"bad.xml:" + std::to_string(line) +
                      ": error: <gear name=\"nose\"><oleo> attribute 'orifice_area': -3e-4 m^2 is not > 0"});
}

TEST(ReadModelErrors, LaunchBarAngleOutsideItsRange) {
    const std::string text = replaced(defaultText(), "angle=\"35 deg\"", "angle=\"60 deg\"");
    expectInputError(text, lineOf(text, "angle=\"60 deg\""),
                     {"<launch_bar> attribute 'angle': 60 deg is not <= 55 deg; allowed [30, 55] deg"});
}

TEST(ReadModelErrors, FractureStrainMustBeInZeroToOne) {
    const std::string text = replaced(defaultText(), "fracture_strain=\"0.30\"", "fracture_strain=\"1.5\"");
    expectInputError(text, lineOf(text, "fracture_strain"),
                     {"<holdback><release_element> attribute 'fracture_strain': 1.5 is not <= 1; allowed (0, 1]"});
}

TEST(ReadModelErrors, MissingGear) {
    std::string text = defaultText();
    const std::size_t begin = text.find("  <gear name=\"main_right\"");
    const std::size_t end = text.find("</gear>", begin) + std::string("</gear>").size();
    ASSERT_NE(begin, std::string::npos);
    text.erase(begin, end - begin);
    expectInputError(text, lineOf(text, "<catapult_model"), {"missing <gear name=\"main_right\">"});
}

TEST(ReadModelErrors, DuplicateGear) {
    const std::string text = replaced(defaultText(), "<gear name=\"main_right\"", "<gear name=\"main_left\"");
    expectInputError(text, lineOf(text, "<gear name=\"main_left\"", 1),
                     {"duplicate <gear name=\"main_left\">",
                      "first at line " + std::to_string(lineOf(text, "<gear name=\"main_left\""))});
}

TEST(ReadModelErrors, UnknownGearNameSuggests) {
    const std::string text = replaced(defaultText(), "<gear name=\"main_right\"", "<gear name=\"main_rigth\"");
    expectInputError(text, lineOf(text, "main_rigth"), {"attribute 'name'", "did you mean 'main_right'?"});
}

TEST(ReadModelErrors, DuplicateSingleElement) {
    const std::string text = replaced(defaultText(), "<deck ", "<deck/>\n  <deck ");
    expectInputError(text, lineOf(text, "<deck ", 0) , {"duplicate <deck>", "first at line"});
}

TEST(ReadModelErrors, UltimateBelowYield) {
    const std::string text = replaced(defaultText(), "ultimate=\"585 MPa\"", "ultimate=\"400 MPa\"");
    expectInputError(text, lineOf(text, "ultimate=\"400 MPa\""),
                     {"<holdback><release_element> ultimate 400 MPa is less than yield 450 MPa"});
}

TEST(ReadModelErrors, CrossFieldRules) {
    const std::string base = defaultText();
    {
        const std::string t = replaced(base, "rim_radius=\"0.127 m\"", "rim_radius=\"0.31 m\"");
        expectInputError(t, lineOf(t, "rim_radius=\"0.31 m\""), {"<gear name=\"nose\"><tyre> rim_radius 0.31 m is not < outer_radius 0.3048 m"});
    }
    {
        const std::string t = replaced(base, "track_length=\"103 m\"", "track_length=\"80 m\"");
        expectInputError(t, lineOf(t, "track_length"), {"<catapult> track_length 80 m is less than power_stroke 91 m"});
    }
    {
        const std::string t = replaced(base, "bow_x=\"110 m\"", "bow_x=\"90 m\"");
        expectInputError(t, lineOf(t, "bow_x"), {"<deck> bow_x 90 m is not > the catapult power_stroke 91 m"});
    }
    {
        const std::string t = replaced(base, "p0_high=\"12.0 MPa\"", "p0_high=\"0.5 MPa\"");
        expectInputError(t, lineOf(t, "p0_high=\"0.5"), {"<gear name=\"nose\"><oleo> p0_high 0.5 MPa is not > p0 0.9 MPa"});
    }
    {
        const std::string t = replaced(replaced(base, "output_interval=\"1 ms\"", "output_interval=\"800 ms\""),
                                       "t_end=\"5.0 s\"", "t_end=\"0.5 s\"");
        expectInputError(t, lineOf(t, "output_interval"), {"<simulation> output_interval 800 ms is longer than t_end 0.5 s"});
    }
    {
        const std::string t = replaced(base, "mass=\"20000 kg\"", "mass=\"400 kg\"");
        expectInputError(t, lineOf(t, "mass=\"400 kg\""), {"<aircraft> mass 400 kg is not larger than the gear unsprung masses"});
    }
    {
        // The reference sheet's 2.0 L high-pressure chamber: 3.0 + 2.0 L of
        // gas against 0.0113 m^2 x 0.45 m = 5.085 L swept.
        const std::string t = replaced(base, "V0_high=\"2.2 L\"", "V0_high=\"2.0 L\"");
        expectInputError(t, lineOf(t, "V0_high=\"2.0 L\""),
                         {"<gear name=\"nose\"><oleo> V0 + V0_high 5 L does not exceed the swept volume piston_area x stroke 5.085 L",
                          "the strut would lock", "allowed: V0 + V0_high > 5.085 L"});
        const std::string u = replaced(base, "V0=\"6.25 L\" gamma=\"1.1\"", "V0=\"5.5 L\" gamma=\"1.1\"");
        expectInputError(u, lineOf(u, "V0=\"5.5 L\""),
                         {"<gear name=\"main_left\"><oleo> V0 5.5 L does not exceed the swept volume piston_area x stroke 5.72 L"});
    }
    {
        const std::string t = replaced(base, "wheel_spacing=\"0.25 m\"", "wheel_spacing=\"0.1 m\"");
        expectInputError(t, lineOf(t, "wheel_spacing"), {"<gear name=\"nose\"> wheel_spacing 0.1 m is less than the tyre section_width"});
    }
}

TEST(ReadModelErrors, AeroTableRules) {
    const std::string base = defaultText();
    {
        const std::string t = replaced(base, "<point alpha=\"4 deg\"", "<point alpha=\"2 deg\"");
        expectInputError(t, lineOf(t, "<point alpha=\"2 deg\"", 1),
                         {"<aircraft><aero><point> attribute 'alpha': 2 deg is not greater than the previous row's 2 deg"});
    }
    {
        std::string t = base;
        const std::size_t first = t.find("      <point ");
        const std::size_t last = t.find("</aero>");
        t.replace(first, last - first, "      <point alpha=\"0 deg\" CL=\"0.05\" CD=\"0.035\" Cm=\"0\"/>\n    ");
        expectInputError(t, lineOf(t, "<aero "), {"at least 2 <point", "found 1"});
    }
    {
        const std::string t = replaced(base, "<point alpha=\"0 deg\" CL=\"0.0500\"", "<point alpha=\"0 deg\"");
        expectInputError(t, lineOf(t, "<point alpha=\"0 deg\""), {"<aircraft><aero><point> attribute 'CL' is required"});
    }
}

TEST(ReadModelErrors, RequiredGearPosition) {
    const std::string text = replaced(defaultText(), "<gear name=\"nose\" x=\"4.675 m\" ", "<gear name=\"nose\" ");
    expectInputError(text, lineOf(text, "<gear name=\"nose\""), {"<gear name=\"nose\"> attribute 'x' is required"});
}

TEST(ReadModelErrors, IntegerChoiceAndText) {
    const std::string base = defaultText();
    {
        const std::string t = replaced(base, "wheels=\"2\"", "wheels=\"2.5\"");
        expectInputError(t, lineOf(t, "wheels=\"2.5\""), {"attribute 'wheels': '2.5' is not a whole number"});
    }
    {
        const std::string t = replaced(base, "fidelity=\"full\"", "fidelity=\"ful\"");
        expectInputError(t, lineOf(t, "fidelity=\"ful\""), {"<simulation> attribute 'fidelity'", "did you mean 'full'?"});
    }
    {
        const std::string t = replaced(base, "fidelity=\"full\"", "fidelity=\"full\" fe_subcycling=\"bead\"");
        expectInputError(t, lineOf(t, "fe_subcycling=\"bead\""),
                         {"<simulation> attribute 'fe_subcycling'", "did you mean 'beads'?"});
    }
    {
        const std::string t = replaced(base, "material=\"steel\"", "material=\"titanium\"");
        expectInputError(t, lineOf(t, "titanium"), {"'titanium' is not one of steel, seed_replica"});
    }
    {
        const std::string t = replaced(base, "<brake force=\"1.0 MN\"/>", "<brake force=\"1.0 MN\">fast</brake>");
        expectInputError(t, lineOf(t, "fast"), {"<catapult><brake> contains text 'fast'"});
    }
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

const char* kNoseTyreEnd = "spin_inertia=\"0.85 kg*m^2\">";

TEST(ReadModel, TyreLoadDeflectionRowsReplaceTheAnalyticCurve) {
    const std::string t = replaced(uncalibratedText(), kNoseTyreEnd,
                                   "spin_inertia=\"0.85 kg*m^2\">\n"
                                   "      <load_point deflection=\"0 mm\" load=\"0 kN\"/>\n"
                                   "      <load_point deflection=\"20 mm\" load=\"70 kN\"/>\n"
                                   "      <load_point deflection=\"60 mm\" load=\"300 kN\"/>\n"
                                   );
    const ModelSpec m = readModel(ModelDocument::parse(t, "table.xml"));
    const AnalyticTyreParams& n = m.gear("nose").tyre;
    ASSERT_EQ(n.table_deflection.size(), 3u);
    EXPECT_DOUBLE_EQ(n.table_deflection[1], 0.020);
    EXPECT_DOUBLE_EQ(n.table_load[2], 300e3);
    EXPECT_TRUE(m.gear("main_left").tyre.table_deflection.empty()) << "rows belong to the one tyre";
    // The law now interpolates the rows: halfway between 20 and 60 mm.
    EXPECT_NEAR(AnalyticTyre(n).elasticLoad(0.040), 185e3, 1e-6);
}

TEST(ReadModelErrors, TyreLoadDeflectionRules) {
    auto rows = [](const std::string& inner) {
        return replaced(uncalibratedText(), kNoseTyreEnd, std::string("spin_inertia=\"0.85 kg*m^2\">\n") + inner);
    };
    {
        const std::string t = rows("      <load_point deflection=\"20 mm\" load=\"70 kN\"/>\n"
                                   "      <load_point deflection=\"20 mm\" load=\"90 kN\"/>\n");
        expectInputError(t, lineOf(t, "load=\"90 kN\""),
                         {"<load_point> attribute 'deflection': 20 mm is not greater than the previous row's 20 mm",
                          "deflection must increase strictly"});
    }
    {
        const std::string t = rows("      <load_point deflection=\"20 mm\" load=\"70 kN\"/>\n"
                                   "      <load_point deflection=\"30 mm\" load=\"60 kN\"/>\n");
        expectInputError(t, lineOf(t, "load=\"60 kN\""), {"attribute 'load': 60 kN is less than the previous row's 70 kN"});
    }
    {
        const std::string t = rows("      <load_point deflection=\"20 mm\" load=\"70 kN\"/>\n");
        expectInputError(t, lineOf(t, "<load_point"), {"is the only row", "at least 2 <load_point"});
    }
    {
        const std::string t = rows("      <load_point deflection=\"20 mm\"/>\n      <load_point deflection=\"30 mm\" load=\"90 kN\"/>\n");
        expectInputError(t, lineOf(t, "<load_point"), {"'load'"});
    }
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

TEST(ReadModel, FiniteElementTyresReadTheirMeshAndMaterials) {
    const ModelSpec m = readModel(ModelDocument::parse(defaultText(), "default.xml"));
    const FeTyreSpec& n = m.gear("nose").fe_tyre;
    EXPECT_DOUBLE_EQ(n.tread_thickness, 0.015);
    EXPECT_DOUBLE_EQ(n.carcass_thickness, 0.008);
    EXPECT_EQ(n.elements_around, 72);
    EXPECT_DOUBLE_EQ(m.gear("main_right").fe_tyre.tread_thickness, 0.020);
    // Absent <rubber>: the reference sheet's tread rubber (shear modulus
    // 2 MPa); the cord layers the model's own.
    EXPECT_DOUBLE_EQ(2 * (n.rubber.A + n.rubber.B), 2e6);
    EXPECT_DOUBLE_EQ(n.fabric.youngs_modulus, 1.5e9);
    EXPECT_DOUBLE_EQ(n.fabric.thickness, 1.5e-3);
    EXPECT_DOUBLE_EQ(m.gear("main_left").fe_tyre.fabric.youngs_modulus, 2.5e9);
    EXPECT_DOUBLE_EQ(m.simulation.coupling_step, 1e-4);
}

TEST(ReadModelErrors, RubberShearModulusMustBePositive) {
    const std::string t = replaced(defaultText(), "flange_thickness=\"10 mm\">",
                                   "flange_thickness=\"10 mm\">\n        <rubber A=\"0.2 MPa\" B=\"-0.3 MPa\"/>");
    expectInputError(t, lineOf(t, "<gear name=\"nose\""), {"<tyre><fe><rubber> A + B = -0.1 MPa is not > 0"});
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

TEST(ReadModel, ACalibratedCurveCountsFromItsLoadRadiusWhileTheMeshKeepsTheOuterRadius) {
    const std::string t = replaced(uncalibratedText(), "spin_inertia=\"0.85 kg*m^2\">",
                                   "spin_inertia=\"0.85 kg*m^2\" load_radius=\"0.3137 m\">\n"
                                   "      <load_point deflection=\"0 mm\" load=\"0 kN\"/>\n"
                                   "      <load_point deflection=\"50 mm\" load=\"70 kN\"/>\n");
    const ModelSpec m = readModel(ModelDocument::parse(t, "calibrated.xml"));
    EXPECT_DOUBLE_EQ(m.gear("nose").tyre.outer_radius, 0.3137);  // the analytic tyre's unloaded radius
    EXPECT_DOUBLE_EQ(m.gear("nose").fe_tyre.mesh_outer_radius, 0.3048);  // the FE mesh's, as written
    EXPECT_DOUBLE_EQ(m.gear("main_left").tyre.outer_radius, 0.381);     // no load_radius: unchanged
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// The FE pin's bad input (issue: a neck wider than the bar, a fracture strain
// outside (0, 1], a yield above the ultimate strength, a mesh too coarse to
// resolve the neck): an InputError at the attribute's line, naming the
// element, the attribute and what is allowed, whatever the fidelity.
TEST(ReadModelErrors, BadBreakingPin) {
    const std::string base = defaultText();
    {
        const std::string t = replaced(base, "bar_diameter=\"32 mm\"", "bar_diameter=\"18 mm\"");
        expectInputError(t, lineOf(t, "neck_diameter=\"20 mm\""),
                         {"<release_element>", "neck_diameter = 0.02 m is not < bar_diameter (0.018 m)"});
    }
    for (const char* bad : {"0", "1.2", "-0.1"}) {
        const std::string t = replaced(base, "fracture_strain=\"0.30\"", std::string("fracture_strain=\"") + bad + "\"");
        expectInputError(t, lineOf(t, std::string("fracture_strain=\"") + bad),
                         {"<release_element> attribute 'fracture_strain'", "(0, 1]"});
    }
    {
        const std::string t = replaced(base, "yield=\"450 MPa\" ultimate=\"585 MPa\"", "yield=\"600 MPa\" ultimate=\"585 MPa\"");
        expectInputError(t, lineOf(t, "ultimate=\"585 MPa\""), {"<release_element>", "ultimate", "must be >= yield"});
    }
    {
        // Equal strengths leave no hardening for the tensile test's peak.
        const std::string t = replaced(base, "yield=\"450 MPa\" ultimate=\"585 MPa\"", "yield=\"585 MPa\" ultimate=\"585 MPa\"");
        expectInputError(t, lineOf(t, "ultimate=\"585 MPa\""), {"<release_element>", "ultimate = 5.85e+08 is not > the yield strength"});
    }
    {
        // A 60 mm neck in 4 elements: 15 mm each, coarser than half its 20 mm diameter.
        std::string t = replaced(base, "neck_length=\"25 mm\"", "neck_length=\"60 mm\"");
        t = replaced(t, "along_neck=\"8\"", "along_neck=\"4\"");
        expectInputError(t, lineOf(t, "along_neck=\"4\""),
                         {"<fe_pin>", "along_neck = 4 gives 15 mm elements along the neck", "raise along_neck"});
    }
    {
        const std::string t = replaced(base, "uniform_strain=\"0.12\"", "uniform_strain=\"0.6\"");
        expectInputError(t, lineOf(t, "uniform_strain=\"0.6\""), {"<release_element>", "uniform_strain = 0.6", "(0, 1]"});
    }
    {
        const std::string t = replaced(base, "core=\"2\"", "core=\"1\"");
        expectInputError(t, lineOf(t, "core=\"1\""), {"<fe_pin> attribute 'core'", "is not in [2, 50]"});
    }
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

using test_models::defaultText;
using test_models::expectInputError;
using test_models::lineOf;
using test_models::replaced;

// The nose tyre's <fe> without the model's bead region, bead rubber and rim
// flanges, with other attributes (and children) written in instead.
std::string noseFe(const std::string& attributes, const std::string& children = "") {
    std::string text = replaced(defaultText(), " bead_height=\"30 mm\" flange_height=\"20 mm\" flange_thickness=\"10 mm\">", ">");
    text = replaced(text, "        <bead_rubber A=\"16 MPa\" B=\"4 MPa\" nu=\"0.49\" density=\"2000 kg/m^3\"/>\n", "");
    const std::string fe = "<fe tread_thickness=\"15 mm\"";
    text = replaced(text, fe, "<fe " + attributes + " tread_thickness=\"15 mm\"");
    if (!children.empty())
        text = replaced(text, "<fabric E=\"1.5 GPa\"", children + "\n        <fabric E=\"1.5 GPa\"");
    return text;
}

TEST(ReadModelErrors, RimFlangesMustFitInsideTheTyre) {
    // Higher than the section less the tread (177.8 - 15 mm).
    std::string t = noseFe("flange_height=\"165 mm\"");
    expectInputError(t, lineOf(t, "flange_height=\"165 mm\""),
                     {"<gear name=\"nose\"><tyre><fe> flange_height 165 mm", "not below the tread's inside",
                      "higher than the tyre's section"});
    // Its rounded top is half its thickness.
    t = noseFe("flange_height=\"4 mm\" flange_thickness=\"10 mm\"");
    expectInputError(t, lineOf(t, "flange_height=\"4 mm\""),
                     {"<fe> flange_height 4 mm", "not above half the flange_thickness"});
    // Two flanges of 30 mm beside a 136.92 mm rim are wider than the 195.6 mm section.
    t = noseFe("flange_height=\"20 mm\" flange_thickness=\"30 mm\"");
    expectInputError(t, lineOf(t, "flange_thickness=\"30 mm\""),
                     {"<fe> rim_width 136.92 mm plus two flanges of 30 mm", "the rim contour does not fit inside the tyre"});
}

TEST(ReadModelErrors, ABeadRegionWeakerThanTheTreadOrTooHigh) {
    std::string t = noseFe("bead_height=\"30 mm\"", "<bead_rubber A=\"0.5 MPa\" B=\"0.1 MPa\"/>");
    expectInputError(t, lineOf(t, "<bead_rubber"),
                     {"<fe><bead_rubber> A 0.5 MPa and B 0.1 MPa", "weaker than the tread <rubber>'s"});
    t = noseFe("bead_height=\"90 mm\"");
    expectInputError(t, lineOf(t, "bead_height=\"90 mm\""),
                     {"<fe> bead_height 90 mm", "not below half the section height"});
}

TEST(ReadModel, TheBeadRegionAndFlangesReachTheFeTyre) {
    const ModelSpec m = readModel(ModelDocument::parse(noseFe("bead_height=\"30 mm\" flange_height=\"20 mm\"",
                                                              "<bead_rubber A=\"10 MPa\" B=\"2 MPa\" density=\"1800\"/>"),
                                                       "good.xml"));
    const FeTyreSpec& f = m.gears[0].fe_tyre;
    EXPECT_DOUBLE_EQ(f.bead_height, 0.030);
    EXPECT_DOUBLE_EQ(f.flange_height, 0.020);
    EXPECT_DOUBLE_EQ(f.flange_thickness, 0.010);  // the default
    EXPECT_DOUBLE_EQ(f.bead_rubber.A, 10e6);
    EXPECT_DOUBLE_EQ(f.bead_rubber.B, 2e6);
    EXPECT_DOUBLE_EQ(f.bead_rubber.nu, 0.49);  // the default
    EXPECT_DOUBLE_EQ(f.bead_rubber.density, 1800);
    // The main tyres keep the model's own (40 mm, 20 mm flanges).
    EXPECT_DOUBLE_EQ(m.gears[1].fe_tyre.bead_height, 0.040);
    EXPECT_DOUBLE_EQ(m.gears[1].fe_tyre.bead_rubber.A, 16e6);
    // Absent, neither, and a bead rubber of the defaults.
    const ModelSpec plain = readModel(ModelDocument::parse(noseFe(""), "plain.xml"));
    EXPECT_EQ(plain.gears[0].fe_tyre.bead_height, 0.0);
    EXPECT_EQ(plain.gears[0].fe_tyre.flange_height, 0.0);
    EXPECT_DOUBLE_EQ(plain.gears[0].fe_tyre.bead_rubber.A, 16e6);
    EXPECT_DOUBLE_EQ(plain.gears[0].fe_tyre.bead_rubber.density, 2000);
}

}  // namespace
}  // namespace catapult
