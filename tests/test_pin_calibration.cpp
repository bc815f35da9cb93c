// The lumped release element calibrated from the FE pin (model/fe_pin.h,
// subsystems/release_element.h): the element with rows from slow pulls of
// the default model's FE pin against those pulls, step by step, at
// ε_m = 0.28, 0.30, 0.32 (the bound: the force at the same holdback
// elongation within 5 % of the peak along the whole curve, the fracture
// elongation within 5 %); the default model file's rows fresh and as close;
// stale, absent and out-of-range rows recalibrated in process; and the rows'
// XML with the messages of bad rows. The three pulls (about 2 s each on an
// idle machine) are made once, two at a time, and shared by every case.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <future>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/model_input_errors.h"

#include "model/errors.h"
#include "model/fe_pin.h"
#include "model/reader.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";
const std::vector<double> kStrains = {0.28, 0.30, 0.32};
constexpr double kBound = 0.05;  // the bound (of the peak load, and of the fracture elongation)

// The lumped element driven through the pull's elongations d, committing
// every step as a launch does, against the FE pin's bar force at each step,
// while both are intact.
struct Agreement {
    double worst_force = 0;      ///< largest |F_lumped(d) − F_FE(d)|, N
    double worst_at = 0;         ///< the d where it is, m
    double worst_backbone = 0;   ///< largest |F_b(u) − the FE pin's pull at u|, N
    double peak = 0;             ///< the FE pin's largest bar force, N
    double fe_fracture_d = 0, fe_fracture_u = 0;  ///< at the FE pin's first failure, m
    double lumped_fracture_d = -1;                ///< d of the step the element broke at (−1: not before the FE pin), m
};

Agreement compare(const ReleaseElement& el, const PinPullCurve& pull) {
    Agreement a;
    ReleaseElementHistory h;
    const double H = 1e-4;
    for (std::size_t i = 0; i < pull.trace.size(); ++i) {
        const PinPullCurve::Step& s = pull.trace[i];
        const double t = double(i + 1) * H;
        a.peak = std::max(a.peak, s.force);
        const bool fe_failed = i + 1 == pull.trace.size();  // the trace ends at the failure step
        const ReleaseElementState e = el.evaluate(s.d, t, h);
        if (h.failure_time < 0 && !fe_failed) {
            const double miss = std::abs(e.force - s.force);
            if (miss > a.worst_force) a.worst_force = miss, a.worst_at = s.d;
            a.worst_backbone = std::max(a.worst_backbone, std::abs(el.backboneForce(s.u) - s.resistance));
        }
        h = el.commit(h, e, t);
        if (h.failure_time == t) a.lumped_fracture_d = s.d;
    }
    a.fe_fracture_d = pull.trace.back().d;
    a.fe_fracture_u = pull.fracture_elongation;
    return a;
}

class PinCalibration : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        spec_ = new ModelSpec(loadModel(kModel));
        // Pulled two at a time through the cache, which
        // calibratedReleaseElement then finds filled.
        std::vector<std::future<const PinPullCurve*>> jobs;
        for (double e : kStrains) {
            jobs.push_back(std::async(std::launch::async, [e] { return &cachedPullCurve(pinAt(e)); }));
            if (jobs.size() == 2) {
                pulls_.push_back(jobs[0].get());
                pulls_.push_back(jobs[1].get());
                jobs.clear();
            }
        }
        for (auto& j : jobs) pulls_.push_back(j.get());
    }
    static void TearDownTestSuite() {
        delete spec_;
        pulls_.clear();
    }
    static fe::FePinParams pinAt(double eps_m) {
        ModelSpec s = loadModel(kModel);
        s.holdback.element.fracture_strain = eps_m;
        return fePinParams(s);
    }
    static const PinPullCurve& pull(double eps_m) {
        for (std::size_t i = 0; i < kStrains.size(); ++i)
            if (kStrains[i] == eps_m) return *pulls_[i];
        throw std::logic_error("no pull at that eps_m");
    }
    static std::vector<PinPull> all() {
        std::vector<PinPull> v;
        for (double e : kStrains) v.push_back({e, pull(e)});
        return v;
    }
    static ModelSpec* spec_;
    static std::vector<const PinPullCurve*> pulls_;
};
ModelSpec* PinCalibration::spec_ = nullptr;
std::vector<const PinPullCurve*> PinCalibration::pulls_;

