// Unit tests of the tread–deck penalty contact (subsystems/fe/deck_contact.h),
// Eqs. 6–17: rebound against the closed-form restitution of a spring–dashpot
// that cannot pull, static penetration from Eq. 11, Coulomb sliding and the
// stick spring of Eq. 16, the normal on the rounded bow, and energy books
// closed over drops integrated with velocity-Verlet (notes.md Eq. 3).
#include "subsystems/fe/deck_contact.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace catapult::fe {
namespace {

using test_support::expectThrowsWith;
using test_support::kPi;
using test_support::Nodes;
constexpr double kG = 9.81;

// A tread node of 50 g on a penalty sized for a 10 µs FE step:
// k = 0.1·0.05/(1e-5)² = 5e7 N/m, ω₀ = sqrt(k/m) = 3.16e4 rad/s.
constexpr double kMass = 0.05;
constexpr double kPenaltyStep = 1.0e-5;

DeckContactParams baseParams() {
    DeckContactParams p;
    p.penalty_scale = 0.1;
    p.penalty_time_step = kPenaltyStep;
    p.stiffening = 1.0;
    p.contact_thickness = 1e-3;
    p.damping_ratio = 0.0;
    p.friction = 0.0;
    p.poisson_ratio = 0.49;
    return p;
}

double baseStiffness(const DeckContactParams& p) {
    return p.penalty_scale * kMass / (p.penalty_time_step * p.penalty_time_step);
}

double stickRatio(double nu) { return 3.0 / (2.0 * (2.0 - nu) * (1.0 + nu)); }  // Eq. 16

// Point masses moved by velocity-Verlet (notes.md Eq. 3) under gravity, an
// applied load and the deck contact:
//   x ← x + dt·v + ½dt²·a,  v½ = v + ½dt·a,  a ← f(x, v½)/m,  v ← v½ + ½dt·a.
// The contact sees the half-step velocity, as in an explicit FE code.
struct Rig {
    Nodes x, v, f;
    std::vector<double> m;
    double gravity = kG;
    double t = 0.0, dt = 0.0;
    std::function<Eigen::Vector3d(double, std::size_t)> applied;  // external load on node i at t, N
    DeckContact contact;
    DeckContactReport last;

