// Unit tests of the lumped holdback release element (subsystems/release_element.h)
// against the header's laws, evaluated by hand here:
//   neck   σ = E·(ε − ε_p) while σ < σ_y + H·ε_p, capped at σ_u;
//   series d = L_n·ε + F/k_bar;  F = σ·A_n;
//   fracture at ε_m, F = (1 − D)·F_intact, D = (t − t_f)/t_removal;
//   tension only.
// On monotonic loading from a virgin bar the neck follows
//   σ(ε) = E·(σ_y + H·ε)/(E + H)   for ε ≥ σ_y/E (below the cap),
// from σ = σ_y + H·ε_p and ε = ε_p + σ/E.
// The calibrated mode (rows of a backbone F_b(u) and fracture elongations
// u_f(ε_m)) against a hand-made backbone: the series law d = u + F/k_bar on
// each straight piece, elastic unloading from u_max with the initial slope,
// fracture at the interpolated u_f, tension only, the same removal.
#include "subsystems/release_element.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace catapult {
namespace {

// Defaults of ReleaseElementParams, restated so the expectations stand alone.
constexpr double A = 3.14159e-4;   // m²
constexpr double Ln = 0.025;       // m
constexpr double E = 205e9;        // Pa
constexpr double SY = 450e6;       // Pa
constexpr double SU = 585e6;       // Pa
constexpr double H = 450e6;        // Pa
constexpr double EM = 0.30;        // ε_m
constexpr double KBAR = 1.0e8;     // N/m
constexpr double TR = 1.0e-3;      // s

// The laws are a handful of products and one linear solve: 1e-9 relative
// covers any equivalent operation order (or an iterative solve converged to
// 1e-12) and is far below the ≈ 5e-4 difference between hardening H on ε_p
// (the header) and H on total strain, which it must tell apart.
double tol(double expected) { return 1e-9 * std::abs(expected) + 1e-12; }

// Elastic series law from a virgin bar: F = A·E·(d/L_n)/(1 + A·E/(k_bar·L_n)).
double elasticForce(double d) { return A * E * (d / Ln) / (1.0 + A * E / (KBAR * Ln)); }

// Monotonic neck stress by hand.
double handMonotonicStress(double eps, double sy = SY, double su = SU) {
    if (eps <= sy / E) return E * eps;
    return std::min(E * (sy + H * eps) / (E + H), su);
}

// Elongation d that puts the neck at strain ε on monotonic loading.
double handElongation(double eps, double sy = SY, double su = SU) {
    return Ln * eps + handMonotonicStress(eps, sy, su) * A / KBAR;
}

TEST(ReleaseElement, ElasticRangeFollowsSeriesNeckAndBarLaw) {
    const ReleaseElement el{ReleaseElementParams{}};
    const ReleaseElementHistory virgin;
    for (double d : {1.0e-4, 5.0e-4, 1.2e-3}) {
        const ReleaseElementState s = el.evaluate(d, 0.0, virgin);
        const double F = elasticForce(d);
        EXPECT_NEAR(s.force, F, tol(F)) << "d = " << d;
        // Neck: σ/ε = E (no plastic strain yet).
        EXPECT_NEAR(s.force / A / s.strain, E, tol(E)) << "d = " << d;
        EXPECT_EQ(s.plastic_strain, 0.0) << "d = " << d;
        EXPECT_EQ(s.damage, 0.0) << "d = " << d;
        // Stored energy in neck and bar: F²·L_n/(2·A·E) + F²/(2·k_bar).
        const double U = F * F * Ln / (2.0 * A * E) + F * F / (2.0 * KBAR);
        EXPECT_NEAR(s.elastic_energy, U, tol(U)) << "d = " << d;
    }
}

TEST(ReleaseElement, FirstYieldAtYieldStress) {
    const ReleaseElement el{ReleaseElementParams{}};
    const ReleaseElementHistory virgin;
    // d at first yield: L_n·σ_y/E + σ_y·A/k_bar ≈ 1.4686e-3 m.
    const double dy = Ln * SY / E + SY * A / KBAR;
    const ReleaseElementState s = el.evaluate(dy, 0.0, virgin);
    EXPECT_NEAR(s.force, SY * A, tol(SY * A));  // ≈ 141.4 kN
    EXPECT_NEAR(s.strain, SY / E, tol(SY / E));
    EXPECT_NEAR(s.plastic_strain, 0.0, 1e-12);  // just at yield, no plastic flow
    // 1 % further the neck flows: plastic strain appears and the force falls
    // short of the elastic extrapolation.
    const ReleaseElementState p = el.evaluate(1.01 * dy, 0.0, virgin);
    EXPECT_GT(p.plastic_strain, 0.0);
    EXPECT_LT(p.force, elasticForce(1.01 * dy));
    EXPECT_GT(p.force, SY * A);
}

TEST(ReleaseElement, MonotonicStressFollowsBilinearHardeningAndCap) {
    const ReleaseElement el{ReleaseElementParams{}};
    EXPECT_NEAR(el.monotonicStress(1.0e-3), E * 1.0e-3, tol(E * 1.0e-3));  // elastic
    EXPECT_NEAR(el.monotonicStress(SY / E), SY, tol(SY));                  // first yield
    for (double eps : {0.01, 0.1, 0.2, 0.3}) {
        const double sig = E * (SY + H * eps) / (E + H);
        EXPECT_NEAR(el.monotonicStress(eps), sig, tol(sig)) << "eps = " << eps;
    }
    // At ε_m = 0.3: (450 + 135)/(1 + 450/205000) MPa ≈ 583.72 MPa, just under σ_u.
    EXPECT_NEAR(el.monotonicStress(0.3), 583.718e6, 1e4);  // 6-digit hand arithmetic
    // The cap is reached at ε = (σ_u·(1 + H/E) − σ_y)/H ≈ 0.3029; beyond, σ = σ_u.
    EXPECT_NEAR(el.monotonicStress(0.31), SU, tol(SU));
    EXPECT_NEAR(el.monotonicStress(0.5), SU, tol(SU));
}

TEST(ReleaseElement, HardeningSlopeOnMonotonicLoadingIsTangentModulus) {
    const ReleaseElement el{ReleaseElementParams{}};
    const ReleaseElementHistory virgin;
    // Loading from a virgin bar straight into the plastic range.
    const ReleaseElementState a = el.evaluate(handElongation(0.10), 0.0, virgin);
    const ReleaseElementState b = el.evaluate(handElongation(0.15), 0.0, virgin);
    EXPECT_NEAR(a.strain, 0.10, tol(0.10));
    EXPECT_NEAR(b.strain, 0.15, tol(0.15));
    const double sa = handMonotonicStress(0.10), sb = handMonotonicStress(0.15);
    EXPECT_NEAR(a.force, sa * A, tol(sa * A));
    EXPECT_NEAR(b.force, sb * A, tol(sb * A));
    // dσ/dε = E·H/(E + H) ≈ 449.0 MPa. Difference of two 1e-9-accurate forces
    // over Δε = 0.05 amplifies the error by σ/Δσ ≈ 20: 1e-7 relative.
    const double Et = E * H / (E + H);
    EXPECT_NEAR((b.force - a.force) / A / (b.strain - a.strain), Et, 1e-7 * Et);
    // Plastic strain on the monotonic curve: ε − σ/E.
    EXPECT_NEAR(a.plastic_strain, 0.10 - sa / E, tol(0.10));
}

TEST(ReleaseElement, StepwiseLoadingMatchesOneStepLoading) {
    // Linear isotropic hardening in 1-D: committing many small steps gives the
    // same state as one big step from the virgin bar.
    const ReleaseElement el{ReleaseElementParams{}};
    ReleaseElementHistory h;
    const double d_end = handElongation(0.2);
    const int n = 200;
    ReleaseElementState s;
    for (int i = 1; i <= n; ++i) {
        s = el.evaluate(d_end * i / n, 1e-4 * i, h);
        h = el.commit(h, s, 1e-4 * i);
    }
    const double sig = handMonotonicStress(0.2);
    EXPECT_NEAR(s.strain, 0.2, tol(0.2));
    EXPECT_NEAR(s.force, sig * A, tol(sig * A));
    EXPECT_NEAR(h.plastic_strain, 0.2 - sig / E, tol(0.2));
    EXPECT_NEAR(h.max_strain, 0.2, tol(0.2));
    EXPECT_LT(h.failure_time, 0.0);
}

TEST(ReleaseElement, StressIsCappedAtUltimateStrength) {
    ReleaseElementParams p;
    p.ultimate = 500e6;  // cap reached at ε ≈ 0.1136, well before ε_m
    const ReleaseElement el{p};
    const ReleaseElementHistory virgin;
    const double eps = 0.2;
    const double d = Ln * eps + 500e6 * A / KBAR;
    const ReleaseElementState s = el.evaluate(d, 0.0, virgin);
    EXPECT_NEAR(s.force, 500e6 * A, tol(500e6 * A));
    EXPECT_NEAR(s.strain, eps, tol(eps));
    EXPECT_NEAR(el.monotonicStress(0.2), 500e6, tol(500e6));
    EXPECT_NEAR(el.monotonicStress(0.05), handMonotonicStress(0.05, SY, 500e6),
                tol(handMonotonicStress(0.05, SY, 500e6)));
}

TEST(ReleaseElement, FractureForceIsMonotonicStressAtFractureStrainTimesArea) {
    const ReleaseElement el{ReleaseElementParams{}};
    const double Ff = E * (SY + H * EM) / (E + H) * A;  // ≈ 183.38 kN
    EXPECT_NEAR(el.fractureForce(), Ff, tol(Ff));
    EXPECT_NEAR(Ff, 183.38e3, 20.0);  // hand arithmetic to 5 digits; parameters.md: near 180 kN
}

TEST(ReleaseElement, FractureElongationSatisfiesSeriesLaw) {
    const ReleaseElement el{ReleaseElementParams{}};
    // d_f = L_n·ε_m + σ(ε_m)·A/k_bar ≈ 7.5e-3 + 1.834e-3 m.
    const double df = Ln * EM + E * (SY + H * EM) / (E + H) * A / KBAR;
    EXPECT_NEAR(el.fractureElongation(), df, tol(df));
    // And evaluating there puts the neck at ε_m with the fracture force.
    const ReleaseElementState s = el.evaluate(df, 0.0, ReleaseElementHistory{});
    EXPECT_NEAR(s.strain, EM, tol(EM));
    EXPECT_NEAR(s.force, el.fractureForce(), tol(el.fractureForce()));
}

TEST(ReleaseElement, FractureIsCommittedAtFirstStepReachingFractureStrain) {
    const ReleaseElement el{ReleaseElementParams{}};
    const double df = Ln * EM + E * (SY + H * EM) / (E + H) * A / KBAR;
    // Grid chosen so no step lands on d_f: step 1000 ends ≈ half a step short
    // of ε_m (Δε ≈ 3.5e-4 per step in the plastic range), step 1001 past it.
    const double dd = df / 1000.5;
    const double dt = 1.0e-5;
    ReleaseElementHistory h;
    int failed_at = -1;
    double d_fail = 0.0, F_fail = 0.0;
    for (int i = 1; i <= 1100 && failed_at < 0; ++i) {
        const double d = i * dd, t = i * dt;
        const ReleaseElementState s = el.evaluate(d, t, h);
        // The evaluation in the failing step is still intact (t_f not yet committed).
        EXPECT_EQ(s.damage, 0.0) << "step " << i;
        h = el.commit(h, s, t);
        if (i <= 1000) {
            ASSERT_LT(h.failure_time, 0.0) << "failed early at step " << i << ", strain " << s.strain;
        }
        if (h.failure_time >= 0.0) {
            failed_at = i;
            d_fail = d;
            F_fail = s.force;
        }
    }
    ASSERT_EQ(failed_at, 1001);
    EXPECT_EQ(h.failure_time, 1001 * dt);
    // The intact force at the failing step sits on the monotonic curve just past ε_m.
    const double eps_fail = (d_fail - A * E * SY / ((E + H) * KBAR)) /
                            (Ln + A * E * H / ((E + H) * KBAR));
    ASSERT_GT(eps_fail, EM);
    const double F_intact = E * (SY + H * eps_fail) / (E + H) * A;
    EXPECT_NEAR(F_fail, F_intact, tol(F_intact));

    // Resistance goes linearly over t_removal: F = (1 − D)·F_intact, d held.
    const double tf = h.failure_time;
    for (double frac : {0.0, 0.25, 0.5, 0.75}) {
        const ReleaseElementState s = el.evaluate(d_fail, tf + frac * TR, h);
        EXPECT_NEAR(s.damage, frac, 1e-9) << "D at t_f + " << frac << "·t_removal";
        EXPECT_NEAR(s.force, (1.0 - frac) * F_intact, tol(F_intact))
            << "at t_f + " << frac << "·t_removal";
    }
    // Gone after t_removal, and stays gone whatever the elongation does.
    for (double t : {tf + TR, tf + 2.0 * TR, tf + 1.0}) {
        for (double d : {d_fail, 2.0 * d_fail, 0.5 * d_fail}) {
            const ReleaseElementState s = el.evaluate(d, t, h);
            EXPECT_EQ(s.force, 0.0) << "t − t_f = " << t - tf << ", d = " << d;
            EXPECT_NEAR(s.damage, 1.0, 1e-12);
        }
    }
    // Further commits keep the first failure time.
    const ReleaseElementState later = el.evaluate(d_fail, tf + 0.5 * TR, h);
    const ReleaseElementHistory h2 = el.commit(h, later, tf + 0.5 * TR);
    EXPECT_EQ(h2.failure_time, tf);
}

TEST(ReleaseElement, FractureExactlyAtFractureStrain) {
    // The launch driver ends a step where ε − ε_m = 0 (witness function); the
    // commit there must register the failure, one just short of it must not.
    const ReleaseElement el{ReleaseElementParams{}};
    const ReleaseElementHistory virgin;
    const double df = Ln * EM + E * (SY + H * EM) / (E + H) * A / KBAR;
    // 1e-6 relative short of d_f is ≈ 3.5e-7 in strain (1.2e-6 of ε_m): not
    // reached, even allowing the witness's event tolerance below ε_m.
    const ReleaseElementState below = el.evaluate(df * (1.0 - 1e-6), 0.3, virgin);
    ASSERT_LT(below.strain, EM);
    EXPECT_LT(el.commit(virgin, below, 0.3).failure_time, 0.0);
    // A hair (1e-12 relative) past d_f: the strain has reached ε_m.
    const ReleaseElementState at = el.evaluate(df * (1.0 + 1e-12), 0.3, virgin);
    ASSERT_GE(at.strain, EM);
    EXPECT_EQ(el.commit(virgin, at, 0.3).failure_time, 0.3);
}

TEST(ReleaseElement, UnloadingFromPlasticRangeIsElasticWithYoungsModulus) {
    const ReleaseElement el{ReleaseElementParams{}};
    // Load monotonically to ε₁ = 0.05, commit.
    const double eps1 = 0.05;
    const double sig1 = E * (SY + H * eps1) / (E + H);
    const double d1 = Ln * eps1 + sig1 * A / KBAR;
    const double ep = eps1 - sig1 / E;  // plastic strain left in the neck
    ReleaseElementHistory h;
    const ReleaseElementState s1 = el.evaluate(d1, 0.1, h);
    h = el.commit(h, s1, 0.1);
    EXPECT_NEAR(h.plastic_strain, ep, tol(eps1));
    // Unload by 0.5 mm: elastic, F = A·E·(d/L_n − ε_p)/(1 + A·E/(k_bar·L_n)).
    const double d2 = d1 - 0.5e-3;
    const ReleaseElementState s2 = el.evaluate(d2, 0.2, h);
    const double F2 = A * E * (d2 / Ln - ep) / (1.0 + A * E / (KBAR * Ln));
    EXPECT_NEAR(s2.force, F2, tol(sig1 * A));
    EXPECT_NEAR(s2.plastic_strain, ep, tol(eps1));
    // The force drops by A·E·Δε of the neck. Δε ≈ 2.3e-4 from strains of 0.05:
    // the difference loses ≈ 200× of the 1e-9 relative accuracy.
    const double dF = s1.force - s2.force;
    EXPECT_NEAR(dF, A * E * (s1.strain - s2.strain), 1e-6 * dF);
    // Reloading to d1 returns to the same point (no new plastic flow below it).
    const ReleaseElementState s3 = el.evaluate(d1, 0.3, h);
    EXPECT_NEAR(s3.force, s1.force, tol(s1.force));
    EXPECT_NEAR(s3.plastic_strain, ep, tol(eps1));
}

TEST(ReleaseElement, SlackHoldbackCarriesNothing) {
    const ReleaseElement el{ReleaseElementParams{}};
    const ReleaseElementHistory virgin;
    for (double d : {-1.0e-3, -1.0e-6}) {
        const ReleaseElementState s = el.evaluate(d, 0.0, virgin);
        EXPECT_EQ(s.force, 0.0) << "d = " << d;
        EXPECT_EQ(s.elastic_energy, 0.0) << "d = " << d;
    }
    EXPECT_EQ(el.evaluate(0.0, 0.0, virgin).force, 0.0);
    // A permanently stretched neck goes slack once d < L_n·ε_p (tension only).
    const double eps1 = 0.05;
    const double d1 = Ln * eps1 + E * (SY + H * eps1) / (E + H) * A / KBAR;
    ReleaseElementHistory h = el.commit(virgin, el.evaluate(d1, 0.1, virgin), 0.1);
    ASSERT_GT(h.plastic_strain, 0.04);
    const ReleaseElementState s = el.evaluate(0.5 * Ln * h.plastic_strain, 0.2, h);
    EXPECT_EQ(s.force, 0.0);
}

// --- Calibrated mode -------------------------------------------------------
//
// The backbone (0, 0), (0.5 mm, 100 kN), (2.5 mm, 140 kN): initial slope
// k_0 = 200 kN/mm, then s = 20 kN/mm (and on past the last row); the bar
// k_bar = 100 kN/mm. Fracture rows ε_m 0.2 → u_f 1.0 mm, 0.4 → 2.0 mm, so at
// ε_m = 0.3 the pin breaks at u_f = 1.5 mm under F_b = 100 + 20·1.0 = 120 kN.
constexpr double K0 = 2.0e8, S1 = 2.0e7;  // N/m

ReleaseElementParams calibratedParams(double eps_m = 0.3) {
    ReleaseElementParams p;
    p.pull_elongation = {0.0, 0.5e-3, 2.5e-3};
    p.pull_force = {0.0, 100e3, 140e3};
    p.fracture_strain_row = {0.2, 0.4};
    p.fracture_elongation_row = {1.0e-3, 2.0e-3};
    p.fracture_strain = eps_m;
    return p;
}

// The series law on the hardening segment, by hand:
// d = u + (100 kN + S1·(u − 0.5 mm))/k_bar  ⇒  u = (d − (100 kN − S1·0.5 mm)/k_bar)/(1 + S1/k_bar).
double handSegmentU(double d) { return (d - (100e3 - S1 * 0.5e-3) / KBAR) / (1.0 + S1 / KBAR); }
double handSegmentF(double u) { return 100e3 + S1 * (u - 0.5e-3); }

TEST(CalibratedReleaseElement, ElasticPieceIsTheSeriesOfTheInitialSlopeAndTheBar) {
    const ReleaseElement el{calibratedParams()};
    ASSERT_TRUE(el.calibrated());
    for (double d : {0.3e-3, 0.9e-3, 1.4e-3}) {  // up to the first row's d = 0.5 mm + 1 mm
        const ReleaseElementState s = el.evaluate(d, 0.0, {});
        const double F = K0 * d / (1.0 + K0 / KBAR);  // d = F/k_0 + F/k_bar
        EXPECT_NEAR(s.force, F, tol(F)) << "d = " << d;
        EXPECT_NEAR(s.elongation, F / K0, tol(F / K0)) << "d = " << d;
        EXPECT_NEAR(s.strain, F / K0 / Ln, tol(F / K0 / Ln)) << "strain is u/L_n";
        const double U = 0.5 * F * F / KBAR + 0.5 * F * F / K0;
        EXPECT_NEAR(s.elastic_energy, U, tol(U));
    }
}

TEST(CalibratedReleaseElement, HardeningPieceSolvesTheSeriesLawExactly) {
    const ReleaseElement el{calibratedParams(0.4)};  // u_f = 2 mm: no fracture in the way
    for (double d : {1.6e-3, 2.5e-3, 3.1e-3}) {
        const ReleaseElementState s = el.evaluate(d, 0.0, {});
        const double u = handSegmentU(d);
        EXPECT_NEAR(s.elongation, u, tol(u)) << "d = " << d;
        EXPECT_NEAR(s.force, handSegmentF(u), tol(handSegmentF(u))) << "d = " << d;
        EXPECT_NEAR(s.elongation + s.force / KBAR, d, tol(d)) << "the series law holds";
    }
    // d = 2.5 mm: 1.2·u = 1.6 mm, u = 4/3 mm, F = 116.67 kN (hand arithmetic).
    EXPECT_NEAR(el.evaluate(2.5e-3, 0.0, {}).force, 116666.6667, 1e-3);
    // Past the last row the last segment goes on: at d = 5 mm, u = 3.5/1.2 mm.
    const ReleaseElementState far = el.evaluate(5.0e-3, 0.0, {});
    EXPECT_NEAR(far.elongation, handSegmentU(5.0e-3), tol(5e-3));
    EXPECT_GT(far.elongation, 2.5e-3);
}

TEST(CalibratedReleaseElement, UnloadsAndReloadsElasticallyWithTheInitialSlopeFromTheLargestElongation) {
    const ReleaseElement el{calibratedParams(0.4)};
    ReleaseElementHistory h;
    const double d1 = 2.5e-3;
    const ReleaseElementState s1 = el.evaluate(d1, 0.1, h);
    h = el.commit(h, s1, 0.1);
    const double u_max = 4.0e-3 / 3.0, F_top = handSegmentF(u_max);
    EXPECT_NEAR(h.max_elongation, u_max, tol(u_max));
    const double u_p = u_max - F_top / K0;  // the set: 0.75 mm
    EXPECT_NEAR(u_p, 0.75e-3, 1e-12);
    // d = 1.5 mm: d = u + K0·(u − u_p)/k_bar ⇒ u = (d + 2·u_p)/3 = 1 mm, F = 50 kN.
    const ReleaseElementState s2 = el.evaluate(1.5e-3, 0.2, h);
    EXPECT_NEAR(s2.elongation, 1.0e-3, tol(1e-3));
    EXPECT_NEAR(s2.force, 50e3, tol(50e3));
    EXPECT_NEAR(s2.plastic_strain, u_p / Ln, tol(u_p / Ln));
    EXPECT_NEAR(s2.elastic_energy, 0.5 * 50e3 * 50e3 * (1 / KBAR + 1 / K0), tol(1.0));
    // Reloading to d1 comes back to the same point, beyond it the backbone again.
    EXPECT_NEAR(el.evaluate(d1, 0.3, h).force, s1.force, tol(s1.force));
    const double u3 = handSegmentU(3.0e-3);  // 1.75 mm, 125 kN
    EXPECT_NEAR(el.evaluate(3.0e-3, 0.3, h).force, handSegmentF(u3), tol(handSegmentF(u3)));
    // A committed unloading does not lower u_max.
    EXPECT_NEAR(el.commit(h, s2, 0.2).max_elongation, u_max, tol(u_max));
}

TEST(CalibratedReleaseElement, TensionOnly) {
    const ReleaseElement el{calibratedParams(0.4)};
    for (double d : {-1.0e-3, -1.0e-9, 0.0}) {
        const ReleaseElementState s = el.evaluate(d, 0.0, {});
        EXPECT_EQ(s.force, 0.0) << "d = " << d;
        EXPECT_EQ(s.elastic_energy, 0.0) << "d = " << d;
    }
    // Stretched to u_max = 4/3 mm the pin keeps its 0.75 mm set: shorter, the holdback is slack.
    ReleaseElementHistory h = el.commit({}, el.evaluate(2.5e-3, 0.1, {}), 0.1);
    for (double d : {0.74e-3, 0.5e-3, -1e-3}) {
        const ReleaseElementState s = el.evaluate(d, 0.2, h);
        EXPECT_EQ(s.force, 0.0) << "d = " << d;
        EXPECT_NEAR(s.elongation, 0.75e-3, 1e-12) << "the pin keeps its set";
    }
    EXPECT_GT(el.evaluate(0.76e-3, 0.2, h).force, 0.0);
}

TEST(CalibratedReleaseElement, FracturesAtTheElongationInterpolatedInTheFractureRows) {
    const ReleaseElement el{calibratedParams(0.3)};
    // u_f(0.3) = 1.0 + (2.0 − 1.0)·(0.3 − 0.2)/(0.4 − 0.2) = 1.5 mm, F_f = 120 kN,
    // d_f = 1.5 mm + 120 kN/k_bar = 2.7 mm.
    EXPECT_NEAR(el.fracturePinElongation(), 1.5e-3, tol(1.5e-3));
    EXPECT_NEAR(el.fractureForce(), 120e3, tol(120e3));
    EXPECT_NEAR(el.fractureElongation(), 2.7e-3, tol(2.7e-3));
    EXPECT_NEAR(el.peakForce(), 120e3, tol(120e3));  // still rising at u_f
    EXPECT_NEAR(el.peakElongation(), el.fractureElongation(), tol(2.7e-3));
    EXPECT_NEAR(el.monotonicStress(1.5e-3 / Ln), 120e3 / A, tol(120e3 / A));
    // The margin (u − u_f)/u_f·ε_m: −ε_m unloaded, 0 at d_f.
    EXPECT_NEAR(el.evaluate(0.0, 0.0, {}).fracture_margin, -0.3, 1e-12);
    const ReleaseElementState at = el.evaluate(2.7e-3, 0.0, {});
    EXPECT_NEAR(at.fracture_margin, 0.0, 1e-12);
    EXPECT_NEAR(at.force, 120e3, tol(120e3));
    // Just short of d_f (1e-6 relative) it holds, a hair past it breaks.
    EXPECT_LT(el.commit({}, el.evaluate(2.7e-3 * (1 - 1e-6), 0.3, {}), 0.3).failure_time, 0.0);
    EXPECT_EQ(el.commit({}, el.evaluate(2.7e-3 * (1 + 1e-12), 0.3, {}), 0.3).failure_time, 0.3);
    // Each row's own ε_m gives its own u_f; a single row serves that ε_m only.
    EXPECT_NEAR(ReleaseElement{calibratedParams(0.2)}.fracturePinElongation(), 1.0e-3, tol(1e-3));
    EXPECT_NEAR(ReleaseElement{calibratedParams(0.4)}.fracturePinElongation(), 2.0e-3, tol(2e-3));
    ReleaseElementParams one = calibratedParams(0.25);
    one.fracture_strain_row = {0.25};
    one.fracture_elongation_row = {1.2e-3};
    EXPECT_NEAR(ReleaseElement{one}.fracturePinElongation(), 1.2e-3, tol(1.2e-3));
}

TEST(CalibratedReleaseElement, BrokenElementLetsGoOverTheRemovalTime) {
    const ReleaseElement el{calibratedParams(0.3)};
    ReleaseElementHistory h;
    const double dd = 2.7e-3 / 100.5;  // step 101 passes d_f
    int failed_at = -1;
    double d_fail = 0, F_fail = 0;
    for (int i = 1; i <= 120 && failed_at < 0; ++i) {
        const ReleaseElementState s = el.evaluate(i * dd, i * 1e-4, h);
        EXPECT_EQ(s.damage, 0.0);
        h = el.commit(h, s, i * 1e-4);
        if (h.failure_time >= 0) failed_at = i, d_fail = i * dd, F_fail = s.force;
    }
    ASSERT_EQ(failed_at, 101);
    EXPECT_NEAR(F_fail, handSegmentF(handSegmentU(d_fail)), tol(F_fail));
    const double tf = h.failure_time;
    for (double frac : {0.0, 0.25, 0.5, 0.75}) {
        const ReleaseElementState s = el.evaluate(d_fail, tf + frac * TR, h);
        EXPECT_NEAR(s.damage, frac, 1e-9);
        EXPECT_NEAR(s.force, (1 - frac) * F_fail, tol(F_fail)) << frac;
    }
    for (double d : {0.5 * d_fail, d_fail, 2 * d_fail}) EXPECT_EQ(el.evaluate(d, tf + TR, h).force, 0.0);
}

TEST(CalibratedReleaseElement, FallingBackboneShallowerThanTheBarIsFollowedAndSteeperIsRefused) {
    ReleaseElementParams p = calibratedParams(0.3);
    p.pull_force = {0.0, 100e3, 60e3};  // after the peak at 0.5 mm: −20 kN/mm, the bar 100 kN/mm
    p.fracture_elongation_row = {1.0e-3, 2.0e-3};
    const ReleaseElement el{p};
    // d = u + (100 kN − 20 kN/mm·(u − 0.5 mm))/k_bar ⇒ 0.8·u = d − 1.1 mm.
    for (double d : {1.6e-3, 2.3e-3}) {
        const double u = (d - 1.1e-3) / 0.8;
        const ReleaseElementState s = el.evaluate(d, 0, {});
        EXPECT_NEAR(s.elongation, u, tol(u)) << d;
        EXPECT_NEAR(s.force, 100e3 - 2e7 * (u - 0.5e-3), tol(1e5)) << d;
    }
    EXPECT_NEAR(el.peakForce(), 100e3, tol(1e5));  // the peak comes before the fracture
    EXPECT_NEAR(el.peakElongation(), 0.5e-3 + 100e3 / KBAR, tol(1.5e-3));
    EXPECT_NEAR(el.fractureForce(), 80e3, tol(8e4));
    // −125 kN/mm, steeper than the bar's 100 kN/mm: d = u + F/k_bar would fold back.
    p.pull_elongation = {0.0, 0.5e-3, 0.9e-3};
    p.pull_force = {0.0, 100e3, 50e3};
    try {
        ReleaseElement bad{p};
        FAIL() << "a backbone falling faster than the bar was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("snap through"), std::string::npos) << e.what();
    }
}

TEST(CalibratedReleaseElement, RefusesAFractureStrainOutsideItsRowsAndBadRows) {
    auto refused = [](const ReleaseElementParams& p, const std::string& mention) {
        try {
            ReleaseElement el{p};
            ADD_FAILURE() << "accepted; expected an error mentioning '" << mention << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
        }
    };
    refused(calibratedParams(0.45), "outside the fracture rows");
    refused(calibratedParams(0.15), "outside the fracture rows");
    ReleaseElementParams p = calibratedParams();
    p.pull_elongation = {1e-4, 0.5e-3, 2.5e-3};
    refused(p, "first pull row");
    p = calibratedParams();
    p.pull_elongation = {0.0, 0.5e-3, 0.5e-3};
    refused(p, "is not >");
    p = calibratedParams();
    p.fracture_strain_row.clear();
    p.fracture_elongation_row.clear();
    refused(p, "fracture row");
    p = calibratedParams();
    p.pull_elongation.clear();
    p.pull_force.clear();
    refused(p, "pull rows");
}

TEST(CalibratedReleaseElement, WithoutRowsTheBilinearLawIsUnchanged) {
    const ReleaseElement el{ReleaseElementParams{}};
    EXPECT_FALSE(el.calibrated());
    const double d = handElongation(0.2);
    const ReleaseElementState s = el.evaluate(d, 0.0, {});
    EXPECT_NEAR(s.fracture_margin, 0.2 - EM, tol(EM));
    EXPECT_NEAR(s.elongation, Ln * 0.2, tol(Ln * 0.2));
    EXPECT_NEAR(el.peakForce(), el.fractureForce(), tol(el.fractureForce()));
    EXPECT_NEAR(el.fracturePinElongation(), EM * Ln, tol(EM * Ln));
}

}  // namespace
}  // namespace catapult
