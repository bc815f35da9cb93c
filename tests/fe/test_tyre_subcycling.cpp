// Verification: multiple time stepping of the FE tyre (FeTyreParams::
// subcycle_bead). The default model's nose tyre, with its stiff bead regions,
// inflated and pressed to a quarter of its section height, then rolled along
// the deck at 5 m/s, integrated at one step for every element and with the
// bead regions sub-cycled inside the longer step of the rest: the loads and
// the energy books agree, the parts' steps are what their own estimates
// allow, and without the rubber's damping (which damps the splitting's
// ringing) the subcycled tyre takes the one step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/fe_tyres.h"
#include "model/reader.h"

namespace catapult {
namespace {

using fe::FeTyre;
using fe::RigidMotion;
using fe::Wrench;

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

constexpr double kSpeed = 5.0;     // m/s along the deck
constexpr double kH = 1e-4;        // the coupling's macro step, s
constexpr double kPressed = 0.25;  // of the section height

// The default nose tyre (damping β as given), inflated and pressed.
struct Pressed {
    FeTyre tyre;
    RigidMotion at;  // the wheel's pose, pressed
};

Pressed pressedNoseTyre(bool subcycled, double beta) {
    const ModelSpec spec = loadModel(kModel, {});
    fe::FeTyreParams p = feTyreParams(spec, 0);
    p.subcycle_bead = subcycled;
    if (beta >= 0) p.rubber_damping = beta;
    RigidMotion above;
    above.R = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // axle along y
    above.p = Eigen::Vector3d(0, 0, 2 * p.geometry.outer_radius);
    FeTyre t(p, above);
    t.inflate();
    const double r = t.inflatedRadius();
    const double section = p.geometry.outer_radius - p.geometry.rim_radius;
    RigidMotion at = above;
    at.p.z() = r + 5e-3;
    t.moveRigidly(at);
    t.pressTo(r - kPressed * section);
    t.updateStableStep();
    at.p.z() = r - kPressed * section;
    t.setTime(0.0);
    return {t, at};
}

// Rolled at kSpeed with the rim spinning so that the axle's height over the
// deck is the rolling radius (no slip on average), for `duration`.
struct Rolled {
    double mean_fz = 0;         // the wrench's vertical force over the run, N
    double mean_deck_load = 0;  // N
    double dissipated = 0;      // J over the run
    double residual = 0;        // the tyre's energy books, J: E + dissipated − rim work, change over the run
    double energy = 0;          // the tyre's E at the start, J
    double wall = 0;            // s
    std::vector<Eigen::Vector3d> x;  // final positions
};

Rolled roll(FeTyre t, RigidMotion m0, double duration) {
    const double w = kSpeed / m0.p.z();
    m0.v = Eigen::Vector3d(kSpeed, 0, 0);
    m0.w = Eigen::Vector3d(0, w, 0);
    const fe::FeTyreEnergies e0 = t.energies();
    const auto start = std::chrono::steady_clock::now();
    const int n = static_cast<int>(std::lround(duration / kH));
    Rolled r;
    for (int k = 0; k < n; ++k) {
        RigidMotion m1 = m0;
        m1.p += kH * m0.v;
        m1.R = Eigen::AngleAxisd(w * kH, Eigen::Vector3d::UnitY()).toRotationMatrix() * m0.R;
        const Wrench W = t.advance(kH, m0, m1);
        m0 = m1;
        r.mean_fz += W.force.z() / n;
        r.mean_deck_load += t.status().deck_load / n;
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const fe::FeTyreEnergies e1 = t.energies();
    r.dissipated = e1.dissipated - e0.dissipated;
    r.residual = (e1.total() + e1.dissipated - e1.rim_work) - (e0.total() + e0.dissipated - e0.rim_work);
    r.energy = e0.total();
    r.x = t.positions();
    return r;
}

class SubcycledTyre : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        one_ = new Pressed(pressedNoseTyre(false, -1));
        sub_ = new Pressed(pressedNoseTyre(true, -1));
    }
    static void TearDownTestSuite() {
        delete one_;
        delete sub_;
    }
    static Pressed *one_, *sub_;
};
Pressed* SubcycledTyre::one_ = nullptr;
Pressed* SubcycledTyre::sub_ = nullptr;

TEST_F(SubcycledTyre, InflatedAndPressedItIsTheSameTyre) {
    // Inflation and pressing are relaxations to rest, subcycled or not: the
    // same static state to the relaxation's tolerance.
    const FeTyre &a = one_->tyre, &b = sub_->tyre;
    ASSERT_EQ(a.positions().size(), b.positions().size());
    double dx = 0;
    for (std::size_t i = 0; i < a.positions().size(); ++i) dx = std::max(dx, (a.positions()[i] - b.positions()[i]).norm());
    std::printf("[ figures  ] pressed: deck load %.1f and %.1f N, pressure %.1f and %.1f Pa, nodes %.3g mm apart\n",
                a.status().deck_load, b.status().deck_load, a.status().pressure, b.status().pressure, 1e3 * dx);
    EXPECT_NEAR(b.status().deck_load, a.status().deck_load, 2e-3 * a.status().deck_load);
    EXPECT_NEAR(b.status().pressure, a.status().pressure, 1e-4 * a.status().pressure);
    EXPECT_LT(dx, 0.1e-3) << "m";
    EXPECT_NEAR(b.criticalStep(), a.criticalStep(), 1e-3 * a.criticalStep());
    EXPECT_FALSE(a.subcycled());
    EXPECT_TRUE(b.subcycled());
}

TEST_F(SubcycledTyre, EachPartTakesItsOwnStableStep) {
    const FeTyre& t = sub_->tyre;
    const double safety = t.params().step_safety;
    std::printf("[ figures  ] whole %.3g us, slow part %.3g us, bead region %.3g us; steps %.3g and %.3g us\n",
                1e6 * t.criticalStep(), 1e6 * t.slowCriticalStep(), 1e6 * t.beadCriticalStep(), 1e6 * t.step(),
                1e6 * t.beadStep());
    // The bead region holds the tyre's stiffest mode: alone it is as stiff
    // as the whole tyre (the rest held adds nothing to it), and the rest
    // without it allows a step well over the whole tyre's.
    // (Measured: whole 12.3 µs, bead region 12.7, the rest 20.3.)
    EXPECT_NEAR(t.beadCriticalStep(), t.criticalStep(), 0.1 * t.criticalStep());
    EXPECT_GT(t.slowCriticalStep(), 1.4 * t.criticalStep());
    EXPECT_DOUBLE_EQ(t.beadStep(), safety * t.beadCriticalStep());
    // The slow step: the safety factor of its own estimate, or 10 β.
    EXPECT_DOUBLE_EQ(t.step(), std::min(safety * t.slowCriticalStep(), 10 * t.params().rubber_damping));
    EXPECT_GT(t.step(), 1.4 * one_->tyre.step());
}

TEST_F(SubcycledTyre, RollingUnderLoadItAgreesWithTheOneStepAndClosesItsBooks) {
    const double duration = 0.03;
    const Rolled a = roll(one_->tyre, one_->at, duration), b = roll(sub_->tyre, sub_->at, duration);
    std::printf("[ figures  ] one step: Fz %.1f N, deck %.1f N, dissipated %.3f J, residual %.3f J, %.3f s wall\n",
                a.mean_fz, a.mean_deck_load, a.dissipated, a.residual, a.wall);
    std::printf("[ figures  ] subcycled: Fz %.1f N, deck %.1f N, dissipated %.3f J, residual %.3f J, %.3f s wall\n",
                b.mean_fz, b.mean_deck_load, b.dissipated, b.residual, b.wall);
    // Measured 1e-5 apart: the 2 % with room, and far inside it.
    EXPECT_NEAR(b.mean_fz, a.mean_fz, 2e-3 * std::abs(a.mean_fz));
    EXPECT_NEAR(b.mean_deck_load, a.mean_deck_load, 2e-3 * a.mean_deck_load);
    // The dissipation is the rubber's hysteresis and the contact's: the same
    // within 2 % (the impulse form of the splitting, the slow part's whole
    // force as kicks, made the bead region ring and dissipate several times
    // the one step's). Measured 0.6 % apart.
    EXPECT_NEAR(b.dissipated, a.dissipated, 0.02 * a.dissipated);
    // The books close as the one step's do: within 2e-5 of the tyre's energy
    // (measured 2.8e-6 at one step, 5e-7 subcycled).
    EXPECT_LT(std::abs(a.residual), 2e-5 * a.energy);
    EXPECT_LT(std::abs(b.residual), 2e-5 * b.energy);
    double dx = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i) dx = std::max(dx, (a.x[i] - b.x[i]).norm());
    std::printf("[ figures  ] largest node position difference after %.0f ms: %.3g mm\n", 1e3 * duration, 1e3 * dx);
    EXPECT_LT(dx, 0.5e-3) << "the same shape to half a millimetre (measured 0.08 mm)";
}

