// The multirate stepper: exchanges at the boundaries the exchange itself
// sets, reports at every output time in between, the state through it all
// that of the undisturbed integration.
#include <cmath>
#include <vector>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "study/stepper.h"

namespace catapult {
namespace {

using namespace SimTK;

// A unit mass on a unit spring along x: x = cos t from x = 1 at rest.
struct Oscillator {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Slider body{matter.Ground(), Body::Rigid(MassProperties(1.0, Vec3(0), Inertia(1.0)))};
    Oscillator() {
        Force::MobilityLinearSpring(forces, body, MobilizerQIndex(0), 1.0, 0.0);
        system.realizeTopology();
    }
};

TEST(Stepper, ExchangesWhereTheExchangeSaysAndReportsEveryOutputTime) {
    Oscillator o;
    State s = o.system.getDefaultState();
    o.body.setOneQ(s, 0, 1.0);
    RungeKuttaMersonIntegrator integ(o.system);
    integ.setAccuracy(1e-10);
    integ.initialize(s);
    std::vector<double> exchanges, reports;
    StepperHooks hooks;
    hooks.macro_step = 0.1;  // ignored: the exchange sets the steps
    // 0.1 s steps up to 1 s, then 0.25 s steps.
    hooks.exchange = [&](State& adv) {
        exchanges.push_back(adv.getTime());
        return adv.getTime() < 1.0 - 1e-9 ? 0.1 : 0.25;
    };
    double worst = 0;
    hooks.report = [&](const State& st) {
        reports.push_back(st.getTime());
        worst = std::max(worst, std::abs(o.body.getOneQ(st, 0) - std::cos(st.getTime())));
    };
    runWithDenseOutput(o.system, integ, 2.0, 0.05, hooks);
    const std::vector<double> expected = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9,
                                          1.0, 1.25, 1.5, 1.75};
    ASSERT_EQ(exchanges.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(exchanges[i], expected[i], 1e-12) << i;
    ASSERT_EQ(reports.size(), 40u);
    for (std::size_t i = 0; i < reports.size(); ++i) EXPECT_NEAR(reports[i], 0.05 * (i + 1), 1e-12);
    EXPECT_LT(worst, 1e-6) << "the dense output of the restarted steps follows cos t";
}

TEST(Stepper, AnExchangeThatAsksForNoStepIsAnError) {
    Oscillator o;
    State s = o.system.getDefaultState();
    RungeKuttaMersonIntegrator integ(o.system);
    integ.initialize(s);
    StepperHooks hooks;
    hooks.exchange = [](State&) { return 0.0; };
    EXPECT_THROW(runWithDenseOutput(o.system, integ, 1.0, 0.1, hooks), std::runtime_error);
}

}  // namespace
}  // namespace catapult
