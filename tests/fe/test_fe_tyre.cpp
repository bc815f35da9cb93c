// Verification: one finite-element tyre assembled from the engine's pieces:
// inflation, the stable step, and the static load-deflection curve with its
// mesh convergence.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "subsystems/fe/fe_tyre.h"

namespace catapult::fe {
namespace {

// The nose tyre of the default model (22x6.6-10, 2.4 MPa), axle along the
// deck's y, 0.4 m above the deck.
FeTyreParams noseTyre(int around = 48, int across = 16) {
    FeTyreParams p;
    p.name = "nose tyre";
    p.fabric.youngs_modulus = 1.5e9;  // the default model's cord layer
    p.geometry.elements_around = around;
    p.geometry.elements_across = across;
    return p;
}

RigidMotion above(double height) {
    RigidMotion m;
    m.R = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // W z -> G y
    m.p = Eigen::Vector3d(0, 0, height);
    return m;
}

class InflatedTyre : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        tyre_ = new FeTyre(noseTyre(), above(0.4));
        tyre_->inflate();
    }
    static void TearDownTestSuite() { delete tyre_; }
    static FeTyre* tyre_;
};
FeTyre* InflatedTyre::tyre_ = nullptr;

TEST_F(InflatedTyre, HoldsTheInflationPressureAndGrowsALittle) {
    const FeTyreParams& p = tyre_->params();
    // The gas is re-charged to the inflation pressure in the inflated shape.
    EXPECT_NEAR(tyre_->status().pressure - p.ambient_pressure, p.inflation_pressure, 1e-3 * p.inflation_pressure);
    const double R = tyre_->inflatedRadius();
    EXPECT_GT(R, p.geometry.outer_radius) << "the pressure stretches the crown";
    EXPECT_LT(R, 1.05 * p.geometry.outer_radius) << "the fabric keeps the growth to a few per cent";
    EXPECT_EQ(tyre_->status().nodes_in_contact, 0);
}

TEST_F(InflatedTyre, AtRestTheRimCarriesNoNetForce) {
    FeTyre t = *tyre_;
    const RigidMotion m = above(0.4);
    const Wrench w = t.advance(10 * t.step(), m, m);
    // The gas pushes the beads apart and the rim seat out, but it balances:
    // net force below 1e-12 of the gas's axial load on one side of the cavity
    // (gauge pressure times the annulus between the rim seat and the crown):
    // round-off of a sum of about a thousand nodal loads (measured 5e-16).
    const TyreGeometry& g = t.params().geometry;
    const double R_in = g.outer_radius - g.tread_thickness;
    const double bead_load = (t.status().pressure - t.params().ambient_pressure) * M_PI *
                             (R_in * R_in - g.rim_radius * g.rim_radius);
    EXPECT_LT(w.force.norm(), 1e-12 * bead_load) << w.force.transpose();
}

// The leapfrog energy (strain + gas + ½Σm·v₋·v₊) of a free vibration.
double vibrationEnergy(const FeTyre& t, double rest) {
    const FeTyreEnergies e = t.energies();
    return e.strain + e.gas + e.kinetic_leapfrog - rest;
}

TEST_F(InflatedTyre, StableStepSeparatesStableFromUnstable) {
    const FeTyreEnergies e = tyre_->energies();
    const double rest = e.strain + e.gas;
    const RigidMotion m = above(0.4);
    const double period = M_PI * tyre_->criticalStep();  // 2π/ω_max with ω_max = 2/Δt_crit
    {
        // The stiffest mode, undamped, at 0.9 of the estimate: its energy is
        // kept over 1000 of its periods.
        FeTyre t = *tyre_;
        t.setStepFraction(0.9);
        t.exciteHighestMode(0.1);
        t.advance(t.step(), m, m);
        const double E0 = vibrationEnergy(t, rest);
        const int n = static_cast<int>(std::ceil(1000 * period / t.step()));
        for (int i = 0; i < n; ++i) t.advance(t.step(), m, m);
        const double E1 = vibrationEnergy(t, rest);
        EXPECT_GT(E0, 0.0);
        EXPECT_NEAR(E1, E0, 5e-3 * E0) << "0.5 %: the issue's bound over 1000 periods";
    }
    {
        // At 1.2 of it the stiffest mode grows and the run stops.
        FeTyre t = *tyre_;
        t.setStepFraction(1.2);
        t.exciteHighestMode(0.1);
        EXPECT_THROW(
            {
                for (int i = 0; i < 20000; ++i) t.advance(t.step(), m, m);
            },
            std::runtime_error);
    }
}