TEST_F(SubcycledTyre, MirroredAndDrivenByTheMirroredMotionItLoadsItsWheelWithTheMirroredWrench) {
    FeTyre a = sub_->tyre;
    RigidMotion m = sub_->at;
    m.p.y() = 0.3;
    a.moveRigidly(m);
    FeTyre b = a;
    b.mirrorFrom(a);
    // Rolling forward, sliding to port at 1 m/s, pressed down at 0.5 m/s,
    // the axle yawing at 2 rad/s: nothing symmetric about it.
    m.v = Eigen::Vector3d(kSpeed, 1.0, -0.5);
    m.w = (kSpeed / m.p.z()) * m.R.col(2) + Eigen::Vector3d(0, 0, 2.0);
    Wrench wa, wb;
    for (int k = 0; k < 30; ++k) {
        RigidMotion m1 = m;
        m1.p += kH * m.v;
        m1.R = Eigen::AngleAxisd(m.w.norm() * kH, m.w.normalized()).toRotationMatrix() * m.R;
        wa = a.advance(kH, m, m1);
        wb = b.advance(kH, FeTyre::mirrored(m), FeTyre::mirrored(m1));
        m = m1;
    }
    // 1e-8, as for the one step (test_fe_tyre.cpp): the image sums its nodal
    // forces in another order.
    const Wrench image = FeTyre::mirrored(wa);
    EXPECT_GT(std::abs(wa.force.y()), 100.0) << "the side slip loads the tyre sideways";
    EXPECT_LT((wb.force - image.force).norm(), 1e-8 * wa.force.norm());
    EXPECT_LT((wb.moment - image.moment).norm(), 1e-8 * wa.force.norm() * 0.3);
    const fe::FeTyreEnergies ea = a.energies(), eb = b.energies();
    EXPECT_NEAR(eb.total() + eb.dissipated, ea.total() + ea.dissipated, 1e-9 * (ea.total() + ea.dissipated));
}

