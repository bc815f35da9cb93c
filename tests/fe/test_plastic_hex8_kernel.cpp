// Tests of the SIMD kernels of the pin's elastic–plastic block
// (subsystems/fe/plastic_hex8_kernel.h) on every target the processor runs,
// against the block's scalar path on Eigen (computeForcesScalar: the
// material's own kirchhoffStress and equivalentLogStrain): a loading well
// into the plastic range, with and without the viscous stress, through
// elements of every lane and a last group of fewer than eight; rotated
// uniaxial stretches (two equal principal values, which the kernel's Jacobi
// rotations must take); scaled and eliminated elements; the elements left to
// the scalar path (an elastic stretch beyond the series, an inversion); and
// the kernels' own logarithm and exponential against the C library.
#include "subsystems/fe/kernels.h"
#include "subsystems/fe/plastic_hex8.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include "tests/fe/box_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using test_meshes::boxMesh;
using test_meshes::distort;
using test_meshes::Mesh;
using test_meshes::Nodes;
using test_meshes::wobble;
using test_support::forEachSimdTarget;
using test_support::maxNorm;
using test_support::zeros;

constexpr double kH = 0.002;  // element size, m (the pin's)

ElastoPlastic steel() { return ElastoPlastic(ElastoPlasticParams{}); }

// 5 × 3 × 2 = 30 distorted elements: three groups of 8 and one of 6.
Mesh pinBlock() {
    Mesh m = boxMesh(5, 3, 2, Vector3d(5 * kH, 3 * kH, 2 * kH));
    distort(m, 0.1 * kH, false);
    return m;
}

// Stretch e along x with lateral contraction and a shear, plus node noise
// (hourglass modes), as bench_fe's pin.
Nodes stretched(const Mesh& m, double e, double noise) {
    Nodes x;
    for (std::size_t i = 0; i < m.X.size(); ++i) {
        const Vector3d& X = m.X[i];
        Vector3d y((1 + e) * X.x() + 0.2 * e * X.y(), (1 - 0.5 * e) * X.y(), (1 - 0.5 * e) * X.z());
        x.push_back(y + noise * kH * wobble(static_cast<int>(i) + 7));
    }
    return x;
}

Nodes velocities(std::size_t n) {
    Nodes v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(Vector3d(std::sin(0.7 * i), std::cos(0.3 * i), std::sin(1.9 * i)));
    return v;
}

// The largest differences between a block run on its kernels and one run on
// its scalar path, relative to the scalar path's scale of each quantity.
struct Differences {
    double force = 0, energy = 0, hourglass = 0, stress = 0, history = 0, plastic = 0, equivalent = 0;
};

void compare(const PlasticHex8Block& kernel, const PlasticHex8Block& scalar, const PlasticForceResult& rk,
             const PlasticForceResult& rs, const Nodes& fk, const Nodes& fs, Differences& d, bool uniform = false) {
    double df = 0;
    for (std::size_t i = 0; i < fk.size(); ++i) df = std::max(df, (fk[i] - fs[i]).norm());
    d.force = std::max(d.force, df / maxNorm(fs));
    d.energy = std::max(d.energy, std::abs(rk.elastic_energy - rs.elastic_energy) / std::abs(rs.elastic_energy));
    EXPECT_NEAR(rk.min_det_F, rs.min_det_F, 1e-14);
    EXPECT_NEAR(rk.max_equivalent_strain, rs.max_equivalent_strain, 1e-14);
    // A uniform strain has no hourglass energy but round-off, and every
    // element is the largest and the smallest.
    if (!uniform) {
        d.hourglass = std::max(d.hourglass, std::abs(rk.hourglass_energy - rs.hourglass_energy) / rs.hourglass_energy);
        EXPECT_EQ(rk.min_det_F_element, rs.min_det_F_element);
        EXPECT_EQ(rk.max_equivalent_strain_element, rs.max_equivalent_strain_element);
    }
    double sigma_scale = 0;
    for (int e = 0; e < scalar.elementCount(); ++e) sigma_scale = std::max(sigma_scale, scalar.cauchyStress(e).norm());
    for (int e = 0; e < scalar.elementCount(); ++e) {
        d.stress = std::max(d.stress, (kernel.cauchyStress(e) - scalar.cauchyStress(e)).norm() / sigma_scale);
        d.history = std::max(d.history, (kernel.history(e).Cp_inv - scalar.history(e).Cp_inv).norm());
        d.plastic = std::max(d.plastic, std::abs(kernel.plasticStrain(e) - scalar.plasticStrain(e)));
        d.equivalent = std::max(d.equivalent, std::abs(kernel.equivalentStrain(e) - scalar.equivalentStrain(e)));
    }
}

