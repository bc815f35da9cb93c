// Integration: the default launch at reduced fidelity, from holdback
// tensioning to fly-away, asserting physics: phases, loads and balances.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "study/launch.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

class DefaultLaunch : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        spec_ = new ModelSpec(loadModel(kModel, {"simulation@fidelity=reduced"}));
        result_ = new LaunchResult(runLaunch(*spec_));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete spec_;
    }
    static double key(const std::string& k) {
        const auto it = result_->summary.find(k);
        if (it == result_->summary.end() || !it->second) {
            ADD_FAILURE() << "summary key " << k << " missing or null";
            return std::nan("");
        }
        return *it->second;
    }
    // The column at time t, linear between output rows.
    static double at(const std::string& column, double t) {
        const auto ts = result_->series.column("t_s");
        const auto c = result_->series.column(column);
        for (std::size_t i = 1; i < ts.size(); ++i)
            if (ts[i] >= t) return c[i - 1] + (c[i] - c[i - 1]) * (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
        return c.back();
    }
    static ModelSpec* spec_;
    static LaunchResult* result_;
};
ModelSpec* DefaultLaunch::spec_ = nullptr;
LaunchResult* DefaultLaunch::result_ = nullptr;

TEST_F(DefaultLaunch, ReleaseLoadIsTheElementsOwnPeakLoad) {
    const ReleaseElement el(spec_->holdback.element);
    // The default model's element is calibrated from the FE pin (its pull
    // rows): the holdback's largest load is the pin's peak on its backbone
    // (which comes before the fracture, once the neck softens); with the
    // bilinear law it would be σ(ε_m)·A of the neck, its fracture load.
    ASSERT_TRUE(el.calibrated()) << "the default model carries <pull_point> rows (catapult calibrate)";
    const double peak = el.peakForce();
    EXPECT_GT(peak, el.fractureForce());
    EXPECT_NEAR(key("release_load_N"), peak, 0.05 * peak);  // 5 %: issue bound
    // The load is taken at every step and the backbone's peak is a row the
    // steps pass within a small fraction of a step's load change.
    EXPECT_NEAR(key("release_load_N"), peak, 1e-3 * peak);
    EXPECT_GT(key("release_time_s"), 0.0);
}

TEST_F(DefaultLaunch, EndSpeedNearTheLaunchSetting) {
    EXPECT_NEAR(key("end_speed_mps"), 75.0, 0.05 * 75.0);  // 5 %: issue bound
}

TEST_F(DefaultLaunch, StrokeEndsInsideThePowerStroke) {
    const double t_end = key("stroke_end_time_s");
    // The stroke-end witness stops the integrator where the shuttle is at 91 m;
    // 1 cm: 1 ms interpolation between rows (a·dt²/8 ≈ 4 µm) and event
    // localisation, at 74 m/s far below 1 cm.
    EXPECT_NEAR(at("shuttle_x_m", t_end), spec_->catapult.power_stroke, 0.01);
    // The CG moves with the shuttle except for the launch bar's swing as the
    // nose strut strokes (a 0.9 m bar: well under 0.5 m).
    EXPECT_NEAR(at("x_m", t_end), spec_->catapult.power_stroke, 0.5);
    EXPECT_LT(key("stroke_length_m"), spec_->catapult.track_length);
}

TEST_F(DefaultLaunch, NoseStrutNeverBottoms) {
    EXPECT_LT(key("max_nlg_stroke_m"), spec_->gear("nose").oleo.stroke);
    EXPECT_LT(key("max_mlg_stroke_m"), spec_->gear("main_left").oleo.stroke);
}

TEST_F(DefaultLaunch, CentreOfGravityClimbsAtTheEnd) {
    EXPECT_GT(result_->series.rows.back()[result_->series.index("vz_mps")], 0.0);
}

TEST_F(DefaultLaunch, EnergyBooksBalance) {
    EXPECT_LT(key("energy_residual"), 0.01);  // 1 %: issue bound
}

TEST_F(DefaultLaunch, EventsInPhysicalOrder) {
    const double rel = key("release_time_s"), se = key("stroke_end_time_s");
    const double sep = key("separation_time_s"), lo = key("liftoff_time_s");
    EXPECT_LT(rel, se);
    EXPECT_LE(se, sep);
    EXPECT_LT(sep, lo);
    EXPECT_LT(lo, spec_->simulation.t_end);
}

