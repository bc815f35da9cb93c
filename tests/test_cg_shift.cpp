// A CG shifted from the reference point (aircraft@cg_x): the reader moves
// every body position to be from the CG, and the aerodynamic loads, acting at
// the reference point, add their lever r × F to the moment about the CG.
#include <cmath>
#include <memory>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "model/reader.h"
#include "subsystems/airframe_force.h"
#include "tests/scratch_files.h"

namespace catapult {
namespace {

using namespace SimTK;

TEST(CgShift, TheReaderMovesEveryBodyPositionToBeFromTheCg) {
    const std::string& model = test_files::kDefaultModelPath;
    const ModelSpec base = loadModel(model, {"simulation@fidelity=reduced"});
    const ModelSpec shifted = loadModel(model, {"simulation@fidelity=reduced", "aircraft@cg_x=5 cm"});
    const double d = 0.05;
    EXPECT_DOUBLE_EQ(shifted.aircraft.cg_x, d);
    ASSERT_EQ(base.gears.size(), shifted.gears.size());
    for (std::size_t i = 0; i < base.gears.size(); ++i) {
        EXPECT_NEAR(shifted.gears[i].x, base.gears[i].x - d, 1e-15) << i;
        EXPECT_EQ(shifted.gears[i].z, base.gears[i].z);
    }
    EXPECT_NEAR(shifted.aircraft.engine.x, base.aircraft.engine.x - d, 1e-15);
    EXPECT_NEAR(shifted.aircraft.tail_bumper.x, base.aircraft.tail_bumper.x - d, 1e-15);
    EXPECT_NEAR(shifted.deck.bow_x, base.deck.bow_x - d, 1e-15);
    EXPECT_EQ(base.aircraft.aero.ref_x, 0);
    EXPECT_NEAR(shifted.aircraft.aero.ref_x, -d, 1e-15);
    EXPECT_EQ(shifted.aircraft.Iyy, base.aircraft.Iyy);
}

// A free fuselage in flight (70 m/s, 4° angle of attack, pitched 0.1 rad,
// not rotating) under its airframe loads, the aerodynamic reference at ref_x.
struct Flight {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Free body{matter.Ground(), Body::Rigid(MassProperties(2e4, Vec3(0), Inertia(1.4e5, 1.7e5, 2.95e5)))};
    const AirframeForce* airframe = nullptr;
    State s;

    explicit Flight(double ref_x) {
        AeroParams aero;
        aero.table.alpha = {-0.2, 0.0, 0.2, 0.4};
        aero.table.CL = {-0.59, 0.05, 0.69, 1.1};
        aero.table.CD = {0.07, 0.035, 0.08, 0.16};
        aero.table.Cm = {0.04, 0.0, -0.04, -0.08};
        aero.ref_x = ref_x;
        auto* impl = new AirframeForce(forces, body, aero, EngineParams{}, 0.0);
        airframe = impl;
        Force::Custom(forces, impl);
        system.realizeTopology();
        s = system.getDefaultState();
        body.setQToFitTransform(s, Transform(Rotation(0.1, YAxis), Vec3(0, 0, 3)));
        // Body x forward, z up; the air comes from below the nose at 4°.
        const Rotation R(0.1, YAxis);
        const Vec3 v_B(70 * std::cos(0.07), 0, -70 * std::sin(0.07));
        body.setUToFitVelocity(s, SpatialVec(Vec3(0), R * v_B));
        system.realize(s, Stage::Dynamics);
    }
    SpatialVec load() const { return system.getRigidBodyForces(s, Stage::Dynamics)[body.getMobilizedBodyIndex()]; }
};

TEST(CgShift, TheAerodynamicForceAtTheReferencePointAddsItsLeverAboutTheCg) {
    const double d = 0.05;  // the CG 5 cm ahead of the reference point
    const Flight at_cg(0.0), behind(-d);
    const SpatialVec a = at_cg.load(), b = behind.load();
    // Not rotating: the same air at both points, the same force.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b[1][k], a[1][k], 1e-9 * a[1].norm()) << k;
    // The moment about the CG gains r × F, r = (−d, 0, 0) in body axes.
    const AeroLoads loads = at_cg.airframe->report(at_cg.s).aero;
    const Rotation& R = at_cg.body.getBodyRotation(at_cg.s);
    const Vec3 lever = R * (Vec3(-d, 0, 0) % Vec3(loads.X, loads.Y, loads.Z));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b[0][k] - a[0][k], lever[k], 1e-9 * a[0].norm() + 1e-9) << k;
    // Lift behind the CG pitches the nose down: about body y (port), positive.
    EXPECT_GT(loads.Z, 0);
    EXPECT_GT((~R * (b[0] - a[0]))[1], 0);
}

}  // namespace
}  // namespace catapult
