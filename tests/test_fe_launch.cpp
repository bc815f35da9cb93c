// Integration: the launch with FE tyres (full fidelity). The multirate
// coupling converges with its macro step.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "model/errors.h"
#include "study/launch.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

double peak(const LaunchResult& r, const std::string& column) {
    const auto c = r.series.column(column);
    return *std::max_element(c.begin(), c.end());
}

// Through the holdback's release and the nose gear's load build-up after
// it (0.38 s, the nose tyres then deflected about 80 mm), with H and H/2.
TEST(FeCoupling, HalvingTheMacroStepChangesThePeakNoseLoadByLessThanOnePercent) {
    auto launch = [](const std::string& H) {
        const ModelSpec spec = loadModel(kModel, {"simulation@fidelity=full", "simulation@t_end=0.38",
                                                  "simulation@coupling_step=" + H});
        return runLaunch(spec);
    };
    const LaunchResult a = launch("0.1 ms"), b = launch("0.05 ms");
    ASSERT_TRUE(a.summary.at("release_time_s").has_value()) << "the release is inside the window";
    const double na = peak(a, "nlg_force_N"), nb = peak(b, "nlg_force_N");
    EXPECT_NEAR(na, nb, 0.01 * nb) << "1 %: the issue's bound";
    EXPECT_GT(nb, 2.0 * a.series.rows.front()[a.series.index("nlg_force_N")]) << "the window holds the load build-up";
    // The energy books close to a small fraction of the catapult's work so far.
    EXPECT_LT(*b.summary.at("energy_residual"), 1e-3);
}

// A model whose nose tyre rows are not its FE tyre's (those of a softer
// tyre: the 22x6.6-10's near its hook-up load times 1.3, where the default
// model's 24x7.7-10 carries about twice that; as if the tyre had been edited
// after `catapult calibrate`):
// the full run notices at the hook-up, calibrates from the FE tyre, solves
// the hook-up again and says so; its FE tyres then carry what the hook-up
// solved for, so the aircraft starts at rest.
TEST(FeHookup, RowsThatDoNotDescribeTheFeTyreAreReplacedByACalibrationAndTheRunSaysSo) {
    ModelDocument doc = ModelDocument::load(kModel);
    doc.set("simulation@fidelity", "full");
    doc.set("simulation@t_end", "2 ms");
    // The 22x6.6-10 FE tyre's curve near its hook-up load, times 1.3.
    doc.setRows("gear[nose]/tyre", "load_point",
                {"deflection=\"0 mm\" load=\"0 kN\"", "deflection=\"22.8 mm\" load=\"29.3 kN\"",
                 "deflection=\"39.5 mm\" load=\"63.7 kN\"", "deflection=\"57.8 mm\" load=\"107.6 kN\"",
                 "deflection=\"76.0 mm\" load=\"157.9 kN\""});
    doc.set("gear[nose]/tyre@load_radius", "0.2889 m");
    const LaunchResult r = runLaunch(readModel(doc));
    bool noted = false;
    for (const std::string& e : r.events)
        noted = noted || (e.find("gear nose: the FE tyres carry") != std::string::npos &&
                          e.find("calibrated from the FE tyre") != std::string::npos);
    EXPECT_TRUE(noted) << "the run says that it recalibrated the nose tyre";
    for (const std::string& e : r.events) EXPECT_EQ(e.find("gear main"), std::string::npos) << e;
    // At rest on its FE tyres, by the bound of a hook-up calibrated from
    // them (the CLI's full-fidelity test): the CG's vertical acceleration
    // below 1 % of g. Left on the stale rows the nose tyres would carry
    // 29 kN less than the hook-up assumed (93.2 against 122.4 kN, as the run's
    // note reports): 1.5 m/s² on the 20 t aircraft, 2.9 mm/s of climb speed
    // after 2 ms, which the 2 mm/s bound rejects.
    for (double a : r.series.column("az_mps2")) EXPECT_LT(std::abs(a), 0.098);
    const auto vz = r.series.column("vz_mps");
    for (double v : vz) EXPECT_LT(std::abs(v), 2e-3);
    for (const std::string& e : r.events) std::printf("[ figures  ] %s\n", e.c_str());
}