TEST_F(DefaultLaunch, HoldbackCarriesNothingAfterRelease) {
    // After the removal time (plus one output interval for the sampling) nothing is left.
    const double t = key("release_time_s") + spec_->holdback.element.removal_time +
                     spec_->simulation.output_interval;
    EXPECT_EQ(at("holdback_force_N", t), 0.0);
    EXPECT_EQ(at("holdback_force_N", spec_->simulation.t_end), 0.0);
}

TEST_F(DefaultLaunch, LaunchBarCarriesTheCatapultAtMeanAccelerationOfAboutThreeG) {
    const double t = key("stroke_end_time_s");
    const double a_mean = 75.0 * 75.0 / (2 * spec_->catapult.power_stroke) / 9.80665;
    EXPECT_GT(a_mean, 2.5);
    // Mid-stroke acceleration within the 2.5–3.5 g of parameters.md.
    const double a_mid = at("ax_mps2", 0.5 * t) / 9.80665;
    EXPECT_GT(a_mid, 2.5);
    EXPECT_LT(a_mid, 3.5);
    EXPECT_GT(at("launch_bar_force_N", 0.5 * t), 0.0);
}

TEST_F(DefaultLaunch, OutputsCarryEveryContractColumnAndKey) {
    for (const char* c : {"t_s", "x_m", "h_m", "vx_mps", "vz_mps", "ax_mps2", "pitch_deg", "pitch_rate_dps",
                          "nlg_force_N", "mlg_force_N", "nlg_stroke_m", "mlg_stroke_m", "holdback_force_N",
                          "launch_bar_force_N", "catapult_force_N", "airspeed_mps", "alpha_deg"})
        EXPECT_NO_THROW(result_->series.index(c)) << c;
    for (const char* k : {"release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps",
                          "stroke_length_m", "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m",
                          "min_pitch_deg_first_1s", "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end",
                          "energy_residual", "wall_time_s"})
        EXPECT_TRUE(result_->summary.count(k)) << k;
}


// A tail bumper placed 0.15 m above the deck at rest touches when the
// aircraft pitches up on its main wheels: the contact must hold it (a few
// centimetres of penetration at 5 MN/m), the strike is an event, and the
// energy books still close with the bumper's stored and dissipated energy.
TEST(TailStrike, BumperHoldsTheTailAndTheBooksClose) {
    const ModelSpec spec = loadModel(kModel, {"simulation@fidelity=reduced", "aircraft/tail_bumper@z=-1.45 m"});
    const LaunchResult r = runLaunch(spec);
    const auto strike = r.summary.at("tail_strike_time_s");
    ASSERT_TRUE(strike.has_value()) << "no tail strike with the bumper 0.15 m above the deck";
    EXPECT_GT(*strike, *r.summary.at("stroke_end_time_s")) << "rotation starts when the bar lets go";
    EXPECT_GT(*r.summary.at("max_tail_bumper_force_N"), 1e4);
    // 5 cm: the bumper's load over its stiffness with margin (about 100 kN / 5 MN/m = 2 cm).
    EXPECT_GT(*r.summary.at("min_tail_clearance_m"), -0.05);
    EXPECT_LT(*r.summary.at("energy_residual"), 1e-4);  // 1e-4: the default run's books close to 1e-7
    bool listed = false;
    for (const std::string& e : r.events) listed = listed || e.find("tail_strike") != std::string::npos;
    EXPECT_TRUE(listed);
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// The summary's deflection ratios: the largest tyre deflection over the
// section height, taken at every step, so at least the series' own largest
// (whose rows are a subset of the times) and within a step's change of it.
TEST_F(DefaultLaunch, TyreDeflectionRatiosAreTheSeriesLargestOverTheSectionHeight) {
    for (const char* gear : {"nlg", "mlg"}) {
        const auto c = result_->series.column(std::string(gear) + "_tyre_deflection_m");
        const double largest = *std::max_element(c.begin(), c.end());
        const AnalyticTyreParams& t = spec_->gears[gear[0] == 'n' ? 0 : 1].tyre;
        const double ratio = largest / (t.outer_radius - t.rim_radius);
        const double summary = key(std::string("max_") + gear + "_tyre_deflection_ratio");
        // The series' main gear column is the mean of the two mains (equal
        // in this symmetric launch); within 1e-3 of the ratio: the peak
        // between two 1 ms rows.
        EXPECT_GE(summary, ratio - 1e-12) << gear;
        EXPECT_NEAR(summary, ratio, 1e-3) << gear;
        EXPECT_GT(summary, 0.2) << gear << ": the release peak presses the tyres far beyond their static deflection";
        EXPECT_LT(summary, 1.0) << gear;
    }
}

}  // namespace
}  // namespace catapult