    Rig(Nodes x0, Nodes v0, double dt_, const DeckContactParams& p)
        : x(std::move(x0)), v(std::move(v0)), f(x.size()), m(x.size(), kMass), dt(dt_),
          contact(allNodes(x.size()), x, p) {
        evaluate(v);
    }
    static std::vector<int> allNodes(std::size_t n) {
        std::vector<int> ids;
        for (std::size_t i = 0; i < n; ++i) ids.push_back(static_cast<int>(i));
        return ids;
    }
    void evaluate(const Nodes& vel) {
        for (std::size_t i = 0; i < x.size(); ++i) {
            f[i] = Eigen::Vector3d(0.0, 0.0, -m[i] * gravity);
            if (applied) f[i] += applied(t, i);
        }
        last = contact.step(dt, x, vel, m, f);
    }
    void advance() {
        Nodes v_half(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            const Eigen::Vector3d a = f[i] / m[i];
            x[i] += dt * v[i] + 0.5 * dt * dt * a;
            v_half[i] = v[i] + 0.5 * dt * a;
        }
        t += dt;
        evaluate(v_half);
        for (std::size_t i = 0; i < x.size(); ++i) v[i] = v_half[i] + 0.5 * dt * f[i] / m[i];
    }
    // Kinetic + gravitational + contact elastic + dissipated (no applied load).
    double energy() const {
        double E = contact.elasticEnergy() + contact.dissipatedEnergy();
        for (std::size_t i = 0; i < x.size(); ++i) E += 0.5 * m[i] * v[i].squaredNorm() + m[i] * gravity * x[i].z();
        return E;
    }
};

// Restitution of m·δ̈ + c·δ̇ + k·δ = 0 entered at speed v₀ when the contact
// force k·δ + c·δ̇ may not pull (Eq. 9): with ζ = c/(2·sqrt(km)) < 1/√2 and
// ω = ω₀·sqrt(1 − ζ²), the force vanishes at ω·t_c = π − 2·arctan(ζ/sqrt(1 − ζ²)),
// where |δ̇| = v₀·exp(−ζω₀·t_c) (derivation in the test below), so
//   e = exp(−ζ/sqrt(1 − ζ²)·(π − 2·arctan(ζ/sqrt(1 − ζ²)))).
double restitution(double zeta) {
    const double r = zeta / std::sqrt(1.0 - zeta * zeta);
    return std::exp(-r * (kPi - 2.0 * std::atan(r)));
}

// Drops one node onto the deck without gravity at v₀ = 1 m/s and returns the
// speed ratio after it has left.
double simulatedRestitution(double zeta, double dt) {
    DeckContactParams p = baseParams();
    p.damping_ratio = zeta;
    Rig rig({Eigen::Vector3d(0.0, 0.0, 1e-5)}, {Eigen::Vector3d(0.0, 0.0, -1.0)}, dt, p);
    rig.gravity = 0.0;
    bool touched = false;
    for (int n = 0; n < 100000; ++n) {
        rig.advance();
        touched = touched || rig.contact.inContact(0);
        if (touched && !rig.contact.inContact(0)) break;
    }
    EXPECT_TRUE(touched);
    EXPECT_FALSE(rig.contact.inContact(0));
    return rig.v[0].z() / 1.0;
}

TEST(DeckContactNormal, ReboundMatchesRestitutionOfSpringDashpotThatCannotPull) {
    // Derivation of restitution(): δ = (v₀/ω)e^{−βt}sin ωt (β = ζω₀). k·δ + c·δ̇ = 0
    // gives tan ωt = −2βω/(ω² − β²) = −tan 2ψ with tan ψ = β/ω, so ωt_c = π − 2ψ,
    // and there δ̇ = v₀e^{−βt_c}(cos ωt_c − tanψ·sin ωt_c) = −v₀e^{−βt_c}.
    EXPECT_NEAR(restitution(0.0), 1.0, 1e-15);
    const double dt = kPenaltyStep / 16.0;
    for (double zeta : {0.0, 0.1, 0.3, 0.5}) {
        const double e = simulatedRestitution(zeta, dt);
        // Velocity-Verlet with the half-step velocity in the damping force
        // and contact found at step ends: a first-order error, measured
        // ≤ 0.005 here at ω₀·dt = 0.02 (the next test shows it shrinking with dt).
        EXPECT_NEAR(e, restitution(zeta), 0.01) << "ζ = " << zeta;
    }
}

TEST(DeckContactNormal, ReboundErrorShrinksWithTheStep) {
    // First order: the damping force sees the half-step velocity, dt/2 late.
    // Measured errors 0.057, 0.014, 0.0036, 0.0009 for dt = Δt_k/1, /4, /16, /64.
    const double zeta = 0.3;
    double previous = 1.0;
    for (int div : {1, 4, 16, 64}) {
        const double err = std::abs(simulatedRestitution(zeta, kPenaltyStep / div) - restitution(zeta));
        EXPECT_LT(err, 0.5 * previous) << "dt = Δt_k/" << div;
        previous = err;
    }
    EXPECT_LT(previous, 1e-3);
}

TEST(DeckContactNormal, StaticPenetrationSolvesEq11) {
    // W = k·δ·(1 + (ε − 1)·δ²/H²): the depressed cubic δ³ + pδ + q = 0 with
    // p = H²/(ε − 1), q = −W·H²/(k·(ε − 1)), one real root by Cardano.
    DeckContactParams p = baseParams();
    p.stiffening = 4.0;
    const double k = baseStiffness(p);
    const double W = kMass * kG;
    p.contact_thickness = W / k;  // the cubic term matters: H = the linear penetration
    const double H = p.contact_thickness;
    const double pc = H * H / (p.stiffening - 1.0), qc = -W * H * H / (k * (p.stiffening - 1.0));
    const double disc = std::sqrt(qc * qc / 4.0 + pc * pc * pc / 27.0);
    const double delta = std::cbrt(-qc / 2.0 + disc) + std::cbrt(-qc / 2.0 - disc);
    EXPECT_NEAR(k * delta * (1.0 + 3.0 * delta * delta / (H * H)), W, 1e-9 * W);  // the root
    EXPECT_LT(delta, 0.8 * H);                                                     // stiffened

    // Resting exactly there, the deck carries the weight.
    {
        Rig rig({Eigen::Vector3d(0.0, 0.0, -delta)}, {Eigen::Vector3d::Zero()}, kPenaltyStep, p);
        EXPECT_NEAR(rig.contact.normalForce(0), W, 1e-9 * W);
        EXPECT_NEAR(rig.f[0].z(), 0.0, 1e-9 * W);
    }
    // Dropped from just above with damping, it settles there.
    p.damping_ratio = 0.5;
    Rig rig({Eigen::Vector3d(0.0, 0.0, 2.0 * H)}, {Eigen::Vector3d::Zero()}, kPenaltyStep, p);
    for (int n = 0; n < 20000; ++n) rig.advance();  // 0.2 s ≫ the contact's 0.2 ms period
    EXPECT_NEAR(-rig.x[0].z(), delta, 1e-6 * delta);
    EXPECT_NEAR(rig.last.normal_load, W, 1e-6 * W);
    EXPECT_NEAR(rig.last.force_on_deck.z(), -W, 1e-6 * W);
    EXPECT_EQ(rig.last.nodes_in_contact, 1);
}

TEST(DeckContactFriction, SlidingNodeDeceleratesAtMuGAndStopsAfterCoulombDistance) {
    DeckContactParams p = baseParams();
    p.friction = 0.5;
    p.damping_ratio = 0.2;
    const double k = baseStiffness(p);
    const double W = kMass * kG, v0 = 2.0, mu = p.friction;
    // Start resting at the static penetration, sliding at v₀ along x.
    Rig rig({Eigen::Vector3d(0.0, 0.0, -W / k)}, {Eigen::Vector3d(v0, 0.0, 0.0)}, kPenaltyStep, p);
    const double t_stop = v0 / (mu * kG), s_stop = v0 * v0 / (2.0 * mu * kG);
    // Deceleration over the middle of the slide.
    while (rig.t < 0.25 * t_stop) rig.advance();
    const double t1 = rig.t, v1 = rig.v[0].x();
    while (rig.t < 0.75 * t_stop) rig.advance();
    const double decel = (v1 - rig.v[0].x()) / (rig.t - t1);
    EXPECT_NEAR(decel, mu * kG, 1e-6 * mu * kG);
    while (rig.t < 1.5 * t_stop) rig.advance();
    ASSERT_TRUE(rig.contact.inContact(0));
    // At rest the node oscillates on the stick spring k_t with an amplitude
    // below the Coulomb slip μW/k_t ≈ 1.5e-7 m; the stopping distance also
    // depends on the ≤ 1 step of the final stick.
    const double kt = stickRatio(p.poisson_ratio) * k;
    const double slack = 2.0 * mu * W / kt + v0 * kPenaltyStep;
    EXPECT_NEAR(rig.x[0].x(), s_stop, slack) << "s_stop = " << s_stop;
    EXPECT_LT(std::abs(rig.v[0].x()), mu * W / kt * std::sqrt(kt / kMass) * 1.01);
    // Energy: ½mv₀² went into friction, less what the stick spring holds.
    const double KE0 = 0.5 * kMass * v0 * v0;
    EXPECT_NEAR(rig.contact.frictionDissipation(), KE0, 1e-6 * KE0);
}

// A node resting on the deck (μ = 0.5, ξ = 0.2) and pushed along x by
// F = 0.6·μW, ramped smoothly over 200 contact periods so that it follows
// quasi-statically; run to 1.2 ramp times.
struct StuckNode {
    DeckContactParams p = [] {
        DeckContactParams q = baseParams();
        q.friction = 0.5;
        q.damping_ratio = 0.2;
        return q;
    }();
    double k = baseStiffness(p);
    double W = kMass * kG, F = 0.6 * p.friction * W;
    double T_ramp = 200.0 * 2.0 * kPi * std::sqrt(kMass / k);
    Rig rig{{Eigen::Vector3d(0.0, 0.0, -W / k)}, {Eigen::Vector3d::Zero()}, kPenaltyStep, p};

