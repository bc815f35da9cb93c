// The rim's contact with the tyre (subsystems/fe/rim_contact.h): the rim
// solid's signed distance against hand-computed points (seat, flange faces,
// the rounded flange top, mirror side), its normal against the distance's
// finite-difference gradient, the penalty force and its reaction on the
// wheel in a moved and turned wheel frame, a rim that pushes and never
// pulls, and the energy books of a node bouncing off a flange top and of a
// moving rim doing work on a node at rest.
#include "subsystems/fe/rim_contact.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace catapult::fe {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using test_support::expectThrowsWith;

// The default nose tyre's rim: 10 in seat, 118 mm between the flanges, a
// flange 20 mm high and 10 mm thick.
RimContour rim() {
    RimContour r;
    r.rim_radius = 0.127;
    r.flange_spacing = 0.118;
    r.flange_height = 0.020;
    r.flange_thickness = 0.010;
    r.penalty_scale = 0.1;
    r.penalty_time_step = 2e-7;
    r.damping_ratio = 0.0;
    return r;
}

void expectDistance(double rho, double z, double distance, Vector2d normal, const char* where) {
    const RimDistance d = rimDistance(rim(), rho, z);
    EXPECT_NEAR(d.distance, distance, 1e-12) << where;
    EXPECT_NEAR((d.normal - normal).norm(), 0.0, 1e-12) << where << ": " << d.normal.transpose();
}

TEST(RimContour, SignedDistanceAtHandComputedPoints) {
    const double r = 0.127, half_b = 0.059, t = 0.010, z_c = half_b + t / 2, top = r + 0.020;
    expectDistance(r + 0.005, 0.0, 0.005, {1, 0}, "above the seat, mid-plane");
    expectDistance(r - 0.002, 0.03, -0.002, {1, 0}, "inside the seat");
    expectDistance(r + 0.010, half_b - 0.003, 0.003, {0, -1}, "beside the flange's inner face");
    expectDistance(r + 0.010, -(half_b - 0.003), 0.003, {0, 1}, "beside the other flange");
    expectDistance(r + 0.010, half_b + 0.002, -0.002, {0, -1}, "in the flange, near its inner face");
    expectDistance(top + 0.004, z_c, 0.004, {1, 0}, "above the flange top");
    const double s = std::sqrt(0.5);
    // 45 degrees off the rounded top's centre (top − t/2, z_c), 6 mm out.
    expectDistance(top - t / 2 + 0.006 * s, z_c + 0.006 * s, 0.006 - t / 2, {s, s}, "off the rounded top");
    expectDistance(r + 0.004, half_b + t + 0.003, 0.003, {0, 1}, "outside the flange, beside its outer face");
    expectDistance(r - 0.003, half_b + t + 0.004, 0.004, {0, 1}, "beyond the seat's side, below its face");
    expectDistance(r + 0.003, half_b + t + 0.012, 0.012, {0, 1}, "beyond the flange's outer face");
}

TEST(RimContour, TheNormalIsTheDistancesGradient) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> rho(0.115, 0.160), z(-0.085, 0.085);
    const RimContour r = rim();
    const double h = 1e-7;
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
        const double p = rho(rng), q = z(rng);
        const RimDistance d = rimDistance(r, p, q);
        const Vector2d g((rimDistance(r, p + h, q).distance - rimDistance(r, p - h, q).distance) / (2 * h),
                         (rimDistance(r, p, q + h).distance - rimDistance(r, p, q - h).distance) / (2 * h));
        // Where two pieces meet (or the seat's corner regions switch) the
        // distance has a kink: the difference straddles it. Those few aside,
        // the gradient is the normal, of unit length.
        if (std::abs(g.norm() - 1.0) > 1e-5) continue;
        EXPECT_NEAR((g - d.normal).norm(), 0.0, 1e-5) << p << " " << q;
        EXPECT_NEAR(d.normal.norm(), 1.0, 1e-12);
        ++checked;
    }
    EXPECT_GT(checked, 1900);
}

// A node at wheel-frame section point (rho, z) around angle theta, placed
// in G by the pose.
Vector3d placed(const RimPose& pose, double rho, double z, double theta) {
    return pose.R * Vector3d(rho * std::cos(theta), rho * std::sin(theta), z) + pose.p;
}

RimPose turnedPose() {
    RimPose pose;
    pose.R = (Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitX()) * Eigen::AngleAxisd(0.4, Vector3d::UnitZ()))
                 .toRotationMatrix();
    pose.p = Vector3d(3.0, -0.2, 0.25);
    return pose;
}

