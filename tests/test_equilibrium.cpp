// Integration: the tensioned hook-up at t = 0 is a static equilibrium with
// every constraint satisfied, for launch bar angles across 30–55°.
#include <cmath>

#include <gtest/gtest.h>

#include "model/builder.h"
#include "model/reader.h"

namespace catapult {
namespace {

using namespace SimTK;

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

struct Balance {
    double gear_loads = 0, weight = 0, bar_down = 0, holdback_down = 0, thrust_down = 0, angle = 0;
    double max_udot = 0, position_error = 0, holdback_force = 0, holdback_aft = 0, pull_forward = 0;
};

Balance hookupBalance(const std::vector<std::string>& overrides) {
    const ModelSpec spec = loadModel(kModel, overrides);
    Hookup h = solveHookup(spec);
    const LaunchModel& m = *h.model;
    m.system.realize(h.state, Stage::Acceleration);
    Balance b;
    for (const GearForce* g : m.gears) b.gear_loads += g->report(h.state).normal;
    b.weight = spec.aircraft.mass * spec.deck.gravity;
    b.angle = m.launchBarAngle(h.state);
    // The whole engagement force, not only its axial part: the 40 kg bar is
    // carried partly by the shuttle.
    const Vec3 on_bar_G = m.engagementForce(h.state);
    b.bar_down = -on_bar_G[2];
    const HoldbackReport hb = m.holdback->report(h.state);
    b.holdback_down = -hb.force_on_fitting_G[2];
    b.holdback_force = hb.element.force;
    b.holdback_aft = -hb.force_on_fitting_G[0];
    // What pulls forward: the take-tension through the frictionless shuttle
    // and the thrust's horizontal part.
    b.pull_forward = spec.catapult.profile.take_tension + m.airframe->report(h.state).thrust_force_G[0];
    // The aircraft sits nose down, so the thrust line points slightly down too.
    b.thrust_down = -m.airframe->report(h.state).thrust_force_G[2];
    b.max_udot = h.state.getUDot().normInf();
    b.position_error = h.state.getQErr().normInf();
    return b;
}

TEST(Hookup, GearLoadsCarryWeightPlusLaunchBarHoldbackAndThrustPull) {
    const Balance b = hookupBalance({});
    const double expected = b.weight + b.bar_down + b.holdback_down + b.thrust_down;
    // 0.1 %: the acceptance bound for the static solve.
    EXPECT_NEAR(b.gear_loads, expected, 1e-3 * expected);
    EXPECT_GT(b.bar_down, 0.0) << "take-tension pulls the nose down through the bar";
    EXPECT_GT(b.holdback_down, 0.0) << "the holdback falls aft to the deck";
    // At rest: Newton's method leaves accelerations of about 1e-9 of g on
    // every mobility (wheels, bar and shuttle included, which it does not
    // iterate on directly).
    EXPECT_LT(b.max_udot, 1e-6);
    EXPECT_LT(b.position_error, 1e-8);
}

TEST(Hookup, HoldingLoadStaysBelowTheReleaseElementYield) {
    const ModelSpec spec = loadModel(kModel);
    const Balance b = hookupBalance({});
    const auto& e = spec.holdback.element;
    // Thrust (71.2 kN) and take-tension (40 kN) pull about 110 kN (parameters.md);
    // the holdback holds all of it (0.1 %: the static solve's bound).
    EXPECT_NEAR(b.holdback_aft, b.pull_forward, 1e-3 * b.pull_forward);
    EXPECT_GT(b.holdback_force, b.holdback_aft) << "the holdback falls aft, so its tension exceeds its pull";
    EXPECT_LT(b.holdback_force, e.yield * e.neck_area);
}

class HookupAngle : public ::testing::TestWithParam<double> {};

TEST_P(HookupAngle, AssemblesAtTheSpecifiedLaunchBarAngle) {
    const double deg = GetParam();
    const Balance b = hookupBalance({"launch_bar@angle=" + std::to_string(deg) + " deg"});
    EXPECT_NEAR(b.angle * 180 / Pi, deg, 1e-3);  // the hook-up iterates to 1e-5 rad
    const double expected = b.weight + b.bar_down + b.holdback_down + b.thrust_down;
    EXPECT_NEAR(b.gear_loads, expected, 1e-3 * expected);
}

// Up to 52 deg: on the calibrated tyres' inflated radii (load_radius, the
// FE tyres') the bar meets the deck between 53 and 54 deg as the hook-up
// settles, short of the schema's 55 (Cli.UnassemblableLaunchBarAngleIsAnInputError).
INSTANTIATE_TEST_SUITE_P(AcrossTheRange, HookupAngle, ::testing::Values(30.0, 42.5, 52.0));

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// The seam for finite-element tyres: a gear that applies held tyre loads
// instead of its analytic tyres. Held loads equal to the analytic tyres'
// forces at the hook-up must leave the aircraft just as static.
TEST(FeTyreSeam, HeldLoadsEqualToTheAnalyticTyresKeepTheHookupStatic) {
    const ModelSpec spec = loadModel(kModel);
    Hookup h = solveHookup(spec);
    const LaunchModel& a = *h.model;
    a.system.realize(h.state, Stage::Acceleration);

    BuildOptions opt = a.options;
    opt.fe_tyres = true;
    opt.fe_free_mass.assign(spec.gears.size(), 0.0);  // the wheel bodies as in the reduced model
    opt.fe_free_spin_inertia.assign(spec.gears.size(), 0.0);
    LaunchModel b(spec, opt);
    State s = transferState(b, a, h.state);
    double deck_load = 0;
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        const GearReport r = a.gears[g]->report(h.state);
        for (int i = 0; i < r.wheels; ++i) {
            const TyreContact& c = r.tyres[i];
            HeldTyreLoad held;
            held.force = Vec3(c.fx, c.fy, c.normal);  // the flat deck: the normal is vertical
            const Vec3 axle = a.wheels[g][i].getBodyRotation(h.state) * Vec3(0, 0, 1);
            held.moment = c.spin_torque * axle;
            held.deck_load = c.normal;
            b.gears[g]->setHeldLoad(s, i, held);
            deck_load += c.normal;
        }
    }
    b.system.realize(s, Stage::Acceleration);
    EXPECT_LT(s.getUDot().normInf(), 1e-6) << "the held loads act as the tyres did";
    double reported = 0;
    for (const GearForce* g : b.gears) reported += g->report(s).normal;
    EXPECT_NEAR(reported, deck_load, 1e-9 * deck_load);
}

}  // namespace
}  // namespace catapult