    StuckNode() {
        const double F_ = F, T = T_ramp;
        rig.applied = [F_, T](double t, std::size_t) {
            const double s = t < T ? 0.5 * (1.0 - std::cos(kPi * t / T)) : 1.0;
            return Eigen::Vector3d(F_ * s, 0.0, 0.0);
        };
        while (rig.t < 1.2 * T_ramp) rig.advance();
    }
};

TEST(DeckContactFriction, PushBelowCoulombSticksOnTheStickSpring) {
    // It stays stuck, displaced F/k_t with k_t = 3/(2(2 − ν)(1 + ν))·k_N
    // (Eq. 16), and nothing slips.
    StuckNode n;
    const double kt = stickRatio(n.p.poisson_ratio) * n.k, F = n.F;
    // Residual oscillation of a ramp over 200 periods: ≪ 1e-3 of F/k_t.
    EXPECT_NEAR(n.rig.x[0].x(), F / kt, 1e-3 * F / kt);
    EXPECT_NEAR(n.rig.contact.stickDisplacement(0).x(), F / kt, 1e-3 * F / kt);
    EXPECT_EQ(n.rig.contact.frictionDissipation(), 0.0);
    EXPECT_NEAR(n.rig.last.force_on_deck.x(), F, 1e-3 * F);  // the deck takes the push
}

TEST(DeckContactFriction, ARigidMoveCarriesTheStickSpringsAlong) {
    // The stuck node moved rigidly 0.25 m sideways (a tyre copied to its
    // twin wheel): its stick spring keeps the same load; a move without
    // moveRigidly would read as 0.25 m of slip.
    StuckNode n;
    const Eigen::Vector3d u = n.rig.contact.stickDisplacement(0);
    const Eigen::Vector3d shift(0.0, 0.25, 0.0);
    n.rig.contact.moveRigidly(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), shift);
    n.rig.x[0] += shift;
    for (int i = 0; i < 10; ++i) n.rig.advance();
    // 1e-3: the ramp's residual oscillation over ten steps, as above.
    EXPECT_NEAR((n.rig.contact.stickDisplacement(0) - u).norm(), 0.0, 1e-3 * u.norm());
    EXPECT_EQ(n.rig.contact.frictionDissipation(), 0.0) << "no slip";
}