// Like FE tyres on wheels that move as mirror images (the twin nose wheels,
// the left and right mains of the symmetric aircraft on the centreline) are
// integrated once; the launch is the one of integrating every tyre. When the
// wheels stop moving as images (here a right main strut with a smaller
// orifice: the same hook-up, a different stroke once the catapult pulls),
// the image tyre is integrated on its own from then on, and the run says so.
TEST(FeLaunch, MirrorImageTyresGiveTheLaunchOfIntegratingEveryTyre) {
    auto compare = [](const std::vector<std::string>& overrides, double tolerance) {
        std::vector<std::string> o = {"simulation@fidelity=full", "simulation@t_end=0.1 s"};
        o.insert(o.end(), overrides.begin(), overrides.end());
        const ModelSpec spec = loadModel(kModel, o);
        LaunchOptions every;
        every.mirror_tyres = false;
        const LaunchResult mirrored = runLaunch(spec), all = runLaunch(spec, every);
        for (const char* c : {"nlg_force_N", "mlg_left_force_N", "mlg_right_force_N", "nlg_stroke_m",
                              "mlg_right_stroke_m", "pitch_deg", "vx_mps"}) {
            const auto a = mirrored.series.column(c), b = all.series.column(c);
            EXPECT_EQ(a.size(), b.size()) << c;
            double scale = 0, diff = 0;
            for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
                scale = std::max(scale, std::abs(b[i]));
                diff = std::max(diff, std::abs(a[i] - b[i]));
            }
            std::printf("[ figures  ] %-18s largest difference %.3g of its largest value\n", c, diff / scale);
            EXPECT_LE(diff, tolerance * scale) << c;
        }
        for (const std::string& e : all.events) EXPECT_EQ(e.find("mirror"), std::string::npos) << e;
        return mirrored.events;
    };
    auto has = [](const std::vector<std::string>& events, const std::string& what) {
        for (const std::string& e : events)
            if (e.find(what) != std::string::npos) return true;
        return false;
    };
    // Symmetric: both pairs stay images to the end. The runs differ by
    // round-off, which the adaptive Simbody step (its step sizes follow the
    // error estimate) spreads to about 3e-8 of each quantity: the bound,
    // 1e-6, is far below anything physical.
    const std::vector<std::string> e = compare({}, 1e-6);
    EXPECT_TRUE(has(e, "nose tyre 2 is the mirror image of nose tyre 1"));
    EXPECT_TRUE(has(e, "main_right tyre 1 is the mirror image of main_left tyre 1"));
    EXPECT_FALSE(has(e, "integrated on its own"));
    // Asymmetric: the mains part (and the nose pair once the aircraft rolls).
    const std::vector<std::string> a = compare({"gear[main_right]/oleo@orifice_area=3.0e-4 m^2"}, 1e-6);
    EXPECT_TRUE(has(a, "main_right tyre 1 integrated on its own"));
    for (const std::string& x : a)
        if (x.find("mirror") != std::string::npos) std::printf("[ figures  ] %s\n", x.c_str());
}

// The holdback releases when the FE pin breaks: the release is the first
// element's failure, inside the window the issue gives (0.15–0.5 s), at the
// load the pin held then; a tougher pin (larger ε_m) holds on longer and to
// a larger stretch: the release times grow over ε_m = 0.28, 0.30, 0.32.
TEST(FePinLaunch, TheHoldbackReleasesWhenThePinBreaksLaterForATougherPin) {
    std::vector<double> times;
    for (const char* eps : {"0.28", "0.30", "0.32"}) {
        const ModelSpec spec = loadModel(kModel, {"simulation@fidelity=full", "simulation@t_end=0.37 s",
                                                  std::string("holdback/release_element@fracture_strain=") + eps});
        const LaunchResult r = runLaunch(spec);
        ASSERT_TRUE(r.summary.at("release_time_s").has_value()) << eps;
        const double t = *r.summary.at("release_time_s"), F = *r.summary.at("release_element_fracture_load_N");
        bool failed = false;
        for (const std::string& e : r.events)
            failed = failed || e.find("release element (FE pin): first element failed") != std::string::npos;
        EXPECT_TRUE(failed) << "the release is the pin's failure";
        EXPECT_GT(t, 0.15);
        EXPECT_LT(t, 0.5);
        ASSERT_TRUE(r.summary.at("pin_separation_time_s").has_value()) << "the pin broke through";
        EXPECT_GE(*r.summary.at("pin_separation_time_s"), t);
        // After the pin has let go the holdback carries nothing: the bar's
        // force is ramped out over 100 FE steps (2 µs each from necking on)
        // and the next coupling step (0.1 ms) holds zero, so 1 ms on.
        const auto hb = r.series.column("holdback_force_N"), ts = r.series.column("t_s");
        for (std::size_t i = 0; i < ts.size(); ++i) {
            if (ts[i] > *r.summary.at("pin_separation_time_s") + 1e-3) {
                EXPECT_EQ(hb[i], 0.0) << ts[i];
            }
        }
        std::printf("[ figures  ] eps_m %s: release %.5f s holding %.1f kN (peak %.1f kN), broken through %.5f s, "
                    "added mass %.1f kg then %.1f kg from necking on (%.4f s), pin %.2f s of wall, its energy "
                    "residual %.1e\n",
                    eps, t, F / 1e3, *r.summary.at("release_load_N") / 1e3, *r.summary.at("pin_separation_time_s"),
                    *r.summary.at("pin_added_mass_kg"), *r.summary.at("pin_added_mass_necking_kg"),
                    r.summary.at("pin_necking_time_s").value_or(-1.0), *r.summary.at("pin_wall_time_s"),
                    *r.summary.at("pin_energy_residual"));
        EXPECT_LT(*r.summary.at("pin_energy_residual"), 1e-3);
        times.push_back(t);
    }
    EXPECT_LT(times[0], times[1]);
    EXPECT_LT(times[1], times[2]);
}