TEST_F(PinCalibration, PullRowsFollowThePullFromTheOriginToTheFirstFailure) {
    for (double e : kStrains) {
        const PinPullCurve& c = pull(e);
        ASSERT_GE(c.elongation.size(), 20u) << e;
        EXPECT_LE(c.elongation.size(), 60u) << e;
        EXPECT_EQ(c.elongation.front(), 0.0);
        EXPECT_EQ(c.force.front(), 0.0);
        EXPECT_EQ(c.elongation.back(), c.fracture_elongation);
        EXPECT_EQ(c.force.back(), c.fracture_force);
        for (std::size_t i = 1; i < c.elongation.size(); ++i) EXPECT_GT(c.elongation[i], c.elongation[i - 1]) << e;
        // Dense where it bends: a quarter of the rows or more between the
        // yield knee (the second row: the elastic part is one straight
        // piece) and three times its elongation, a small part of the curve.
        const double knee = c.elongation[1];
        const auto near_knee = std::count_if(c.elongation.begin(), c.elongation.end(),
                                             [&](double u) { return u >= knee && u <= 3 * knee; });
        EXPECT_GE(4 * near_knee, static_cast<long>(c.elongation.size())) << e;
        EXPECT_LT(3 * knee, 0.2 * c.fracture_elongation) << e;
        // The rows stay within 0.5 % of the peak of every step of the pull
        // (the grip's ringing included; they are 0.1 % from its moving average).
        EXPECT_LT(c.row_error, 5e-3 * c.peak_force) << e;
        std::printf("[ figures  ] eps_m %.2f: %zu rows, peak %.2f kN, first failure at u = %.4f mm under %.2f kN "
                    "(d = %.4f mm), rows within %.3f kN of every step\n",
                    e, c.elongation.size(), c.peak_force / 1e3, 1e3 * c.fracture_elongation, c.fracture_force / 1e3,
                    1e3 * c.trace.back().d, c.row_error / 1e3);
    }
    // A tougher pin stretches further.
    EXPECT_LT(pull(0.28).fracture_elongation, pull(0.30).fracture_elongation);
    EXPECT_LT(pull(0.30).fracture_elongation, pull(0.32).fracture_elongation);
}

// One backbone (the pull at the model's 0.30, on through the 0.32 pull's
// fracture point) and the three fracture rows: what `catapult calibrate`
// writes, used at each ε_m as a study of the reduced model would.
TEST_F(PinCalibration, LumpedElementFollowsTheFePinWithinFivePercentAtEachFractureStrain) {
    const ReleaseElementParams rows = withPinRows(spec_->holdback.element, all());
    for (double e : kStrains) {
        ReleaseElementParams p = rows;
        p.fracture_strain = e;
        const ReleaseElement el(p);
        const Agreement a = compare(el, pull(e));
        const double df = el.fractureElongation();
        std::printf("[ figures  ] eps_m %.2f: worst force error %.2f kN = %.2f %% of the %.2f kN peak (at d = %.3f mm), "
                    "backbone %.2f %%; fracture u %.4f mm lumped vs %.4f mm FE (%+.2f %%), d %.4f vs %.4f mm (%+.2f %%), "
                    "driven through the pull the lumped element broke at %s\n",
                    e, a.worst_force / 1e3, 100 * a.worst_force / a.peak, a.peak / 1e3, 1e3 * a.worst_at,
                    100 * a.worst_backbone / a.peak, 1e3 * el.fracturePinElongation(), 1e3 * a.fe_fracture_u,
                    100 * (el.fracturePinElongation() / a.fe_fracture_u - 1), 1e3 * df, 1e3 * a.fe_fracture_d,
                    100 * (df / a.fe_fracture_d - 1),
                    a.lumped_fracture_d < 0 ? "the step after the FE pin's failure (or later)"
                                            : ("d = " + std::to_string(1e3 * a.lumped_fracture_d) + " mm").c_str());
        EXPECT_LT(a.worst_force, kBound * a.peak) << "eps_m " << e;
        EXPECT_LT(a.worst_backbone, kBound * a.peak) << "eps_m " << e;
        EXPECT_NEAR(el.fracturePinElongation(), a.fe_fracture_u, kBound * a.fe_fracture_u) << "eps_m " << e;
        EXPECT_NEAR(df, a.fe_fracture_d, kBound * a.fe_fracture_d) << "eps_m " << e;
        // Driven through the pull it breaks within a few steps of the FE pin
        // (2 µm of d a step), or at the step after the pull ended.
        if (a.lumped_fracture_d >= 0) {
            EXPECT_NEAR(a.lumped_fracture_d, a.fe_fracture_d, kBound * a.fe_fracture_d) << "eps_m " << e;
        }
    }
}