TEST(DeckContactFriction, PushAboveCoulombSlidesUnderTheNetForce) {
    // F = 1.5·μW: once slipping, the node accelerates at (F − μW)/m.
    DeckContactParams p = baseParams();
    p.friction = 0.5;
    p.damping_ratio = 0.2;
    const double k = baseStiffness(p);
    const double W = kMass * kG, F = 1.5 * p.friction * W;
    Rig rig({Eigen::Vector3d(0.0, 0.0, -W / k)}, {Eigen::Vector3d::Zero()}, kPenaltyStep, p);
    rig.applied = [&](double, std::size_t) { return Eigen::Vector3d(F, 0.0, 0.0); };
    for (int n = 0; n < 1000; ++n) rig.advance();
    const double t1 = rig.t, v1 = rig.v[0].x();
    for (int n = 0; n < 1000; ++n) rig.advance();
    const double a = (rig.v[0].x() - v1) / (rig.t - t1);
    EXPECT_NEAR(a, (F - p.friction * W) / kMass, 1e-6 * F / kMass);
    EXPECT_GT(rig.contact.frictionDissipation(), 0.0);
}

TEST(DeckContactGeometry, NormalFollowsTheBowRounding) {
    // A node resting on the rounded bow, where z_d = −e²/(2R) and z_d' = −e/R:
    // the contact force is along n = (−z_d', 0, 1)/sqrt(1 + z_d'²), of size k·δ
    // with δ the depth below the tangent plane, (z_d − z)·cos θ.
    DeckContactParams p = baseParams();
    const double e = 0.5, R = p.deck.bow_radius, slope = -e / R;
    const double x_node = p.deck.bow_x + e, depth = 1e-6;
    const double z_node = -e * e / (2.0 * R) - depth;
    Nodes x{Eigen::Vector3d(x_node, 0.3, z_node)}, v{Eigen::Vector3d::Zero()}, f{Eigen::Vector3d::Zero()};
    DeckContact contact({0}, x, p);
    const DeckContactReport r = contact.step(kPenaltyStep, x, v, {kMass}, f);
    const double c = 1.0 / std::sqrt(1.0 + slope * slope);
    const Eigen::Vector3d n(-slope * c, 0.0, c);
    const double fn = baseStiffness(p) * depth * c;
    // δ = 1e-6 m is the difference of heights ≈ 0.06 m: round-off 1e-16·0.06/1e-6 ≈ 1e-11.
    EXPECT_LT((f[0] - fn * n).norm(), 1e-9 * fn) << f[0].transpose();
    EXPECT_LT((r.force_on_deck + f[0]).norm(), 1e-15 * fn);
    // Stability report: ½·dt·sqrt(k/m) = ½·sqrt(n_p) at dt = Δt_k.
    EXPECT_NEAR(r.stability, 0.5 * std::sqrt(0.1), 1e-12);
}