TEST(RimContact, PenaltyForceAlongTheNormalAndItsReactionOnTheWheel) {
    const RimPose pose = turnedPose();
    const double theta = 1.1, delta = 0.0015, t = 0.010, z_c = 0.059 + t / 2, top = 0.127 + 0.020;
    // Node 0 pressed into the flange top; node 1 clear of the rim.
    std::vector<Vector3d> x = {placed(pose, top + 0.001 - delta, z_c, theta), placed(pose, 0.140, 0.0, 0.3)};
    std::vector<Vector3d> v(2, Vector3d::Zero()), f(2, Vector3d::Zero());
    const std::vector<double> m = {2e-3, 2e-3};
    RimContour c = rim();
    RimContact contact({0, 1}, 2, c);
    const double depth = delta - 0.001;  // below the top's crown at rho = top
    const RimContactReport r = contact.step(1e-7, x, v, m, pose, f);
    const double k = c.penalty_scale * m[0] / (c.penalty_time_step * c.penalty_time_step);
    const Vector3d n = pose.R * Vector3d(std::cos(theta), std::sin(theta), 0);
    EXPECT_EQ(r.nodes_in_contact, 1);
    EXPECT_NEAR((f[0] - k * depth * n).norm(), 0.0, 1e-9 * k * depth);
    EXPECT_EQ(f[1], Vector3d::Zero());
    EXPECT_NEAR((r.force_on_rim + f[0]).norm(), 0.0, 1e-9 * k * depth);
    EXPECT_NEAR((r.moment_on_rim + (x[0] - pose.p).cross(f[0])).norm(), 0.0, 1e-9 * k * depth);
    EXPECT_NEAR(r.deepest, depth, 1e-12);
    EXPECT_NEAR(contact.elasticEnergy(), 0.5 * k * depth * depth, 1e-9 * k * depth * depth);
}

TEST(RimContact, TheRimPushesAndNeverPulls) {
    const RimPose pose;  // the wheel frame is G
    RimContour c = rim();
    c.damping_ratio = 0.2;
    const std::vector<double> m = {1e-3};
    const double k = c.penalty_scale * m[0] / (c.penalty_time_step * c.penalty_time_step);
    const double delta = 1e-4, v_crit = 2 * c.damping_ratio * std::sqrt(k * m[0]);
    std::vector<Vector3d> x = {Vector3d(0.127 - delta, 0, 0)};  // in the seat, pushed out along +x
    auto force = [&](double vx) {
        RimContact contact({0}, 1, c);
        std::vector<Vector3d> v = {Vector3d(vx, 0, 0)}, f = {Vector3d::Zero()};
        contact.step(1e-7, x, v, m, pose, f);
        return f[0].x();
    };
    EXPECT_NEAR(force(0.0), k * delta, 1e-9 * k * delta);
    EXPECT_NEAR(force(-0.5 * k * delta / v_crit), 1.5 * k * delta, 1e-9 * k * delta);  // approaching: more
    EXPECT_NEAR(force(0.5 * k * delta / v_crit), 0.5 * k * delta, 1e-9 * k * delta);   // leaving: less
    EXPECT_EQ(force(2.0 * k * delta / v_crit), 0.0);                                     // never a pull
    // No flange: no rim contact at all.
    c.flange_height = 0;
    RimContact none({0}, 1, c);
    std::vector<Vector3d> v = {Vector3d::Zero()}, f = {Vector3d::Zero()};
    EXPECT_EQ(none.step(1e-7, x, v, m, pose, f).nodes_in_contact, 0);
}

// A node of mass m falls onto the flange top of a rim at rest and bounces,
// integrated by velocity Verlet; with damping ξ its energy goes to the books.
struct Bounce {
    double start = 0, kinetic_end = 0, books_end = 0;
};
Bounce bounce(double xi, double dt) {
    RimContour c = rim();
    c.damping_ratio = xi;
    c.penalty_time_step = 5e-6;
    const RimPose pose;
    const std::vector<double> m = {1e-3};
    const double top = 0.127 + 0.020, z_c = 0.059 + 0.005;
    std::vector<Vector3d> x = {Vector3d(top + 1e-4, 0, z_c)}, v = {Vector3d(-2.0, 0, 0)}, f = {Vector3d::Zero()};
    RimContact contact({0}, 1, c);
    contact.step(dt, x, v, m, pose, f);
    Bounce b;
    b.start = 0.5 * m[0] * v[0].squaredNorm();
    Vector3d a = f[0] / m[0];
    for (int n = 0; n < int(2.5e-3 / dt); ++n) {  // contact lasts pi*sqrt(m/k) = 1.6 ms
        const Vector3d vh = v[0] + 0.5 * dt * a;
        x[0] += dt * vh;
        f[0].setZero();
        std::vector<Vector3d> vhalf = {vh};
        contact.step(dt, x, vhalf, m, pose, f);
        a = f[0] / m[0];
        v[0] = vh + 0.5 * dt * a;
    }
    b.kinetic_end = 0.5 * m[0] * v[0].squaredNorm();
    b.books_end = b.kinetic_end + contact.elasticEnergy() + contact.dissipatedEnergy() - contact.rimWork();
    return b;
}

