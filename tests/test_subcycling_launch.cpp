// The FE tyres' bead regions subcycled (simulation@fe_subcycling="beads",
// the default) against every element at one step ("off"), on whole
// full-fidelity launches to 3.8 s (slow: four launches of a minute or two):
// the default 35° launch and the seed's steepest, 50°, whose nose tyres are
// pressed to 71 % of their section height. The bounds for a lever
// that changes the numerics: peak NLG and MLG loads within 2 % (where the
// loads are one trajectory; see expectSameLaunch), end speed within 0.2 %,
// release within 0.5 ms; and the subcycled launch closes its energy books as
// the one-step launch does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "study/launch.h"
#include "tests/launch_keys.h"

namespace catapult {
namespace {

const std::string& kModel = test_support::kDefaultModel;
using test_support::key;

LaunchResult launch(const std::string& angle, const std::string& subcycling) {
    const std::vector<std::string> o = {"simulation@t_end=3.8 s", "launch_bar@angle=" + angle,
                                        "simulation@fidelity=full", "simulation@fe_subcycling=" + subcycling};
    return runLaunch(loadModel(kModel, o));
}

// The largest mean of `x` over `window` consecutive rows of the rows with
// t in [t0, t1).
double peakOfMean(const TimeSeries& s, const std::string& column, double t0, double t1, int window) {
    const std::vector<double> t = s.column("t_s"), x = s.column(column);
    std::vector<double> in;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 && t[i] < t1) in.push_back(x[i]);
    double peak = -INFINITY;
    for (std::size_t i = 0; i + window <= in.size(); ++i) {
        double m = 0;
        for (int k = 0; k < window; ++k) m += in[i + k] / window;
        peak = std::max(peak, m);
    }
    return peak;
}

// Over the rows with t in [t0, t1): the mean of x, and the rms of x about
// its centred 50-row mean (the FE tyres' contact chatter).
struct Stroke {
    double mean = 0, chatter = 0;
};
Stroke strokeOf(const TimeSeries& s, const std::string& column, double t0, double t1) {
    const std::vector<double> t = s.column("t_s"), x = s.column(column);
    std::vector<double> in;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 && t[i] < t1) in.push_back(x[i]);
    Stroke r;
    for (double v : in) r.mean += v / in.size();
    const int k = 50;
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i + k <= in.size(); ++i, ++n) {
        double m = 0;
        for (int j = 0; j < k; ++j) m += in[i + j] / k;
        const double d = in[i + k / 2] - m;
        sum += d * d;
    }
    r.chatter = std::sqrt(sum / n);
    return r;
}

// The rows are 1 ms apart (the model's output interval).
void expectSameLaunch(const std::string& angle) {
    const LaunchResult one = launch(angle, "off"), sub = launch(angle, "beads");
    for (const char* k : {"end_speed_mps", "release_time_s", "max_nlg_force_N", "max_mlg_force_N",
                          "max_nlg_force_10ms_N", "max_mlg_force_10ms_N", "max_pitch_rate_dps_after_stroke_end",
                          "liftoff_time_s", "max_nlg_tyre_deflection_ratio", "energy_residual", "nlg_fe_step_s",
                          "nlg_fe_bead_step_s", "mlg_fe_step_s", "mlg_fe_bead_step_s", "nlg_fe_stepping_wall_time_s",
                          "mlg_fe_stepping_wall_time_s", "wall_time_s"})
        std::printf("[ figures  ] %s %-36s one step %12.5g  subcycled %12.5g  (%+.3f %%)\n", angle.c_str(), k,
                    key(one, k), key(sub, k), 100.0 * (key(sub, k) / key(one, k) - 1.0));
    const auto near_ = [&](double a, double b, double tolerance, const std::string& what) {
        std::printf("[ figures  ] %s %-36s one step %12.5g  subcycled %12.5g  (%+.3f %%)\n", angle.c_str(),
                    what.c_str(), a, b, 100.0 * (b / a - 1.0));
        EXPECT_NEAR(b, a, tolerance * std::abs(a)) << angle << " " << what;
    };
    near_(key(one, "end_speed_mps"), key(sub, "end_speed_mps"), 0.002, "end speed");
    EXPECT_NEAR(key(sub, "release_time_s"), key(one, "release_time_s"), 0.5e-3) << angle;
    EXPECT_NEAR(key(sub, "liftoff_time_s"), key(one, "liftoff_time_s"), 2e-3) << angle;
    // The gear loads. Through the release and the first 0.6 s of the stroke
    // the two are the same trajectory, and the peaks there, raw and over
    // 10 ms, agree within the 2 %. Later the FE tyres' contact
    // chatter (single rows some 10 kN off their 50 ms means) decorrelates, as
    // it does between one-step runs at 0.9 and 0.85 of the critical step
    // (rms difference of the main gears' load 12 kN over 2.0-2.7 s; the
    // subcycled run 23 kN): the whole run's raw and 10 ms peaks are peaks of
    // different realisations of the chatter (printed above), and what is
    // compared is the load over 50 ms, the stroke's mean load and the
    // chatter's size (the step change's: 4 %).
    for (const char* gear : {"nlg_force_N", "mlg_force_N"}) {
        const std::string g(gear);
        near_(peakOfMean(one.series, g, 0.0, 1.0, 1), peakOfMean(sub.series, g, 0.0, 1.0, 1), 0.02,
              g + " peak to 1 s");
        near_(peakOfMean(one.series, g, 0.0, 1.0, 10), peakOfMean(sub.series, g, 0.0, 1.0, 10), 0.02,
              g + " 10 ms peak to 1 s");
        near_(peakOfMean(one.series, g, 0.0, 3.8, 50), peakOfMean(sub.series, g, 0.0, 3.8, 50), 0.02,
              g + " 50 ms peak");
        const Stroke a = strokeOf(one.series, g, 0.4, 2.7), b = strokeOf(sub.series, g, 0.4, 2.7);
        near_(a.mean, b.mean, 0.01, g + " stroke mean");
        near_(a.chatter, b.chatter, 0.10, g + " stroke chatter");
    }
    near_(key(one, "max_pitch_rate_dps_after_stroke_end"), key(sub, "max_pitch_rate_dps_after_stroke_end"), 0.02,
          "pitch rate after the stroke end");
    // The books: both as the full launch's bound (test_table2_fidelity.cpp).
    EXPECT_LT(key(one, "energy_residual"), 1e-3) << angle;
    EXPECT_LT(key(sub, "energy_residual"), 1e-3) << angle;
    // And the lever is taken: the main tyres' step over twice the one step's.
    EXPECT_GT(key(sub, "mlg_fe_step_s"), 2.0 * key(one, "mlg_fe_step_s")) << angle;
    EXPECT_EQ(key(one, "mlg_fe_bead_step_s"), key(one, "mlg_fe_step_s")) << angle;
}

TEST(SubcycledBeads, TheDefaultLaunchAt35DegreesIsTheOneStepLaunch) { expectSameLaunch("35 deg"); }

TEST(SubcycledBeads, TheSteepestLaunchAt50DegreesIsTheOneStepLaunch) { expectSameLaunch("50 deg"); }

}  // namespace
}  // namespace catapult