// Velocity-Verlet drops with bounces, stick–slip and lift-off: kinetic +
// gravitational + contact elastic + dissipated energy stays at its start
// value. The trapezoidal books match the integrator's work to O(dt²) per
// contact (next test), and the error does not accumulate over the bounces:
// at dt = Δt_k (ω₀·dt = 0.32, well below the limit 2) the worst is 0.57 % of
// the drop energy, so the bound is 1 %.
TEST(DeckContactEnergy, DropTestClosesTheEnergyBooks) {
    for (double zeta : {0.0, 0.2}) {
        DeckContactParams p = baseParams();
        p.damping_ratio = zeta;
        p.friction = 0.5;
        // Four nodes dropped from 5 mm with different slide velocities.
        Nodes x0, v0;
        for (int i = 0; i < 4; ++i) {
            x0.emplace_back(0.1 * i, 0.0, 0.005 + 0.001 * i);
            v0.emplace_back(0.3 * i, -0.1 * i, -0.2);
        }
        Rig rig(x0, v0, kPenaltyStep, p);
        const double E0 = rig.energy();
        double worst = 0.0;
        std::vector<bool> touched(4, false);
        for (int n = 0; n < 40000; ++n) {  // 0.4 s: several bounces, then sliding to rest
            rig.advance();
            worst = std::max(worst, std::abs(rig.energy() - E0));
            for (std::size_t i = 0; i < 4; ++i) touched[i] = touched[i] || rig.contact.inContact(i);
        }
        for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(touched[i]) << "node " << i;
        EXPECT_GT(rig.contact.frictionDissipation(), 0.1 * E0);
        if (zeta > 0.0) {
            EXPECT_GT(rig.contact.dampingDissipation(), 0.01 * E0);
        }
        EXPECT_LT(worst, 1e-2 * E0) << "ζ = " << zeta << ": E0 = " << E0 << " J";
    }
}

TEST(DeckContactEnergy, EnergyBookErrorIsSecondOrderInTheStep) {
    // One bouncing node with damping and friction; the worst book error over
    // the run falls by about 4 per halving of dt.
    auto worstError = [](double dt) {
        DeckContactParams p = baseParams();
        p.damping_ratio = 0.2;
        p.friction = 0.5;
        Rig rig({Eigen::Vector3d(0.0, 0.0, 0.002)}, {Eigen::Vector3d(0.5, 0.0, 0.0)}, dt, p);
        const double E0 = rig.energy();
        double worst = 0.0;
        while (rig.t < 0.1) {
            rig.advance();
            worst = std::max(worst, std::abs(rig.energy() - E0));
        }
        return worst / E0;
    };
    const double e1 = worstError(kPenaltyStep), e2 = worstError(kPenaltyStep / 2.0),
                 e4 = worstError(kPenaltyStep / 4.0);
    EXPECT_GT(e1 / e2, 3.0) << e1 << " " << e2;
    EXPECT_GT(e2 / e4, 3.0) << e2 << " " << e4;
}

TEST(DeckContactValidation, RejectsInvalidParametersAndSlaveLists) {
    const Nodes x{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
    auto with = [](auto edit) {
        DeckContactParams p = baseParams();
        edit(p);
        return p;
    };
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.penalty_scale = 0; })); },
                     "penalty_scale");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.penalty_time_step = -1; })); },
                     "penalty_time_step");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.stiffening = 0.5; })); },
                     "stiffening");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.contact_thickness = 0; })); },
                     "contact_thickness");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.damping_ratio = -0.1; })); },
                     "damping_ratio");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.friction = -1; })); }, "friction");
    expectThrowsWith([&] { DeckContact({0}, x, with([](DeckContactParams& p) { p.poisson_ratio = 0.7; })); },
                     "poisson_ratio");
    expectThrowsWith([&] { DeckContact({0, 2}, x, baseParams()); }, "slave node 2 is outside");
    expectThrowsWith([&] { DeckContact({1, 0, 1}, x, baseParams()); }, "slave node 1 is listed twice");
}

}  // namespace
}  // namespace catapult::fe