// Bounds of the comparison: the kernels' ln, exp and principal values agree
// with the library's to a few ulp, and the radial return converges to
// |g| ≤ 1e-13·q in both. Measured through the 40 states of the loading (the
// largest over avx512, avx2 and sse2): forces 2.7e-12 of the largest nodal
// force, elastic energy 4.7e-13, hourglass energy 4.4e-16, stresses 3.7e-12
// of the largest, Cp⁻¹ 1.2e-14, ε̄p 3.2e-15, Eq. 26 2.5e-16. A 0.1 % error in
// the radial return fails four of these tests.
void expectClose(const Differences& d) {
    EXPECT_LT(d.force, 1e-11);
    EXPECT_LT(d.energy, 1e-11);
    EXPECT_LT(d.hourglass, 1e-9);  // a small sum of squares of differences
    EXPECT_LT(d.stress, 1e-11);
    EXPECT_LT(d.history, 1e-13);
    EXPECT_LT(d.plastic, 1e-13);
    EXPECT_LT(d.equivalent, 1e-13);
}

void runLoading(double beta) {
    const Mesh m = pinBlock();
    const ElastoPlastic material = steel();
    const Nodes v = velocities(m.X.size());
    forEachSimdTarget([&] {
        PlasticHex8Block kernel(m.conn, m.X, material), scalar(m.conn, m.X, material);
        Differences d;
        constexpr int kStates = 40;
        for (int s = 0; s < kStates; ++s) {
            // From half the yield strain to 3 %, in increments a metal's step takes.
            const double e = 1.1e-3 + 0.03 * s / (kStates - 1);
            const Nodes x = stretched(m, e, 2e-3);
            Nodes fk = zeros(x.size()), fs = zeros(x.size());
            const PlasticForceResult rk = kernel.computeForces(x, v, beta, fk);
            const PlasticForceResult rs = scalar.computeForcesScalar(x, v, beta, fs);
            EXPECT_EQ(kernel.scalarFallbacks(), 0) << "state " << s << ": the kernels evaluate every element";
            compare(kernel, scalar, rk, rs, fk, fs, d);
        }
        for (int e = 0; e < scalar.elementCount(); ++e) EXPECT_GT(scalar.plasticStrain(e), 0.01) << "element " << e;
        expectClose(d);
        std::printf("  beta %g: force %.2e energy %.2e hourglass %.2e stress %.2e history %.2e ep %.2e eq %.2e\n",
                    beta, d.force, d.energy, d.hourglass, d.stress, d.history, d.plastic, d.equivalent);
    });
}

TEST(PlasticHex8Kernel, MatchesTheScalarPathThroughAPlasticLoading) { runLoading(0.0); }

TEST(PlasticHex8Kernel, MatchesTheScalarPathWithTheViscousStress) { runLoading(1e-7); }

TEST(PlasticHex8Kernel, TakesRotatedUniaxialStretchesWithTwoEqualPrincipalValues) {
    // Uniform F = R·diag(1 + e, 1 − ½e·…, same) on the undistorted block: the
    // lateral principal values of F·Fᵀ are equal, off the axes after R.
    const Mesh m = boxMesh(5, 3, 2, Vector3d(5 * kH, 3 * kH, 2 * kH));
    const ElastoPlastic material = steel();
    const Matrix3d R = Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    forEachSimdTarget([&] {
        PlasticHex8Block kernel(m.conn, m.X, material), scalar(m.conn, m.X, material);
        Differences d;
        for (int s = 0; s < 30; ++s) {
            const double e = 1e-3 * (s + 1);
            const Matrix3d F = R * Vector3d(1 + e, 1 - 0.3 * e, 1 - 0.3 * e).asDiagonal();
            Nodes x;
            for (const Vector3d& X : m.X) x.push_back(F * X);
            Nodes fk = zeros(x.size()), fs = zeros(x.size());
            const PlasticForceResult rk = kernel.computeForces(x, {}, 0.0, fk);
            const PlasticForceResult rs = scalar.computeForcesScalar(x, {}, 0.0, fs);
            EXPECT_EQ(kernel.scalarFallbacks(), 0);
            compare(kernel, scalar, rk, rs, fk, fs, d, true);
            const double e1 = std::log(1 + e), e2 = std::log(1 - 0.3 * e);
            EXPECT_NEAR(kernel.equivalentStrain(0), std::abs(e1 - e2) / (1 + material.params().poisson_ratio), 1e-14);
        }
        EXPECT_GT(scalar.plasticStrain(0), 0.01);
        expectClose(d);
    });
}

TEST(PlasticHex8Kernel, ScaledAndEliminatedElementsInTheLanesAsTheScalarPath) {
    const Mesh m = pinBlock();
    const ElastoPlastic material = steel();
    const Nodes v = velocities(m.X.size());
    forEachSimdTarget([&] {
        PlasticHex8Block kernel(m.conn, m.X, material), scalar(m.conn, m.X, material);
        Differences d;
        double ep_eliminated = 0;
        for (int s = 0; s < 20; ++s) {
            if (s == 10) {
                ep_eliminated = kernel.plasticStrain(13);
                for (PlasticHex8Block* b : {&kernel, &scalar}) {
                    b->setStressScale(3, 0.5);    // first group
                    b->setStressScale(13, 0.0);   // second
                    b->setStressScale(29, 0.25);  // the last, short group
                }
            }
            const Nodes x = stretched(m, 1.1e-3 + 1e-3 * s, 2e-3);
            Nodes fk = zeros(x.size()), fs = zeros(x.size());
            const PlasticForceResult rk = kernel.computeForces(x, v, 1e-7, fk);
            const PlasticForceResult rs = scalar.computeForcesScalar(x, v, 1e-7, fs);
            compare(kernel, scalar, rk, rs, fk, fs, d);
        }
        expectClose(d);
        // Element 13 yielded before its elimination and kept its history after.
        EXPECT_GT(ep_eliminated, 0.0);
        EXPECT_EQ(kernel.plasticStrain(13), ep_eliminated);
        EXPECT_GT(kernel.plasticStrain(12), ep_eliminated);
    });
}

