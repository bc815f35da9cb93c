// The launch envelope (study/envelope.h): the root finder on analytic
// functions (including the convex one on which plain regula falsi stalls),
// the search on the model (the lowest setting it finds meets the sink limit,
// one tolerance below it does not), and the bad input the scan reveals (a
// bracket that never changes sign: which point and why).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "model/errors.h"
#include "model/reader.h"
#include "model/units.h"
#include "study/envelope.h"
#include "study/launch.h"
#include "study/study_file.h"
#include "tests/scratch_files.h"

namespace catapult {
namespace {

namespace fs = std::filesystem;

TEST(Illinois, FindsTheRootOfAnAnalyticFunctionToItsTolerance) {
    int evaluations = 0;
    const auto g = [](double v) { return v * v - 2; };  // root √2; g < 0 below it
    const auto [a, b] = illinois(g, 1, g(1), 2, g(2), 1e-12, evaluations);
    EXPECT_LT(g(a), 0);
    EXPECT_GE(g(b), 0);
    EXPECT_LE(std::abs(b - a), 1e-12);
    EXPECT_LE(a, std::sqrt(2.0));
    EXPECT_GE(b, std::sqrt(2.0));
    EXPECT_LE(evaluations, 12);  // superlinear: plain bisection needs 40
    // The other way round: acceptable (g ≥ 0) first, as the highest setting's bracket.
    evaluations = 0;
    const auto h = [](double v) { return 2 - v * v; };
    const auto [c, d] = illinois(h, 1, h(1), 2, h(2), 1e-12, evaluations);
    EXPECT_GE(h(c), 0);
    EXPECT_LT(h(d), 0);
    EXPECT_LE(std::abs(d - c), 1e-12);
}

TEST(Illinois, DoesNotStallWhereRegulaFalsiKeepsOneEnd) {
    // exp(v) − 10 on [0, 5]: convex, so plain regula falsi moves only its
    // left end and the bracket never shrinks to the tolerance.
    int evaluations = 0;
    const auto g = [](double v) { return std::exp(v) - 10; };
    const auto [a, b] = illinois(g, 0, g(0), 5, g(5), 1e-10, evaluations);
    EXPECT_LE(std::abs(b - a), 1e-10);
    EXPECT_NEAR(0.5 * (a + b), std::log(10.0), 1e-10);
    EXPECT_LE(evaluations, 30);
    EXPECT_THROW(illinois(g, 3, g(3), 5, g(5), 1e-6, evaluations), std::invalid_argument);
}

const std::string& kModel = test_files::kDefaultModelPath;

std::string envelopeStudy(const std::string& name, const std::string& envelope_attributes) {
    const std::string path = test_files::scratch("envelope", name + ".xml").string();
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<study model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                        << "  <set path=\"simulation@t_end\" value=\"7 s\"/>\n"
                        << "  <set path=\"simulation@output_interval\" value=\"5 ms\"/>\n"
                        << "  <envelope " << envelope_attributes << " verify=\"none\">\n"
                        << "    <axis path=\"aircraft@mass\" values=\"16 t\"/>\n"
                        << "    <axis path=\"deck@wind_over_deck\" values=\"0 kn\"/>\n"
                        << "    <limit metric=\"sink_off_bow_m\" upper=\"3 m\" reason=\"a test's\"/>\n"
                        << "  </envelope>\n</study>\n";
    return path;
}

// The launch the envelope runs at `speed` (the same overrides, the setting
// written to 17 digits).
double sinkAt(double speed) {
    const LaunchResult r = runLaunch(loadModel(kModel, {"simulation@fidelity=reduced", "simulation@t_end=7 s",
                                                        "simulation@output_interval=5 ms", "aircraft@mass=16 t",
                                                        "deck@wind_over_deck=0 kn",
                                                        "catapult@end_speed=" + units::format(speed, "m/s", 17)}));
    const auto& s = r.summary.at("sink_off_bow_m");
    EXPECT_TRUE(s.has_value());
    return s.value_or(1e9);
}

TEST(Envelope, TheLowestSettingFoundMeetsTheLimitAndOneToleranceBelowDoesNot) {
    const Study st = readStudy(envelopeStudy("one_point", "from=\"40 m/s\" to=\"90 m/s\" tolerance=\"0.1 m/s\" scan=\"6\""));
    ASSERT_TRUE(st.envelope);
    EnvelopeOptions o;
    o.out = test_files::scratch("envelope", "one_point_out").string();
    o.jobs = 1;
    const EnvelopeResult r = runEnvelope(st, o);
    ASSERT_EQ(r.points.size(), 1u);
    const EnvelopePoint& p = r.points[0];
    ASSERT_TRUE(p.lowest);
    EXPECT_EQ(p.lowest_binding, "sink_off_bow_m");
    EXPECT_GT(*p.lowest, 40);
    EXPECT_LT(*p.lowest, 90);
    EXPECT_FALSE(p.highest) << "no upper limit: acceptable up to the range's top";
    EXPECT_LE(p.sink, 3.0);
    // The found setting meets the limit; the bracket's other end, within a
    // tolerance below it, does not.
    ASSERT_TRUE(p.below_lowest);
    EXPECT_LE(*p.lowest - *p.below_lowest, 0.1);
    EXPECT_GT(*p.lowest, *p.below_lowest);
    EXPECT_LE(sinkAt(*p.lowest), 3.0);
    EXPECT_GT(sinkAt(*p.below_lowest), 3.0);
    EXPECT_TRUE(fs::exists(fs::path(o.out) / "envelope.csv"));
    EXPECT_TRUE(fs::exists(fs::path(o.out) / "envelope.json"));
}

void expectBadBracket(const std::string& name, const std::string& attributes, const std::string& fragment) {
    const Study st = readStudy(envelopeStudy(name, attributes));
    EnvelopeOptions o;
    o.out = test_files::scratch("envelope", name + "_out").string();
    try {
        runEnvelope(st, o);
        ADD_FAILURE() << name << ": no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, 5) << e.what();
        EXPECT_NE(std::string(e.what()).find("aircraft@mass = 16 t, deck@wind_over_deck = 0 kn"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(o.out)) << "bad input writes nothing";
}

TEST(Envelope, ABracketThatNeverChangesSignIsBadInputNamingThePointAndWhy) {
    expectBadBracket("too_fast", "from=\"80 m/s\" to=\"95 m/s\" scan=\"3\"", "already meets every limit");
    expectBadBracket("too_slow", "from=\"30 m/s\" to=\"45 m/s\" scan=\"3\"", "sink_off_bow_m =");
}

TEST(Envelope, BadStudiesAreRefusedBeforeAnyLaunch) {
    const auto refused = [](const std::string& name, const std::string& attributes, const std::string& fragment) {
        try {
            readStudy(envelopeStudy(name, attributes));
            ADD_FAILURE() << name << ": taken";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << name << ": " << e.what();
        }
    };
    refused("upside_down", "from=\"90 m/s\" to=\"40 m/s\"", "from must be below to");
    refused("not_a_speed", "from=\"40 kg\" to=\"90 m/s\"", "attribute 'from'");
    refused("out_of_range", "from=\"40 m/s\" to=\"200 m/s\"", "attribute 'to'");
    refused("coarse", "from=\"40 m/s\" to=\"90 m/s\" tolerance=\"20 m/s\"", "tolerance");
    refused("not_a_number", "speed_path=\"simulation@fidelity\" from=\"40\" to=\"90\"", "is not a number");
    refused("few_scans", "from=\"40 m/s\" to=\"90 m/s\" scan=\"2\"", "'scan'");
}

}  // namespace
}  // namespace catapult