// Between rows: the fracture elongation at 0.30 interpolated from the 0.28
// and 0.32 pulls' against the 0.30 pull's.
TEST_F(PinCalibration, FractureElongationBetweenRowsIsInterpolatedWithinFivePercent) {
    ReleaseElementParams p = withPinRows(spec_->holdback.element, {{0.28, pull(0.28)}, {0.32, pull(0.32)}});
    p.fracture_strain = 0.30;
    const ReleaseElement el(p);
    const double fe = pull(0.30).fracture_elongation;
    std::printf("[ figures  ] u_f(0.30) from the 0.28 and 0.32 rows %.4f mm, the 0.30 pull's %.4f mm (%+.3f %%)\n",
                1e3 * el.fracturePinElongation(), 1e3 * fe, 100 * (el.fracturePinElongation() / fe - 1));
    EXPECT_NEAR(el.fracturePinElongation(), fe, kBound * fe);
}

TEST_F(PinCalibration, DefaultModelRowsAreFreshAndDescribeTheFePinWithinFivePercent) {
    const ModelSpec& m = *spec_;
    const ReleaseElementParams& r = m.holdback.element;
    ASSERT_FALSE(r.pull_elongation.empty()) << "no <pull_point> rows: run catapult calibrate --pin-only " << kModel;
    ASSERT_FALSE(r.fracture_strain_row.empty());
    EXPECT_EQ(m.holdback.pin_calibration, pinCalibrationHash(fePinParams(m)))
        << "the rows were written for another FE pin: run catapult calibrate --pin-only " << kModel;
    ASSERT_DOUBLE_EQ(r.fracture_strain, 0.30);
    const ReleaseElement el(r);
    ASSERT_TRUE(el.calibrated());
    const Agreement a = compare(el, pull(0.30));
    std::printf("[ figures  ] the model file's rows: worst force error %.2f kN = %.2f %% of the peak, fracture u "
                "%.4f mm vs the FE pin's %.4f mm (%+.2f %%)\n",
                a.worst_force / 1e3, 100 * a.worst_force / a.peak, 1e3 * el.fracturePinElongation(),
                1e3 * a.fe_fracture_u, 100 * (el.fracturePinElongation() / a.fe_fracture_u - 1));
    EXPECT_LT(a.worst_force, kBound * a.peak);
    EXPECT_LT(a.worst_backbone, kBound * a.peak);
    EXPECT_NEAR(el.fracturePinElongation(), a.fe_fracture_u, kBound * a.fe_fracture_u);
    // Fresh and covering ε_m: a run uses them as they are.
    std::string note = "untouched";
    const ReleaseElementParams used = calibratedReleaseElement(m, &note);
    EXPECT_EQ(note, "");
    EXPECT_EQ(used.pull_elongation, r.pull_elongation);
    EXPECT_EQ(used.fracture_elongation_row, r.fracture_elongation_row);
}

