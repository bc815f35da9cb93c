// The seed's Table 2 at both fidelities (slow: two full-fidelity launches
// to 3.8 s, about 1.5 minutes each). The full launch (FE tyres, FE pin)
// against the reduced one whose analytic tyres follow the FE tyres' static
// curves and whose release element follows the FE pin's pull (the model's
// rows, written by `catapult calibrate`; a run whose rows do not describe its
// FE parts replaces them first), through the stroke (separation near
// 2.75 s), lift-off (3.0 s) and the nose gear's extension, as the seed's runs
// end. The bounds: end speed within 1 %, release within 2 ms, peak
// gear loads and the pitch rate after the stroke end within 10 %.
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

double eventTime(const LaunchResult& r, const std::string& what) {
    for (const std::string& e : r.events)
        if (e.find(what) != std::string::npos) return std::stod(e);
    return -1.0;
}

struct Both {
    LaunchResult reduced, full;
};

Both bothFidelities(const std::string& angle) {
    const std::vector<std::string> o = {"simulation@t_end=3.8 s", "launch_bar@angle=" + angle};
    ModelSpec reduced = loadModel(kModel, o), full = loadModel(kModel, o);
    reduced.simulation.fidelity = Fidelity::Reduced;
    full.simulation.fidelity = Fidelity::Full;
    return {runLaunch(reduced), runLaunch(full)};
}

void expectAgreement(const Both& b, const char* label) {
    const LaunchResult &r = b.reduced, &f = b.full;
    for (const char* k : {"end_speed_mps", "release_time_s", "max_nlg_force_10ms_N", "max_mlg_force_10ms_N",
                          "max_nlg_force_N", "max_mlg_force_N", "max_pitch_rate_dps_after_stroke_end",
                          "liftoff_time_s", "max_nlg_tyre_deflection_ratio"})
        std::printf("[ figures  ] %s %-36s reduced %12.5g  full %12.5g  (%+.2f %%)\n", label, k, key(r, k), key(f, k),
                    100.0 * (key(f, k) / key(r, k) - 1.0));
    auto near = [&](const char* k, double tolerance) {
        EXPECT_NEAR(key(r, k), key(f, k), tolerance * std::abs(key(f, k))) << label << " " << k;
    };
    near("end_speed_mps", 0.01);
    EXPECT_NEAR(key(r, "release_time_s"), key(f, "release_time_s"), 2e-3) << label;
    // The gears' deck loads over 10 ms: the FE tyres' deck contact chatters
    // (single 1 ms rows up to half the load off its 10 ms mean, at the
    // FE tyres' own modes of some hundred hertz), which the analytic tyre
    // has not; the raw peaks are printed above.
    near("max_nlg_force_10ms_N", 0.10);
    near("max_mlg_force_10ms_N", 0.10);
    near("max_pitch_rate_dps_after_stroke_end", 0.10);
    EXPECT_NEAR(key(r, "liftoff_time_s"), key(f, "liftoff_time_s"), 0.1) << label;
    // Measured 4.5e-4 (35 deg) and 4.9e-4 (50 deg) with the bead regions
    // (6.2e-5 without; README, known limits).
    EXPECT_LT(key(f, "energy_residual"), 1e-3) << label << ": the full launch closes its energy books";
}

// The seed's case 1 (35 deg, eps_m 0.30), the default launch. In the air
// each tyre is carried rigidly by its wheel, after its gear's lift-off, and
// none comes back near the deck before 3.8 s.
TEST(Table2BothFidelities, Case1At35DegreesAgrees) {
    const Both b = bothFidelities("35 deg");
    expectAgreement(b, "35 deg");
    const LaunchResult& f = b.full;
    for (const char* gear : {"nose", "main_left", "main_right"}) {
        const double liftoff = eventTime(f, std::string("liftoff ") + gear);
        ASSERT_GT(liftoff, 0.0) << gear;
        const double carried = eventTime(f, std::string(gear) + " tyre 1 carried rigidly");
        EXPECT_GT(carried, liftoff + 0.02 - 1e-9) << gear << ": 20 ms after its tyres left the deck";
        EXPECT_LT(carried, 3.8) << gear;
    }
    EXPECT_GT(eventTime(f, "nose tyre 2 carried rigidly"), 0.0);
    for (const std::string& e : f.events) {
        EXPECT_EQ(e.find("integrated again"), std::string::npos) << e;
        if (e.find("carried rigidly") != std::string::npos) std::printf("[ figures  ] %s\n", e.c_str());
    }
}

// The seed's case 4 (50 deg, its steepest launch bar): the nose gear's load
// after the release (about 680 kN) is the largest of the study; the default
// model's 24x7.7-10 nose tyres carry it short of their rims (measured 71 % of
// the section height) with no element inverting, to the end of the run.
TEST(Table2BothFidelities, Case4At50DegreesRunsThroughAndAgrees) {
    const Both b = bothFidelities("50 deg");
    expectAgreement(b, "50 deg");
    const LaunchResult& f = b.full;
    EXPECT_GT(key(f, "max_nlg_force_10ms_N"), 600e3) << "the steepest case loads the nose gear most";
    // Measured 0.707: pressed well past rated deflection (0.32), as deep as
    // the study goes.
    EXPECT_GT(key(f, "max_nlg_tyre_deflection_ratio"), 0.6);
    // A tyre that bottoms says so, and the summary times it (none here).
    bool told = false;
    for (const std::string& e : f.events) told = told || e.find("bottomed on its rim") != std::string::npos;
    EXPECT_EQ(told, key(f, "nlg_bottomed_time_s") > 0);
}

}  // namespace
}  // namespace catapult