// The seed's aircraft class's own nose tyres, twin 22x6.6-10 at 2.4 MPa (the
// F/A-18's; the default model's before it fitted 24x7.7-10 tyres for the
// seed's steep cases), with the default model's rim flanges and bead
// regions, on the same airframe: the strut longer and the launch bar's
// pivot higher by the 25.8 mm the wheel's radius is smaller.
std::vector<std::string> seedClassNoseTyres(const std::string& angle, const std::string& t_end) {
    return {"simulation@fidelity=full", "simulation@t_end=" + t_end, "launch_bar@angle=" + angle,
            "gear[nose]/tyre@outer_radius=0.279 m", "gear[nose]/tyre@section_width=0.168 m",
            "gear[nose]/tyre@pressure=2.4 MPa", "gear[nose]/tyre@mass=15 kg",
            "gear[nose]/tyre@spin_inertia=0.55 kg*m^2", "gear[nose]@length=1.293 m", "launch_bar@pivot_z=0.75 m"};
}

// At the seed's steepest bar (50 deg) the nose gear's load after the
// release (about 680 kN) presses those tyres onto their rims: through the
// release and the load peak (0.6 s) no element inverts, the tyres bottom
// (the inside of the tread bears on the rim's flanges) and the run says
// when, and the books close.
TEST(FeLaunch, SmallerNoseTyresBottomOnTheirRimsAtASteepBarAndTheRunSaysWhen) {
    const LaunchResult r = runLaunch(loadModel(kModel, seedClassNoseTyres("50 deg", "0.6 s")));
    const auto& S = r.summary;
    std::printf("[ figures  ] 22x6.6-10 at 50 deg: peak nose gear %.1f kN, nose tyres to %.0f %% of their section, "
                "bottomed %.4f s; release %.4f s; energy residual %.2g\n",
                *S.at("max_nlg_force_N") / 1e3, 100 * *S.at("max_nlg_tyre_deflection_ratio"),
                *S.at("nlg_bottomed_time_s"), *S.at("release_time_s"), *S.at("energy_residual"));
    ASSERT_TRUE(S.at("release_time_s"));
    EXPECT_GT(*S.at("max_nlg_force_N"), 600e3) << "the seed's 50 deg case: about 680 kN on the reduced model";
    EXPECT_GT(*S.at("max_nlg_tyre_deflection_ratio"), 0.75) << "pressed past three quarters of the section";
    EXPECT_GT(*S.at("nlg_bottomed_time_s"), 0.0);
    // Measured 4.4e-5 (2.3e-5 with beta 2 us): the rim contact's springs,
    // damping and rim work are in the books.
    EXPECT_LT(*S.at("energy_residual"), 1e-4);
    std::string told;
    for (const std::string& e : r.events)
        if (e.find("nose tyre 1 bottomed on its rim") != std::string::npos) told = e;
    ASSERT_FALSE(told.empty());
    std::printf("[ figures  ] %s\n", told.c_str());
}

// Beyond that the tread is squeezed between the flanges and the deck until a
// rubber element inverts: the physics is beyond the model, and the run stops
// naming the tyre, the element, the time, its load and how far it was
// pressed.
TEST(FeLaunch, SmallerNoseTyresAreCrushedAtASteepBarAndTheRunSaysHowFar) {
    try {
        runLaunch(loadModel(kModel, seedClassNoseTyres("50 deg", "0.8 s")));
        ADD_FAILURE() << "the 50 deg launch on 22x6.6-10 nose tyres ran through";
    } catch (const RunError& e) {
        const std::string m = e.what();
        std::printf("[ figures  ] %s\n", m.c_str());
        for (const char* part : {"gear nose tyre", "rubber element", "inverted", " at t = 0.", "kN on the deck",
                                 "% of its section height", "crushed towards its rim"})
            EXPECT_NE(m.find(part), std::string::npos) << part << " in: " << m;
    }
}

}  // namespace
}  // namespace catapult
