// The FE breaking pin against closed forms: one element in uniaxial tension
// (elastic slope, yield, the hardening curve, elastic unloading, damage,
// failure at ε_eq = ε_m, the removal over 100 steps with the mass kept); the
// necked pin pulled slowly (its peak load against σ_u·A of the neck, its
// energy books, the elongation at fracture under mesh refinement with and
// without the regularisation, and its independence of the mass scaling);
// the preload at rest.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "subsystems/fe/fe_pin.h"

namespace catapult::fe {
namespace {

// A cube of edge h, one element: the octant of a bar, symmetry planes x = 0
// (the "deck end", held along x), y = 0 and z = 0; the face x = h is the grip.
PinMesh cube(double h) {
    PinMesh m;
    m.nodes = {{0, 0, 0}, {h, 0, 0}, {h, h, 0}, {0, h, 0}, {0, 0, h}, {h, 0, h}, {h, h, h}, {0, h, h}};
    m.hexahedra = {{0, 1, 2, 3, 4, 5, 6, 7}};
    m.deck_end = {0, 3, 4, 7};
    m.fitting_end = {1, 2, 5, 6};
    m.symmetry_y = {0, 1, 4, 5};
    m.symmetry_z = {0, 1, 2, 3};
    m.element_layer = {0};
    m.in_neck = {1};
    m.total_length = h;
    m.section_fraction = 1.0;
    return m;
}

// Uniaxial Kirchhoff stress at axial log strain ε on the monotonic curve:
// E·ε while elastic, else τ = σ_f(ε − τ/E) (bisection).
double uniaxialTau(const ElastoPlastic& m, double eps) {
    const double E = m.params().youngs_modulus;
    if (E * eps <= m.params().yield) return E * eps;
    double lo = m.params().yield, hi = E * eps;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (m.flowStress(eps - mid / E) > mid ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(FePin, OneElementInUniaxialTension) {
    const double h = 0.01;
    FePinParams p;
    p.lateral_free_ends = true;
    p.bar_stiffness = 1e10;  // stiffer than the element (EA/h = 2 GN/m): nearly displacement-driven
    p.time_step = 1e-5;
    p.necking_time_step = 1e-5;  // one element: no necking to resolve
    p.regularisation_length = 0;
    FePin pin(p, cube(h));
    const ElastoPlastic& mat = pin.block().material();
    const double E = mat.params().youngs_modulus, eps_m = mat.params().fracture_strain;
    const double mass0 = pin.totalMass();

    // The axial force of the element at grip stretch λ = 1 + u/h: τ·h²/λ
    // (σ·A with A = h²·λ_y·λ_z, J = λ·λ_y·λ_z), times 1 − D.
    auto expected = [&](double u, bool) {
        const double lambda = 1 + u / h, eps = std::log(lambda);
        return uniaxialTau(mat, eps) * h * h / lambda;
    };
    // Slowly: the grip's stretch rate 0.5/s (the element's period is 0.1 ms).
    const double H = 1e-4, rate = 0.5 * h;
    double d = 0, worst_elastic = 0, worst_plastic = 0;
    bool yielded = false;
    double yield_strain = -1;
    auto stepTo = [&](double dn) {
        d = dn;
        pin.advance(H, d);
    };
    // Elastic, then plastic to 10 % (damage starts at 0.20 of ε_eq).
    while (pin.status().grip_displacement < std::exp(0.10) * h - h) {
        stepTo(d + rate * H);
        const double u = pin.status().grip_displacement, F = pin.status().resistance;
        const double Fx = expected(u, true);
        const double ep = pin.block().plasticStrain(0);
        if (ep == 0) {
            // Against the yield load: the start from rest rings at first.
            worst_elastic = std::max(worst_elastic, std::abs(F - Fx) / (mat.params().yield * h * h));
        } else {
            if (!yielded) yield_strain = std::log(1 + u / h);
            yielded = true;
            worst_plastic = std::max(worst_plastic, std::abs(F - Fx) / Fx);
        }
    }
    std::printf("  one element: force against the closed form, elastic %.2e (of the yield load), plastic %.2e (relative), worst\n",
                worst_elastic, worst_plastic);
    EXPECT_LT(worst_elastic, 5e-3);  // the slow pull's inertia: the element is driven at 1/1000 of its period
    EXPECT_LT(worst_plastic, 5e-3);
    EXPECT_NEAR(yield_strain, mat.params().yield / E, 2e-4);  // the first plastic step, at 5e-5 per step
    // Unloading is elastic: once the grip has turned back (10 steps), 0.15 %
    // more of strain back, dτ = E·dε in log strain, so F = τ·h²/λ falls at
    // dF/dε = (E − τ)·h²/λ; the plastic strain is kept.
    for (int i = 0; i < 10; ++i) stepTo(d - rate * H);
    const double F_top = pin.status().resistance, u_top = pin.status().grip_displacement;
    const double ep_top = pin.block().plasticStrain(0);
    for (int i = 0; i < 30; ++i) stepTo(d - rate * H);
    const double du = pin.status().grip_displacement - u_top;
    const double slope = (pin.status().resistance - F_top) / (du / (h + u_top));
    const double lambda = 1 + u_top / h, tau = F_top * lambda / (h * h);
    const double elastic_slope = (E - tau) * h * h / lambda;
    std::printf("  one element: unloading slope %.5f of (E - tau) h^2 / lambda\n", slope / elastic_slope);
    EXPECT_NEAR(slope / elastic_slope, 1.0, 2e-3);  // the secant over 0.15 % of strain
    EXPECT_EQ(pin.block().plasticStrain(0), ep_top);

    // On to failure: past the onset the force is (1 − D(ε_eq)) of the undamaged.
    double worst_damaged = 0, eq_at_failure = -1;
    long k_fail = -1, k = 0;
    while (pin.status().separation_time < 0 && k < 100000) {
        ++k;
        stepTo(d + rate * H);
        const FePinStatus& st = pin.status();
        if (st.failed_elements == 0) {
            const double u = st.grip_displacement;
            const double D = mat.damage(pin.block().equivalentStrain(0));
            if (D > 0)
                worst_damaged = std::max(worst_damaged, std::abs(st.resistance - (1 - D) * expected(u, true)) /
                                                            ((1 - D) * expected(u, true)));
        } else if (k_fail < 0) {
            k_fail = k;
            eq_at_failure = pin.block().equivalentStrain(0);
        }
    }
    ASSERT_GT(k_fail, 0);
    std::printf("  one element: damaged force against (1 - D) x closed form %.2e; failed at eq. strain %.5f (eps_m %.2f)\n",
                worst_damaged, eq_at_failure, eps_m);
    EXPECT_LT(worst_damaged, 5e-3);
    EXPECT_NEAR(eq_at_failure / eps_m, 1.0, 0.01);
    EXPECT_TRUE(pin.separated());
    EXPECT_GE(pin.status().separation_time, pin.status().first_failure_time);
    EXPECT_EQ(pin.totalMass(), mass0);  // the removed element keeps its mass
}

// Failure over 100 steps: step by step after the failure, the element's
// resistance is (1 − k/100) of its value when it failed.
TEST(FePin, FailedElementsResistanceGoesOverOneHundredSteps) {
    const double h = 0.01;
    FePinParams p;
    p.lateral_free_ends = true;
    p.bar_stiffness = 1e10;
    p.time_step = 1e-5;
    p.necking_time_step = 1e-5;
    p.regularisation_length = 0;
    FePin pin(p, cube(h));
    double d = 0;
    const double dt = pin.step();
    // Up to failure, one FE step per call.
    while (pin.status().failed_elements == 0) {
        d += 5e-3 * h * dt / 1e-4;  // as the test above: 0.5/s
        pin.advance(dt, d);
    }
    const double F0 = pin.status().resistance;  // the step it failed in (its scale set before: (1 − D)·1)
    std::vector<double> F;
    for (int k = 0; k < 120; ++k) {
        d += 5e-3 * h * dt / 1e-4;
        pin.advance(dt, d);
        F.push_back(pin.status().resistance);
    }
    // The force of step k + 1 after the failure is evaluated with the scale
    // set after step k, (1 − D_m)(1 − k/100); the strain barely moves over
    // 120 steps, so the force follows the scale.
    for (int k : {25, 50, 75, 99}) EXPECT_NEAR(F[k] / F0, 1.0 - k / 100.0, 0.01) << "step " << k;
    EXPECT_GT(F[99], 0.0);
    EXPECT_EQ(F[100], 0.0);
    EXPECT_EQ(F[119], 0.0);
}

struct PullResult {
    double peak = 0, peak_u = 0;      // largest resistance and the grip's displacement there
    double fail_u = -1, fail_force = 0;
    double separation_u = -1;
    double residual = 0, work = 0;
};

// Pulls the pin at a steady rate of the fitting until it has let go.
PullResult pullSlowly(FePin& pin, double rate, double d_max = 0.05) {
    PullResult r;
    const double H = 1e-4;
    double d = pin.status().elongation;
    while (d < d_max) {
        d += rate * H;
        pin.advance(H, d);
        const FePinStatus& s = pin.status();
        if (s.resistance > r.peak) {
            r.peak = s.resistance;
            r.peak_u = s.grip_displacement;
        }
        if (s.failed_elements > 0 && r.fail_u < 0) {
            r.fail_u = s.grip_displacement;
            r.fail_force = s.force;
        }
        if (pin.separated() && r.separation_u < 0) r.separation_u = s.grip_displacement;
        if (pin.separated() && s.force == 0.0) break;
    }
    const FePinEnergies e = pin.energies();
    r.residual = e.residual();
    r.work = e.work_in;
    return r;
}

// The default model's pin: its mesh (subsystems/fe/fe_pin.h) and material.
FePinParams defaultPin() {
    FePinParams p;  // the default steel, the integration of the model's <fe_pin>
    p.geometry.core = 2;
    p.geometry.ring = 1;
    p.geometry.along_neck = 8;
    p.geometry.along_transition = 3;
    p.geometry.along_shank = 2;
    return p;
}

TEST(FePin, NeckedPinPulledSlowlyPeaksAtTheNecksTensileLoadAndBreaks) {
    const FePinParams p = defaultPin();
    FePin pin(p);
    const double A = M_PI * std::pow(p.geometry.neck_diameter, 2) / 4;
    const double analytic = p.material.ultimate * A;  // σ_u·A of the neck
    const PullResult r = pullSlowly(pin, 0.02);
    std::printf("  pin: %d elements, step %.3g us (unscaled %.3g us), mass %.3f kg + %.1f kg added\n",
                pin.block().elementCount(), 1e6 * pin.step(), 1e6 * pin.unscaledStep(), pin.physicalMass(),
                pin.addedMass());
    std::printf("  pin: peak %.1f kN at %.2f mm (sigma_u A = %.1f kN, ratio %.4f); first failure at %.2f mm "
                "holding %.1f kN; broken through at %.2f mm; energy residual %.2e of %.0f J\n",
                r.peak / 1e3, 1e3 * r.peak_u, analytic / 1e3, r.peak / analytic, 1e3 * r.fail_u,
                r.fail_force / 1e3, 1e3 * r.separation_u, r.residual, r.work);
    EXPECT_NEAR(r.peak / analytic, 1.0, 0.05);
    ASSERT_GT(r.fail_u, 0);
    EXPECT_GT(r.fail_u, r.peak_u);  // it necks first, then breaks
    EXPECT_TRUE(pin.separated());
    EXPECT_LT(std::abs(r.residual), 1e-3 * r.work);  // measured 2.3e-4: the central difference's and the removal's
}

// Localisation: the elongation at which the first element fails depends on
// the mesh, as the strain concentrates in the neck's middle. The
// regularisation (the driving strain averaged over 5 mm) makes it a
// property of a material volume. Measured, regularised and local (ℓ = 0),
// pin elongation at first failure: meshes 112 / 144 / 462 / 896 elements
// 4.38 / 4.23 / 4.13 / 4.07 mm and 4.20 / 3.94 / 3.87 / 3.82 mm; the peak
// 190.6 / 189.9 / 188.9 / 188.4 kN and the load at failure 174.6–175.0 kN
// (local 176.9–178.8). Here the default (144) against the coarser and the
// finer: the regularised elongation moves by under 5 % per refinement and
// less at the finer step, the peak and the load at failure by under 1 %.
TEST(FePinConvergence, ElongationAtFractureUnderMeshRefinement) {
    struct Mesh {
        int core, ring, neck, transition, shank;
    };
    std::vector<PullResult> r;
    std::vector<int> elements;
    for (const Mesh& m : {Mesh{2, 1, 6, 3, 1}, Mesh{2, 1, 8, 3, 2}, Mesh{3, 2, 10, 4, 2}}) {
        FePinParams p = defaultPin();
        p.geometry.core = m.core;
        p.geometry.ring = m.ring;
        p.geometry.along_neck = m.neck;
        p.geometry.along_transition = m.transition;
        p.geometry.along_shank = m.shank;
        FePin pin(p);
        r.push_back(pullSlowly(pin, 0.05));  // quasi-static still (the mass-scaling test)
        elements.push_back(pin.block().elementCount());
        std::printf("  %d elements: peak %.2f kN, first failure at %.3f mm holding %.2f kN, broken through at %.3f mm\n",
                    elements.back(), r.back().peak / 1e3, 1e3 * r.back().fail_u, r.back().fail_force / 1e3,
                    1e3 * r.back().separation_u);
    }
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
        EXPECT_LT(std::abs(r[k + 1].fail_u / r[k].fail_u - 1), 0.05) << elements[k + 1];
        EXPECT_LT(std::abs(r[k + 1].peak / r[k].peak - 1), 0.01) << elements[k + 1];
        EXPECT_LT(std::abs(r[k + 1].fail_force / r[k].fail_force - 1), 0.01) << elements[k + 1];
    }
    EXPECT_LT(std::abs(r[2].fail_u / r[1].fail_u - 1), std::abs(r[1].fail_u / r[0].fail_u - 1));
}

// The release does not depend on the mass scaling: the tensioning at 10 µs
// against 5 µs (85 kg added instead of 341), the necking at 2 µs against 1
// µs: the peak, the elongation and the load at first failure within 1 %
// (measured 0.01 %, 0.01 % and 0.4 % at 0.02 m/s). Pulled at 0.05 m/s here,
// still quasi-static (the necked pin test pulls at 0.02), to keep it short.
TEST(FePinConvergence, MassScalingLeavesThePullAlone) {
    auto pull = [](double tensioning, double necking) {
        FePinParams p = defaultPin();
        p.time_step = tensioning;
        p.necking_time_step = necking;
        FePin pin(p);
        const PullResult r = pullSlowly(pin, 0.05);
        std::printf("  mass scaling to %.0f us then %.0f us (%.0f kg then %.1f kg added): peak %.2f kN, first failure "
                    "at %.3f mm holding %.2f kN\n",
                    1e6 * tensioning, 1e6 * necking, pin.addedMassTensioning(), pin.addedMass(), r.peak / 1e3,
                    1e3 * r.fail_u, r.fail_force / 1e3);
        return r;
    };
    const PullResult a = pull(10e-6, 2e-6), b = pull(5e-6, 2e-6), c = pull(10e-6, 1e-6);
    for (const PullResult* x : {&b, &c}) {
        EXPECT_NEAR(x->peak / a.peak, 1.0, 0.01);
        EXPECT_NEAR(x->fail_u / a.fail_u, 1.0, 0.01);
        EXPECT_NEAR(x->fail_force / a.fail_force, 1.0, 0.01);
    }
}

// Preloaded at rest to a load in its elastic range, the pin carries it with
// nothing moving, and its books start there.
TEST(FePin, PreloadComesToRestCarryingTheLoad) {
    FePin pin(defaultPin());
    const double F = 120e3;
    const double d = pin.preload(F);
    EXPECT_NEAR(pin.status().force / F, 1.0, 1e-6);
    EXPECT_NEAR(pin.status().resistance / F, 1.0, 1e-4);
    // 120 kN is below the neck's yield load (141 kN): only the stress
    // concentration where the transition meets the neck yields, a little.
    EXPECT_LT(pin.status().max_plastic_strain, 1e-4);
    EXPECT_GT(d, F / pin.params().bar_stiffness);    // the bar's stretch and the pin's
    // Held there it stays: the force after 10 ms is the preload's.
    for (int k = 0; k < 100; ++k) pin.advance(1e-4, d);
    EXPECT_NEAR(pin.status().force / F, 1.0, 1e-4);
    EXPECT_LT(std::abs(pin.energies().residual()), 1e-6 * pin.energies().work_in + 1e-9);
}

}  // namespace
}  // namespace catapult::fe