TEST(RimContact, ABounceOffTheFlangeKeepsItsEnergyBooks) {
    // Undamped: the node leaves as fast as it came (the penalty is a spring).
    const Bounce elastic = bounce(0.0, 1e-7);
    EXPECT_NEAR(elastic.kinetic_end / elastic.start, 1.0, 1e-3);  // measured 1.0000
    // Damped: what it lost is the damping's dissipation, to first order in dt.
    const Bounce d1 = bounce(0.3, 2e-7), d2 = bounce(0.3, 1e-7);
    EXPECT_LT(d1.kinetic_end, 0.5 * d1.start);
    const double e1 = std::abs(d1.books_end - d1.start) / d1.start, e2 = std::abs(d2.books_end - d2.start) / d2.start;
    RecordProperty("books", test_support::measured(e1) + " " + test_support::measured(e2));
    RecordProperty("restitution_energy", test_support::measured(elastic.kinetic_end / elastic.start));
    // Measured 3.1e-3 and 1.5e-3 of the drop's energy: the damping's
    // rectangle rule is first order.
    EXPECT_LT(e2, 3e-3) << e1 << " " << e2;
    EXPECT_GT(e1 / e2, 1.6) << "the books' error falls with the step: " << e1 << " " << e2;
}

TEST(RimContact, AMovingRimDoesTheWorkThatThrowsANodeOff) {
    // The rim moves up at 1 m/s into a node at rest above its seat: the
    // node is thrown off at about twice the rim's speed (an elastic bounce
    // off a moving wall) and the rim's work is its kinetic energy.
    RimContour c = rim();
    c.penalty_time_step = 5e-6;
    RimPose pose;
    pose.v = Vector3d(1.0, 0, 0);
    const std::vector<double> m = {1e-3};
    std::vector<Vector3d> x = {Vector3d(0.127 + 2e-5, 0, 0)}, v = {Vector3d::Zero()}, f = {Vector3d::Zero()};
    RimContact contact({0}, 1, c);
    const double dt = 1e-7;
    Vector3d a = Vector3d::Zero();
    for (int n = 0; n < 30000; ++n) {  // 3 ms: contact lasts 1.6 ms
        const Vector3d vh = v[0] + 0.5 * dt * a;
        x[0] += dt * vh;
        pose.p += dt * pose.v;
        f[0].setZero();
        std::vector<Vector3d> vhalf = {vh};
        contact.step(dt, x, vhalf, m, pose, f);
        a = f[0] / m[0];
        v[0] = vh + 0.5 * dt * a;
    }
    const double ke = 0.5 * m[0] * v[0].squaredNorm();
    RecordProperty("thrown", test_support::measured(v[0].x()) + " m/s, work/KE " +
                                 test_support::measured(contact.rimWork() / ke));
    // Measured 2.000 m/s and a work of 1.000 KE: the rim's work, a rectangle
    // rule, is first order in dt (about 1e-4 at 0.1 us).
    EXPECT_NEAR(v[0].x(), 2.0, 2e-3);
    EXPECT_NEAR(contact.rimWork(), ke + contact.elasticEnergy(), 2e-3 * ke);
}

TEST(RimContact, ContactsOfInnerSlavesAreCountedApart) {
    // Two nodes in the seat, the second marked as the tyre's inside.
    const RimPose pose;
    std::vector<Vector3d> x = {Vector3d(0.126, 0, 0), Vector3d(0, 0.126, 0.01)};
    std::vector<Vector3d> v(2, Vector3d::Zero()), f(2, Vector3d::Zero());
    RimContact contact({0, 1}, 2, rim(), {0, 1});
    const RimContactReport r = contact.step(1e-7, x, v, {1e-3, 1e-3}, pose, f);
    EXPECT_EQ(r.nodes_in_contact, 2);
    EXPECT_EQ(r.inner_in_contact, 1);
    expectThrowsWith([] { RimContact({0, 1}, 2, rim(), {1}); }, "1 inner flags for 2 slaves");
}

TEST(RimContactValidation, RejectsContoursAndSlaveListsNamingWhatIsWrong) {
    auto with = [](auto edit) {
        RimContour c = rim();
        edit(c);
        return [c] { RimContact({0}, 1, c); };
    };
    expectThrowsWith(with([](RimContour& c) { c.rim_radius = 0; }), "rim radius");
    expectThrowsWith(with([](RimContour& c) { c.flange_spacing = -1; }), "between the flanges");
    expectThrowsWith(with([](RimContour& c) { c.flange_thickness = 0; }), "flange thickness");
    expectThrowsWith(with([](RimContour& c) { c.flange_height = 0.004; }), "flange height");
    expectThrowsWith(with([](RimContour& c) { c.penalty_scale = 0; }), "penalty scale");
    expectThrowsWith(with([](RimContour& c) { c.damping_ratio = -0.1; }), "damping ratio");
    expectThrowsWith([] { RimContact({0, 0}, 1, rim()); }, "listed twice");
    expectThrowsWith([] { RimContact({3}, 2, rim()); }, "is not a node");
}

}  // namespace
}  // namespace catapult::fe