// Without damping nothing damps the splitting's ringing (measured: diverged
// within 55 ms rolling, at slow steps of 44 β and more): the tyre takes the
// one step, and its integration (inflation and pressing too) is the one
// step's to round-off.
TEST(UndampedSubcycledTyre, TakesTheOneStep) {
    const Pressed one = pressedNoseTyre(false, 0.0), sub = pressedNoseTyre(true, 0.0);
    // (Its relaxations summed the bead region's forces apart: round-off.)
    EXPECT_NEAR(sub.tyre.step(), one.tyre.step(), 1e-9 * one.tyre.step());
    EXPECT_DOUBLE_EQ(sub.tyre.beadStep(), sub.tyre.step());
    const Rolled a = roll(one.tyre, one.at, 0.002), b = roll(sub.tyre, sub.at, 0.002);
    double dx = 0;
    for (std::size_t i = 0; i < a.x.size(); ++i) dx = std::max(dx, (a.x[i] - b.x[i]).norm());
    EXPECT_LT(dx, 1e-9) << "m";
    EXPECT_NEAR(b.mean_fz, a.mean_fz, 1e-9 * std::abs(a.mean_fz));
}

// With little damping the slow step is held at 10 β, and the tyre rolls on
// stably with its books closed.
TEST(LightlyDampedSubcycledTyre, HoldsItsSlowStepAtTenBetaAndStaysStable) {
    const double beta = 1.5e-6;
    const Pressed sub = pressedNoseTyre(true, beta);
    EXPECT_DOUBLE_EQ(sub.tyre.step(), 10 * beta);
    Rolled r;
    ASSERT_NO_THROW(r = roll(sub.tyre, sub.at, 0.05));
    EXPECT_LT(std::abs(r.residual), 2e-5 * r.energy);
}

}  // namespace
}  // namespace catapult