TEST(PlasticHex8Kernel, LeavesLargeElasticStretchesAndInversionsToTheScalarPath) {
    // A row of four cubes stretched 0.1 %, the last node layer moved on by
    // 5 % of an element: element 3's trial elastic stretch is beyond the
    // series bound, the others are the kernels'.
    const Mesh m = boxMesh(4, 1, 1, Vector3d(4 * kH, kH, kH));
    const ElastoPlastic material = steel();
    const Nodes v = velocities(m.X.size());
    std::vector<int> last_layer;
    for (std::size_t i = 0; i < m.X.size(); ++i)
        if (m.X[i].x() > 3.5 * kH) last_layer.push_back(static_cast<int>(i));
    forEachSimdTarget([&] {
        PlasticHex8Block kernel(m.conn, m.X, material), scalar(m.conn, m.X, material);
        Nodes x;
        for (const Vector3d& X : m.X) x.push_back(Vector3d(1.001 * X.x(), X.y(), X.z()));
        for (int i : last_layer) x[i].x() += 0.05 * kH;
        Nodes fk = zeros(x.size()), fs = zeros(x.size());
        const PlasticForceResult rk = kernel.computeForces(x, v, 1e-7, fk);
        const PlasticForceResult rs = scalar.computeForcesScalar(x, v, 1e-7, fs);
        EXPECT_EQ(kernel.scalarFallbacks(), 1);
        EXPECT_GT(scalar.plasticStrain(3), 0.0);
        EXPECT_EQ(scalar.plasticStrain(0), 0.0);
        Differences d;
        compare(kernel, scalar, rk, rs, fk, fs, d);
        expectClose(d);
        EXPECT_EQ(rk.max_equivalent_strain_element, 3);

        // Element 3 folded back through element 2: the kernels leave it to
        // the scalar path, which names it.
        for (int i : last_layer) x[i].x() -= 1.5 * kH;
        std::fill(fk.begin(), fk.end(), Vector3d::Zero());
        try {
            kernel.computeForces(x, v, 0.0, fk);
            ADD_FAILURE() << "a live inverted element must raise";
        } catch (const std::domain_error& e) {
            EXPECT_NE(std::string(e.what()).find("element 3 "), std::string::npos) << e.what();
        }
    });
}

TEST(PlasticHex8Kernel, LaneMathMatchesTheCLibrary) {
    std::vector<double> log_in, exp_in;
    for (int k = -300; k <= 300; ++k) log_in.push_back(std::pow(10.0, k) * (1.0 + 0.37 * std::sin(k)));
    for (int k = 0; k <= 4000; ++k) log_in.push_back(0.5 + k * (1.5 / 4000));  // about 1, and √2's boundary
    log_in.push_back(1.0);
    log_in.push_back(std::nextafter(1.0, 2.0));
    log_in.push_back(std::sqrt(2.0));
    for (int k = -7000; k <= 7000; ++k) exp_in.push_back(0.1 * k + 0.013 * std::sin(k));
    for (int k = -2000; k <= 2000; ++k) exp_in.push_back(k * (0.5 / 2000));
    forEachSimdTarget([&] {
        const detail::KernelTable& t = detail::activeKernels();
        std::vector<double> out(log_in.size());
        t.lane_log(log_in.data(), out.data(), static_cast<int>(log_in.size()));
        double worst = 0;
        for (std::size_t i = 0; i < log_in.size(); ++i) {
            const double ref = std::log(log_in[i]);
            // Absolute near ln = 0, else relative: a few ulp of ln u.
            worst = std::max(worst, std::abs(out[i] - ref) / std::max(std::abs(ref), 1e-300) / DBL_EPSILON);
            if (ref == 0.0) {
                EXPECT_EQ(out[i], 0.0);
            }
        }
        EXPECT_LT(worst, 4.0) << "ln, in ulp";
        out.assign(exp_in.size(), 0.0);
        t.lane_exp(exp_in.data(), out.data(), static_cast<int>(exp_in.size()));
        double worst_exp = 0;
        for (std::size_t i = 0; i < exp_in.size(); ++i) {
            const double ref = std::exp(exp_in[i]);
            worst_exp = std::max(worst_exp, std::abs(out[i] - ref) / ref / DBL_EPSILON);
        }
        EXPECT_LT(worst_exp, 4.0) << "exp, in ulp";
        std::printf("  %s: ln %.2f ulp, exp %.2f ulp\n", t.name, worst, worst_exp);
    });
}

}  // namespace
}  // namespace catapult::fe