TEST_F(PinCalibration, StaleAbsentOrOutOfRangeRowsAreRecalibratedInProcess) {
    auto check = [&](ModelSpec m, const std::string& why, double eps_m) {
        m.holdback.element.fracture_strain = eps_m;
        std::string note;
        const ReleaseElementParams p = calibratedReleaseElement(m, &note);
        EXPECT_NE(note.find("release element: calibrated from the FE pin for this run"), std::string::npos) << note;
        EXPECT_NE(note.find(why), std::string::npos) << note;
        EXPECT_NE(note.find("catapult calibrate"), std::string::npos) << note;
        EXPECT_EQ(p.pull_elongation, pull(eps_m).elongation) << why;  // the pull at the model's eps_m (cached)
        ASSERT_EQ(p.fracture_strain_row.size(), 1u) << why;
        EXPECT_EQ(p.fracture_strain_row[0], eps_m);
        EXPECT_EQ(p.fracture_elongation_row[0], pull(eps_m).fracture_elongation);
        EXPECT_NO_THROW(ReleaseElement{p}) << "one fracture row serves its own eps_m";
    };
    ModelSpec absent = *spec_;
    absent.holdback.element.pull_elongation.clear();
    absent.holdback.element.pull_force.clear();
    absent.holdback.element.fracture_strain_row.clear();
    absent.holdback.element.fracture_elongation_row.clear();
    absent.holdback.pin_calibration.clear();
    check(absent, "rows absent", 0.30);
    ModelSpec stale = *spec_;
    stale.holdback.pin_calibration = "0123456789abcdef";
    check(stale, "rows stale", 0.30);
    ModelSpec narrow = *spec_;
    narrow.holdback.element = withPinRows(narrow.holdback.element, {{0.28, pull(0.28)}, {0.30, pull(0.30)}});
    check(narrow, "outside", 0.32);
}

TEST(PinCalibrationKey, TheHashNamesThePinWithoutItsFractureStrain) {
    const ModelSpec m = loadModel(kModel);
    fe::FePinParams a = fePinParams(m), b = a;
    b.material.fracture_strain = 0.33;
    EXPECT_NE(fePinKey(a), fePinKey(b));
    EXPECT_EQ(fePinCalibrationKey(a), fePinCalibrationKey(b));
    EXPECT_EQ(pinCalibrationHash(a), pinCalibrationHash(b));
    const std::string h = pinCalibrationHash(a);
    EXPECT_EQ(h.size(), 16u);
    EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos) << h;
    b = a;
    b.material.yield *= 1.01;
    EXPECT_NE(pinCalibrationHash(a), pinCalibrationHash(b));
    b = a;
    b.time_step *= 0.5;
    EXPECT_NE(pinCalibrationHash(a), pinCalibrationHash(b));
}

// --- The rows in the model file -------------------------------------------

using namespace test_models;  // defaultText, lineOf, expectInputError


// The default model with its release element rows replaced by `rows`
// (written just before <fe_pin>).
std::string withRows(const std::string& rows) {
    std::string text = std::regex_replace(defaultText(), std::regex("[ \\t]*<(pull_point|fracture_point)[^>]*/>\\r?\\n"), "");
    text = std::regex_replace(text, std::regex(" pin_calibration=\"[^\"]*\""), "");
    const std::size_t at = text.find("<fe_pin ");
    EXPECT_NE(at, std::string::npos);
    text.insert(at, rows);
    return text;
}


const std::string kGoodRows =
    "<pull_point elongation=\"0 mm\" force=\"0 kN\"/>\n"
    "<pull_point elongation=\"0.5 mm\" force=\"100 kN\"/>\n"
    "<pull_point elongation=\"2.5 mm\" force=\"140 kN\"/>\n"
    "<fracture_point fracture_strain=\"0.2\" elongation=\"1 mm\"/>\n"
    "<fracture_point fracture_strain=\"0.4\" elongation=\"2 mm\"/>\n";

std::string rowsWith(const std::string& from, const std::string& to) {
    std::string rows = kGoodRows;
    const std::size_t at = rows.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    rows.replace(at, from.size(), to);
    return rows;
}