// With rubber damping (stiffness-proportional β) the critical step is the
// damped one, (2/ω)(√(1 + ξ²) − ξ) with ξ = βω/2 of the stiffest mode. At
// 0.95 of the undamped limit (stable without damping, 1.1 of the damped
// limit) the damped tyre goes unstable; at 0.9 of the damped limit it does
// not. (Tyres as built, before inflation: the stiffest mode is the same.)
TEST(DampedTyre, StableStepAllowsForTheRubberDamping) {
    FeTyreParams p = noseTyre();
    const FeTyre undamped(p, above(0.4));
    p.rubber_damping = 4e-6;
    const FeTyre damped(p, above(0.4));
    const double omega = 2.0 / undamped.criticalStep();
    const double xi = 0.5 * p.rubber_damping * omega;
    EXPECT_NEAR(damped.criticalStep(), undamped.criticalStep() * (std::sqrt(1 + xi * xi) - xi),
                1e-3 * damped.criticalStep());
    const double ratio = undamped.criticalStep() / damped.criticalStep();
    ASSERT_GT(0.95 * ratio, 1.05) << "xi is large enough to tell the two limits apart";
    const RigidMotion m = above(0.4);
    auto run = [&](double fraction) {
        FeTyre t = damped;
        t.setStepFraction(fraction);
        t.exciteHighestMode(0.1);
        for (int i = 0; i < 20000; ++i) t.advance(t.step(), m, m);
    };
    EXPECT_NO_THROW(run(0.9));
    EXPECT_THROW(run(0.95 * ratio), std::runtime_error);
}

// A tyre carried rigidly by its wheel in the air (FeTyre::freeze/carry):
// its wrench on the wheel is its weight and the change of its momentum,
// −m(a + g·ẑ), and the gyroscopic moment of its spin when the axle turns,
// without the spin's own inertia about the axle.
class CarriedTyre : public ::testing::Test {
protected:
    void SetUp() override {
        FeTyreParams p = noseTyre();
        p.gravity = 9.81;
        tyre_ = std::make_unique<FeTyre>(p, above(0.4));
        m_ = tyre_->freeMass();
    }
    std::unique_ptr<FeTyre> tyre_;
    double m_ = 0;
};

TEST_F(CarriedTyre, AcceleratedItLoadsTheWheelWithItsWeightAndInertia) {
    FeTyre& t = *tyre_;
    EXPECT_NEAR(t.freeze(), 0.0, 1e-12) << "at rest: no vibration to count as dissipated";
    EXPECT_TRUE(t.carried());
    EXPECT_THROW(t.advance(1e-4, above(0.4), above(0.4)), std::logic_error);
    const Eigen::Vector3d a(3.0, 0.0, 2.0);
    const double H = 1e-4;
    RigidMotion m = above(0.4);
    Wrench w;
    for (int k = 0; k < 50; ++k) {
        m.p += H * m.v + 0.5 * H * H * a;
        m.v += H * a;
        w = t.carry(H, m);
    }
    // The lumped masses sum to the mass exactly; the moment is round-off
    // about the axisymmetric tyre's centre. Bounds: 1e-9 of the force (the
    // momentum difference over H of ~2500 nodal sums, measured 4e-14),
    // and of the force times 0.3 m, the tyre's radius, for the moment.
    const Eigen::Vector3d expected = -m_ * (a + Eigen::Vector3d(0, 0, 9.81));
    EXPECT_LT((w.force - expected).norm(), 1e-9 * expected.norm()) << w.force.transpose();
    EXPECT_LT(w.moment.norm(), 1e-9 * expected.norm() * 0.3) << w.moment.transpose();
    EXPECT_NEAR(t.time(), 50 * H, 1e-15);
    // The rim's work on it is the change of its kinetic and potential energy.
    const FeTyreEnergies e = t.energies();
    const double v2 = m.v.squaredNorm();
    EXPECT_NEAR(e.rim_work, 0.5 * m_ * v2 + m_ * 9.81 * (m.p.z() - 0.4), 1e-9 * m_ * v2);
}