TEST(PinCalibrationRows, AreReadIntoTheReleaseElementInSi) {
    const ModelSpec m = readModel(ModelDocument::parse(withRows(kGoodRows), "good.xml"));
    const ReleaseElementParams& r = m.holdback.element;
    ASSERT_EQ(r.pull_elongation.size(), 3u);
    EXPECT_DOUBLE_EQ(r.pull_elongation[1], 0.5e-3);
    EXPECT_DOUBLE_EQ(r.pull_force[2], 140e3);
    ASSERT_EQ(r.fracture_strain_row.size(), 2u);
    EXPECT_DOUBLE_EQ(r.fracture_strain_row[1], 0.4);
    EXPECT_DOUBLE_EQ(r.fracture_elongation_row[0], 1e-3);
    EXPECT_TRUE(ReleaseElement(r).calibrated());
}

TEST(PinCalibrationRows, BadRowsAreRejectedWithLineAndReason) {
    std::string t = withRows(rowsWith("elongation=\"0 mm\" force=\"0 kN\"", "elongation=\"0.1 mm\" force=\"0 kN\""));
    expectInputError(t, lineOf(t, "elongation=\"0.1 mm\""), {"<pull_point> attribute 'elongation': 0.1 mm is not 0", "unloaded pin"});
    t = withRows(rowsWith("elongation=\"0 mm\" force=\"0 kN\"", "elongation=\"0 mm\" force=\"3 kN\""));
    expectInputError(t, lineOf(t, "force=\"3 kN\""), {"attribute 'force': 3 kN is not 0"});
    t = withRows(rowsWith("elongation=\"2.5 mm\"", "elongation=\"0.5 mm\""));
    expectInputError(t, lineOf(t, "elongation=\"0.5 mm\" force=\"140 kN\""),
                     {"<release_element><pull_point> attribute 'elongation': 0.5 mm is not greater than the previous row's 0.5 mm",
                      "elongation must increase strictly"});
    t = withRows(rowsWith("force=\"140 kN\"", "force=\"-1 kN\""));
    expectInputError(t, lineOf(t, "force=\"-1 kN\""), {"attribute 'force': -1 kN is not >= 0"});
    t = withRows(rowsWith("elongation=\"2.5 mm\" force=\"140 kN\"", "elongation=\"0.9 mm\" force=\"50 kN\""));
    expectInputError(t, lineOf(t, "force=\"50 kN\""), {"faster than the holdback's bar_stiffness", "snap through"});
    t = withRows("<pull_point elongation=\"0 mm\" force=\"0 kN\"/>\n<fracture_point fracture_strain=\"0.3\" elongation=\"1 mm\"/>\n");
    expectInputError(t, lineOf(t, "<pull_point elongation"), {"is the only row", "at least 2 <pull_point"});
    t = withRows(rowsWith("fracture_strain=\"0.4\"", "fracture_strain=\"0.2\""));
    expectInputError(t, lineOf(t, "fracture_strain=\"0.2\" elongation=\"2 mm\""),
                     {"attribute 'fracture_strain': 0.2 is not greater than the previous row's 0.2"});
    t = withRows(rowsWith("elongation=\"2 mm\"", "elongation=\"1 mm\""));
    expectInputError(t, lineOf(t, "fracture_strain=\"0.4\""), {"attribute 'elongation': 1 mm is not greater than the previous row's 1 mm"});
    std::string only_pull = kGoodRows.substr(0, kGoodRows.find("<fracture_point"));
    t = withRows(only_pull);
    expectInputError(t, lineOf(t, "elongation=\"2.5 mm\""), {"no <fracture_point", "needs both"});
    t = withRows(kGoodRows.substr(kGoodRows.find("<fracture_point")));
    expectInputError(t, lineOf(t, "fracture_strain=\"0.4\""), {"no <pull_point", "needs both"});
    t = std::regex_replace(withRows(kGoodRows), std::regex("removal_time=\"1 ms\""), "removal_time=\"1 ms\" pin_calibration=\"xyz\"");
    expectInputError(t, lineOf(t, "pin_calibration=\"xyz\""), {"attribute 'pin_calibration': 'xyz' is not 16 lower-case hex digits"});
}

}  // namespace
}  // namespace catapult