TEST_F(CarriedTyre, SpinningItKeepsItsSpinAndTurningItsAxleNeedsTheGyroscopicMoment) {
    FeTyre& t = *tyre_;
    // Spin about the axle (rad/s), its rate (rad/s², which the rim's own
    // inertia must take), the axle's turn rate about G z (rad/s).
    double spin = 250.0;
    const double spin_rate = 2000.0, q = 0.5, H = 1e-4;
    RigidMotion m = above(0.4);
    m.w = spin * m.R.col(2);
    t.moveRigidly(m);
    t.freeze();
    Wrench w;
    for (int k = 0; k < 20; ++k) {
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(q * H, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d axle = turn * m.R.col(2);
        m.R = turn * Eigen::AngleAxisd((spin + 0.5 * spin_rate * H) * H, m.R.col(2)).toRotationMatrix() * m.R;
        spin += spin_rate * H;
        m.w = spin * axle + Eigen::Vector3d(0, 0, q);
        w = t.carry(H, m);
    }
    // The rim's moment on the tyre is dL/dt = Ω × L, L = I·ω·axle; the
    // tyre's on the wheel is its negative. 1 %: the expectation takes the
    // final spin, the carried step its mean over the last step (0.1 % apart;
    // measured 0.08 %), and the axle's turn is a finite rotation per step.
    const Eigen::Vector3d axle = m.R.col(2);
    const Eigen::Vector3d gyro = -Eigen::Vector3d(0, 0, q).cross(t.freeSpinInertia() * spin * axle);
    ASSERT_GT(t.freeSpinInertia() * spin_rate, 0.5 * gyro.norm()) << "the spin's inertia would show";
    EXPECT_NEAR(w.moment.dot(axle), 0.0, 1e-9 * gyro.norm()) << "the spin is the rim's";
    EXPECT_LT((w.moment - gyro).norm(), 0.01 * gyro.norm()) << w.moment.transpose() << " vs " << gyro.transpose();
    // Its weight, and no net force from the spin (the shape is axisymmetric
    // to round-off: at 250 rad/s the centripetal loads are 3000 times the
    // weight, so 1e-6 of the weight is 3e-10 of what cancels; measured 5e-11
    // of the weight).
    EXPECT_LT((w.force - Eigen::Vector3d(0, 0, -m_ * 9.81)).norm(), 1e-6 * m_ * 9.81) << w.force.transpose();
}

TEST_F(CarriedTyre, ItsSpinLagIsTheRimsSpinLessItsOwn) {
    FeTyre& t = *tyre_;
    RigidMotion m = above(0.4);
    m.w = 250.0 * m.R.col(2);
    t.moveRigidly(m);
    EXPECT_NEAR(t.spinLag(), 0.0, 1e-9 * 250.0) << "spinning with its rim";
    // The rim turns at 251 rad/s for a hundredth of an explicit step: the
    // free nodes still spin at 250 rad/s but for what the beads' pull adds
    // in it (of order the step squared: 0.07 rad/s over a whole step).
    const double H = 0.01 * t.step();
    RigidMotion m0 = m, m1 = m;
    m0.w = m1.w = 251.0 * m.R.col(2);
    m1.R = Eigen::AngleAxisd(251.0 * H, m.R.col(2)).toRotationMatrix() * m.R;
    t.advance(H, m0, m1);
    EXPECT_NEAR(t.spinLag(), 1.0, 1e-3);
}

TEST_F(CarriedTyre, AVibratingTyreFrozenLosesItsVibrationToDissipationAndThawedIntegratesOn) {
    FeTyre& t = *tyre_;
    t.exciteHighestMode(0.5);
    const FeTyreEnergies before = t.energies();
    const double vibration = t.freeze();
    EXPECT_GT(vibration, 0.0);
    EXPECT_NEAR(vibration, before.kinetic, 1e-12 * before.kinetic) << "the rim is at rest: all of it";
    const FeTyreEnergies after = t.energies();
    EXPECT_NEAR(after.total() + after.dissipated, before.total() + before.dissipated,
                1e-12 * (before.total() + before.dissipated + 1.0));
    t.thaw();
    EXPECT_FALSE(t.carried());
    EXPECT_NO_THROW(t.advance(1e-4, above(0.4), above(0.4)));
    EXPECT_GT(t.deckClearance(), 0.1) << "0.4 m up, the tyre's 0.28 m radius";
}

// A tyre made the mirror image of another (FeTyre::mirrorFrom) and driven
// by the mirrored rim motion stays its image: rolling, sliding sideways and
// pressed onto the deck, its wrench is the mirrored wrench to round-off.
TEST_F(InflatedTyre, MirroredAndDrivenByTheMirroredMotionItLoadsItsWheelWithTheMirroredWrench) {
    FeTyre a = *tyre_;
    ASSERT_TRUE(a.mirrorSymmetric());
    a.pressTo(0.26);
    RigidMotion m = above(0.26);
    m.p.y() = 0.3;
    a.moveRigidly(m);
    FeTyre b = a;
    b.mirrorFrom(a);
    EXPECT_EQ(b.status().nodes_in_contact, a.status().nodes_in_contact);
    EXPECT_GT(a.status().nodes_in_contact, 0);
    // Rolling forward at 5 m/s, sliding to port at 1 m/s, pressed down at
    // 0.5 m/s, with an axle yawing at 2 rad/s: nothing symmetric about it.
    m.v = Eigen::Vector3d(5.0, 1.0, -0.5);
    m.w = (5.0 / 0.26) * m.R.col(2) + Eigen::Vector3d(0, 0, 2.0);
    const double H = 1e-4;
    Wrench wa, wb;
    for (int k = 0; k < 30; ++k) {
        RigidMotion m1 = m;
        m1.p += H * m.v;
        m1.R = Eigen::AngleAxisd(m.w.norm() * H, m.w.normalized()).toRotationMatrix() * m.R;
        wa = a.advance(H, m, m1);
        wb = b.advance(H, FeTyre::mirrored(m), FeTyre::mirrored(m1));
        m = m1;
    }
    // 1e-8: the image sums its nodal forces in another order; 30 explicit
    // steps of a loaded, sliding tyre spread that round-off (measured 1e-13).
    const Wrench image = FeTyre::mirrored(wa);
    EXPECT_GT(std::abs(wa.force.y()), 100.0) << "the side slip loads the tyre sideways";
    EXPECT_LT((wb.force - image.force).norm(), 1e-8 * wa.force.norm()) << wb.force.transpose() << " vs "
                                                                        << image.force.transpose();
    EXPECT_LT((wb.moment - image.moment).norm(), 1e-8 * wa.force.norm() * 0.3);
    EXPECT_NEAR(b.status().deck_load, a.status().deck_load, 1e-8 * a.status().deck_load);
    const FeTyreEnergies ea = a.energies(), eb = b.energies();
    EXPECT_NEAR(eb.total() + eb.dissipated, ea.total() + ea.dissipated, 1e-9 * (ea.total() + ea.dissipated));
}

// Load at a deflection of `fraction` of the section height (R − r_rim), on a
// copy of an inflated tyre, pressed from above.
double loadAt(const FeTyre& inflated, double fraction) {
    FeTyre t = inflated;
    const TyreGeometry& g = t.params().geometry;
    return t.pressTo(t.inflatedRadius() - fraction * (g.outer_radius - g.rim_radius));
}

TEST_F(InflatedTyre, LoadGrowsWithDeflectionAndStiffens) {
    const double F10 = loadAt(*tyre_, 0.10), F20 = loadAt(*tyre_, 0.20), F30 = loadAt(*tyre_, 0.30);
    EXPECT_GT(F10, 0.0);
    EXPECT_GT(F20, F10);
    EXPECT_GT(F30, F20);
    // A pneumatic tyre stiffens as its footprint grows: the second 10 % of
    // deflection adds more load than the first.
    EXPECT_GT(F30 - F20, F20 - F10);
}

TEST(FeTyreMesh, TheTwoFinestMeshesAgreeAtRatedDeflection) {
    // Rated deflection of an aircraft tyre: about a third of its section
    // height (32 % here). The load converges mostly with the elements around
    // (with the model's 1.5 GPa cord layer 72 x 16: 76.6 kN, 96 x 24: 77.6 kN,
    // −1.2 %; at 1 GPa 48 x 16 carried 66.8 kN, 72 x 16 68.9 kN, 96 x 24
    // 69.9 kN; across matters less than 1 %): the model's mesh is 72 x 16,
    // checked against 96 x 24.
    auto load = [](int around, int across) {
        FeTyre t(noseTyre(around, across), above(0.4));
        t.inflate();
        return loadAt(t, 0.32);
    };
    const double coarse = load(72, 16), fine = load(96, 24);
    std::printf("[ figures  ] load at 32 %% deflection: 72 x 16 %.2f kN, 96 x 24 %.2f kN (%+.2f %%)\n", coarse / 1e3,
                fine / 1e3, 100.0 * (coarse / fine - 1.0));
    EXPECT_NEAR(coarse, fine, 0.03 * fine) << "3 %: the issue's bound";
}

}  // namespace
}  // namespace catapult::fe
