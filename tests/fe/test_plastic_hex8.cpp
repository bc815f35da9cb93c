// Unit tests of the elastic–plastic hexahedron block of the breaking pin
// (subsystems/fe/plastic_hex8.h): patch test on a distorted mesh in the
// elastic and the plastic range, a cube in uniaxial stress against the
// material point's own uniaxial solution, objectivity (with hourglass and
// viscosity), forces as the exact gradient of the elastic energy, the
// hourglass mode's energy and the stable step against the lumped mesh's
// highest frequency, the stress scale and element elimination, masses, and
// bad input. The material is the default steel of ElastoPlasticParams; the
// tests use its API (flowStress, kirchhoffStress) rather than the numbers of
// its hardening law, so they hold for any isotropic hardening.
#include "subsystems/fe/plastic_hex8.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include "tests/fe/box_mesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

using test_support::maxNorm;
using test_support::measured;
using test_support::zeros;

using Eigen::Matrix3d;
using Eigen::Vector3d;
using test_meshes::Nodes;

using test_meshes::boxMesh;
using test_meshes::distort;
using test_meshes::mapped;
using test_meshes::Mesh;
using test_meshes::wobble;

// The hourglass pattern h_α at the nodes of the numbering (ξη, ηζ, ζξ, ξηζ).
double hourglassSign(int alpha, int a) {
    static constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const int s0 = kSign[a][0], s1 = kSign[a][1], s2 = kSign[a][2];
    return alpha == 0 ? s0 * s1 : alpha == 1 ? s1 * s2 : alpha == 2 ? s2 * s0 : s0 * s1 * s2;
}

ElastoPlastic steel() { return ElastoPlastic(ElastoPlasticParams{}); }

// Yield strain of the steel, σ_y/E (2.2e-3).
double yieldStrain(const ElastoPlastic& m) { return m.params().yield / m.params().youngs_modulus; }

// A general finite deformation well past yield (stretch, shear, 5 % volume change).
Matrix3d plasticF() {
    Matrix3d F;
    F << 1.06, 0.03, -0.01,
         0.02, 0.98, 0.04,
         0.01, -0.02, 1.01;
    return F;
}

// --- Patch test ---------------------------------------------------------------

TEST(PlasticHex8Block, PatchTestDistortedMeshCarriesConstantStressElasticAndPlastic) {
    // 2×2×2 elements of 1 cm, every node (boundary and the one interior node)
    // moved irregularly by up to 15 % of the element size, under x = F·X + c
    // with the homogeneous velocity v = L·X (β > 0: viscous stress too).
    const double h = 0.01;
    Mesh m = boxMesh(2, 2, 2, Vector3d(2 * h, 2 * h, 2 * h));
    distort(m, 0.15 * h, false);
    const ElastoPlastic material = steel();
    Matrix3d A;
    A << 0.4, 0.1, -0.2, 0.3, -0.3, 0.1, -0.1, 0.2, 0.2;
    struct Case {
        const char* name;
        Matrix3d F;
        bool plastic;
    };
    const Matrix3d R = Eigen::AngleAxisd(0.4, Vector3d(1, -2, 3).normalized()).toRotationMatrix();
    const Case cases[] = {
        {"elastic", R * (Matrix3d::Identity() + yieldStrain(material) * A), false},
        {"plastic", plasticF(), true},
    };
    Matrix3d L;
    L << 1.0, -2.0, 0.5, 0.3, 2.0, -1.0, 0.7, 0.1, -0.4;  // 1/s
    for (const Case& c : cases) {
        PlasticHex8Block block(m.conn, m.X, material);
        // A translation of a fraction of an element: the positions' own
        // round-off, ε_mach·|x|, limits F to ε_mach·|x|/h, which at the steel's
        // elastic strains of 1e-3 is 1e-13·|x|/h of the stress (measured: a
        // block 30 elements from the origin leaves 3e-12 at the interior node).
        const Nodes x = mapped(m.X, c.F, Vector3d(0.003, -0.002, 0.001));
        const Nodes v = mapped(m.X, L);
        Nodes f = zeros(x.size());
        const PlasticForceResult r = block.computeForces(x, v, 1e-6, f);
        double boundary_force = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i)
            if (m.boundary[i]) boundary_force = std::max(boundary_force, f[i].norm());
        ASSERT_GT(boundary_force, 1e2) << c.name;  // ~1e3–1e4 N
        const int centre = m.id(1, 1, 1);
        // Eight contributions of boundary-force size cancel: round-off of F
        // (1e-16) through the stress (strains ~1e-3: ~1e-13 of the stress).
        RecordProperty(std::string(c.name) + " interior/boundary", measured(f[centre].norm() / boundary_force));
        EXPECT_LT(f[centre].norm(), 1e-12 * boundary_force) << c.name << ": interior force " << f[centre].norm()
                                                            << " N against boundary " << boundary_force << " N";
        EXPECT_LT(r.hourglass_energy, 1e-20 * r.elastic_energy) << c.name << ": a linear field has no hourglass";
        for (int e = 0; e < block.elementCount(); ++e) {
            if (c.plastic)
                EXPECT_GT(block.plasticStrain(e), 0.01) << c.name;
            else
                EXPECT_EQ(block.plasticStrain(e), 0.0) << c.name;
            EXPECT_NEAR(block.plasticStrain(e), block.plasticStrain(0), 1e-12) << c.name << " element " << e;
        }
    }
}

// --- A cube in uniaxial stress ------------------------------------------------

// Lateral stretch t for which the material at F = diag(s, t, t), from the
// history `point` (not changed), has zero lateral stress (secant).
double uniaxialLateralStretch(const ElastoPlastic& m, const ElastoPlasticPoint& point, double s, double guess) {
    auto lateralStress = [&](double t) {
        ElastoPlasticPoint trial = point;
        return m.kirchhoffStress(Vector3d(s, t, t).asDiagonal(), trial)(1, 1);
    };
    double a = guess, b = guess * (1 + 1e-6);
    double fa = lateralStress(a), fb = lateralStress(b);
    for (int i = 0; i < 100 && std::abs(fb) > 1e-13 * m.params().yield && fb != fa; ++i) {
        const double c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = c;
        fb = lateralStress(b);
    }
    return b;
}

// Hencky energy density of the elastic log strains of be = F·Cp⁻¹·Fᵀ.
double henckyEnergy(const ElastoPlastic& m, const Matrix3d& F, const ElastoPlasticPoint& point) {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(F * point.Cp_inv * F.transpose());
    const Vector3d eps = 0.5 * eig.eigenvalues().array().log().matrix();
    return 0.5 * m.lameLambda() * eps.sum() * eps.sum() + m.shearModulus() * eps.squaredNorm();
}

TEST(PlasticHex8Block, CubeInUniaxialStressCarriesTheMaterialsUniaxialStress) {
    // One 1 cm cube stretched along x with the lateral contraction of the
    // material's uniaxial solution (a separate material point driven through
    // the same stretches), elastic, then in steps into the plastic range and
    // back (elastic unloading). Axial face force = σ₁₁ × current area
    // = (τ₁₁/(s·t²))·(t·h)²; the lateral faces carry nothing.
    const double h = 0.01;
    const Mesh m = boxMesh(1, 1, 1, Vector3d(h, h, h));
    const ElastoPlastic material = steel();
    const double E = material.params().youngs_modulus, nu = material.params().poisson_ratio;
    PlasticHex8Block block(m.conn, m.X, material);
    ElastoPlasticPoint reference;
    double t = 1.0;
    const double eps_y = yieldStrain(material);
    const double log_strains[] = {0.5 * eps_y, 0.9 * eps_y, 1.5 * eps_y, 0.005, 0.01, 0.03, 0.08, 0.0795};
    bool plastic_seen = false;
    for (const double eps : log_strains) {
        const double s = std::exp(eps);
        t = uniaxialLateralStretch(material, reference, s, t);
        const Matrix3d F = Vector3d(s, t, t).asDiagonal();
        const double ep_before = reference.plastic_strain;
        const Matrix3d tau = material.kirchhoffStress(F, reference);
        const Nodes x = mapped(m.X, F);
        Nodes f = zeros(x.size());
        const PlasticForceResult r = block.computeForces(x, {}, 0.0, f);

        Vector3d face_plus = Vector3d::Zero(), face_y = Vector3d::Zero(), face_z = Vector3d::Zero();
        for (int a : {1, 2, 5, 6}) face_plus += f[m.conn[0][a]];
        for (int a : {2, 3, 6, 7}) face_y += f[m.conn[0][a]];
        for (int a : {4, 5, 6, 7}) face_z += f[m.conn[0][a]];
        const double axial = tau(0, 0) / (s * t * t) * (t * h) * (t * h);
        EXPECT_NEAR(face_plus.x(), axial, 1e-9 * std::abs(axial)) << "log strain " << eps;
        // Lateral faces: 1e-8, not 1e-9. The material's closed-form 3×3
        // eigensolver (computeDirect) resolves two nearly equal principal
        // stretches only to ~1e-11 in log strain; in the plastic range one ulp
        // of difference between F₂₂ and F₃₃ (the round-off of Σₐ xₐ ⊗ Bₐ) then
        // shows as τ₂₂ − τ₃₃ ≈ 2.8 Pa, 3e-9 of the axial stress (measured).
        EXPECT_LT(std::abs(face_y.y()), 1e-8 * std::abs(axial)) << eps;
        EXPECT_LT(std::abs(face_z.z()), 1e-8 * std::abs(axial)) << eps;
        EXPECT_LT(maxNorm(f), std::abs(axial)) << eps;  // no node carries more than the face
        EXPECT_NEAR(block.plasticStrain(0), reference.plastic_strain, 1e-15) << eps;
        // The Cauchy stress, uniaxial.
        EXPECT_NEAR(block.cauchyStress(0)(0, 0), tau(0, 0) / (s * t * t), 1e-9 * std::abs(tau(0, 0))) << eps;
        // Eq. 26 of diag(ln s, ln t, ln t) is (ln s − ln t)/(1 + ν).
        EXPECT_NEAR(block.equivalentStrain(0), (eps - std::log(t)) / (1 + nu), 1e-12) << eps;
        EXPECT_EQ(r.max_equivalent_strain_element, 0);
        EXPECT_EQ(r.max_equivalent_strain, block.equivalentStrain(0));
        // Hencky energy from the updated point's be = F·Cp⁻¹·Fᵀ, no hourglass.
        const double W = henckyEnergy(material, F, block.history(0));
        EXPECT_NEAR(r.elastic_energy, h * h * h * W, 1e-9 * h * h * h * W) << eps;
        EXPECT_LT(r.hourglass_energy, 1e-20 * r.elastic_energy) << eps;
        if (reference.plastic_strain == 0.0) {
            // Elastic: τ₁₁ = E·ln s, ν-contraction in log strain.
            EXPECT_NEAR(tau(0, 0), E * eps, 1e-9 * E * eps) << eps;
            EXPECT_NEAR(std::log(t), -nu * eps, 1e-9 * eps) << eps;
        } else if (reference.plastic_strain > ep_before) {
            // Loading plastically: on the flow stress of the accumulated ε̄p.
            plastic_seen = true;
            EXPECT_NEAR(face_plus.x() * s / (h * h), material.flowStress(block.plasticStrain(0)),
                        1e-9 * material.params().yield)
                << eps;
        } else {
            // The last step unloads: elastic, below the flow stress.
            EXPECT_LT(tau(0, 0), material.flowStress(block.plasticStrain(0)) * (1 - 1e-4)) << eps;
        }
    }
    EXPECT_TRUE(plastic_seen);
    EXPECT_GT(block.plasticStrain(0), 0.05);
}

// --- Objectivity --------------------------------------------------------------

TEST(PlasticHex8Block, SuperposedRigidMotionRotatesForcesWithHourglassAndViscosity) {
    // Two distorted elements, deformed into the plastic range with a
    // non-linear (hourglass-exciting) part, two steps; the second block sees
    // the same motion with a different rigid rotation and spin superposed at
    // each step: x' = R·x + c, v' = R·v + ω × (R·x) + ċ.
    const double h = 0.01;
    Mesh m = boxMesh(2, 1, 1, Vector3d(2 * h, h, h));
    distort(m, 0.12 * h, false);
    const ElastoPlastic material = steel();
    PlasticHex8Block plain(m.conn, m.X, material);
    PlasticHex8Block rotated(m.conn, m.X, material);
    const Matrix3d R_step[2] = {
        Eigen::AngleAxisd(2.1, Vector3d(1, 2, -1).normalized()).toRotationMatrix(),
        Eigen::AngleAxisd(-0.7, Vector3d(0, 1, 3).normalized()).toRotationMatrix()};
    const Vector3d omega(30.0, -12.0, 5.0), c_dot(1.0, 2.0, -3.0), c(0.1, 0.2, 0.3);
    for (int step = 0; step < 2; ++step) {
        const double amount = 1.0 + step;
        Nodes x, v;
        for (std::size_t i = 0; i < m.X.size(); ++i) {
            const Vector3d& X = m.X[i];
            Vector3d y = X + amount * (plasticF() - Matrix3d::Identity()) * X;
            y += amount * 2e-3 * h * wobble(static_cast<int>(i) + 7);  // non-linear: hourglass modes
            x.push_back(y);
            v.push_back(Vector3d(std::sin(0.7 * i), std::cos(0.3 * i), std::sin(1.9 * i)));
        }
        const Matrix3d& R = R_step[step];
        Nodes xr, vr;
        for (std::size_t i = 0; i < x.size(); ++i) {
            xr.push_back(R * x[i] + c);
            vr.push_back(R * v[i] + omega.cross(R * x[i]) + c_dot);
        }
        Nodes f = zeros(x.size()), fr = zeros(x.size());
        const double beta = 1e-6;
        const PlasticForceResult r = plain.computeForces(x, v, beta, f);
        const PlasticForceResult rr = rotated.computeForces(xr, vr, beta, fr);
        ASSERT_GT(r.hourglass_energy, 1e-6 * r.elastic_energy) << "the test must excite the hourglass modes";
        const double scale = maxNorm(f);
        for (std::size_t i = 0; i < f.size(); ++i)
            EXPECT_LT((fr[i] - R * f[i]).norm(), 1e-10 * scale) << "step " << step << " node " << i;
        EXPECT_NEAR(rr.elastic_energy, r.elastic_energy, 1e-10 * r.elastic_energy);
        EXPECT_NEAR(rr.hourglass_energy, r.hourglass_energy, 1e-10 * r.hourglass_energy);
        EXPECT_NEAR(rr.min_det_F, r.min_det_F, 1e-12);
        EXPECT_NEAR(rr.max_equivalent_strain, r.max_equivalent_strain, 1e-12);
        for (int e = 0; e < plain.elementCount(); ++e) {
            EXPECT_GT(plain.plasticStrain(e), 0.0);
            EXPECT_NEAR(rotated.plasticStrain(e), plain.plasticStrain(e), 1e-12);
            const Matrix3d sigma = plain.cauchyStress(e);
            EXPECT_LT((rotated.cauchyStress(e) - R * sigma * R.transpose()).norm(), 1e-10 * sigma.norm());
        }
    }
}

// --- Viscous stress -----------------------------------------------------------

TEST(PlasticHex8Block, ViscousStressIsBetaTimesElasticModuliOnTheRateOfDeformation) {
    // A cube at F = diag(1.1, 0.95, 0.9) (plastic, J = 0.94) with the
    // homogeneous velocity v = L·x: D = sym(L), σ_v = β(λ·tr(D)·1 + 2G·D). The
    // force added by β on the +x face is σ_v,xx times the current face area;
    // a superposed spin adds nothing.
    const double h = 0.01, beta = 2e-6;
    const Mesh m = boxMesh(1, 1, 1, Vector3d(h, h, h));
    const ElastoPlastic material = steel();
    const Vector3d stretch(1.1, 0.95, 0.9);
    const Nodes x = mapped(m.X, stretch.asDiagonal());
    Matrix3d L;
    L << 3.0, 1.0, -2.0, 0.5, -1.0, 0.7, 0.2, -0.4, 2.0;  // 1/s
    Matrix3d W;  // a spin
    W << 0.0, -5.0, 2.0, 5.0, 0.0, -1.0, -2.0, 1.0, 0.0;
    const Nodes v = mapped(x, L);
    const Nodes v_spun = mapped(x, L + W);
    PlasticHex8Block still(m.conn, m.X, material), moving(m.conn, m.X, material), spun(m.conn, m.X, material);
    Nodes f0 = zeros(x.size()), f = zeros(x.size()), fs = zeros(x.size());
    still.computeForces(x, {}, 0.0, f0);
    moving.computeForces(x, v, beta, f);
    spun.computeForces(x, v_spun, beta, fs);
    ASSERT_GT(moving.plasticStrain(0), 0.0);
    const Matrix3d D = 0.5 * (L + L.transpose());
    const double lambda = material.lameLambda(), G = material.shearModulus();
    const double sigma_xx = beta * (lambda * D.trace() + 2 * G * D(0, 0));
    Vector3d viscous = Vector3d::Zero();
    double power = 0.0;
    for (int a : {1, 2, 5, 6}) viscous += f[m.conn[0][a]] - f0[m.conn[0][a]];
    for (std::size_t i = 0; i < x.size(); ++i) power += (f[i] - f0[i]).dot(v[i]);
    const double area = stretch.y() * stretch.z() * h * h;
    EXPECT_NEAR(viscous.x(), sigma_xx * area, 1e-9 * std::abs(sigma_xx * area));
    // Power of the viscous stress: v_cur·σ_v:D ≥ 0, v_cur = J·V₀.
    const Matrix3d sigma_v = beta * (lambda * D.trace() * Matrix3d::Identity() + 2 * G * D);
    const double expected_power = stretch.prod() * h * h * h * (sigma_v.cwiseProduct(D)).sum();
    EXPECT_GT(expected_power, 0.0);
    EXPECT_NEAR(power, expected_power, 1e-9 * expected_power);
    for (std::size_t i = 0; i < x.size(); ++i)
        EXPECT_LT((fs[i] - f[i]).norm(), 1e-9 * maxNorm(f)) << "a spin is not damped, node " << i;
}

// --- Energy consistency -------------------------------------------------------

TEST(PlasticHex8Block, ForcesAreTheGradientOfTheElasticEnergyWithHourglass) {
    // Elastic range, β = 0: fₐ = ∂U/∂xₐ, U = Σₑ sₑ(V₀W + U_hg), by central
    // differences on every coordinate. Two distorted elements, a small general
    // strain, element 0 deformed in its hourglass modes, element 1 at stress
    // scale 0.5; for κ = 0.05 (default) and κ = 1 (hourglass energy dominant).
    const double h = 0.01;
    Mesh m = boxMesh(2, 1, 1, Vector3d(2 * h, h, h));
    distort(m, 0.12 * h, false);
    const ElastoPlastic material = steel();
    const double eps = 0.2 * yieldStrain(material);
    Matrix3d A;
    A << 0.5, 0.2, -0.3, 0.1, -0.4, 0.3, 0.2, 0.1, 0.6;
    Nodes x = mapped(m.X, Matrix3d::Identity() + eps * A);
    for (int a = 0; a < 8; ++a) {
        const Vector3d mode(hourglassSign(0, a) + 0.5 * hourglassSign(3, a), hourglassSign(1, a),
                            hourglassSign(2, a));
        x[m.conn[0][a]] += 0.2 * eps * h * mode;
    }
    for (const double kappa : {0.05, 1.0}) {
        PlasticHex8Block block(m.conn, m.X, material, kappa);
        block.setStressScale(1, 0.5);
        Nodes f = zeros(x.size());
        const PlasticForceResult r = block.computeForces(x, {}, 0.0, f);
        ASSERT_EQ(block.plasticStrain(0), 0.0) << "the check needs the elastic range";
        ASSERT_EQ(block.plasticStrain(1), 0.0);
        ASSERT_GT(r.hourglass_energy, (kappa < 0.5 ? 1e-3 : 0.1) * r.elastic_energy) << kappa;
        const double step = 1e-9;  // 1e-7 of the element; truncation ~1e-14 relative
        const double scale = maxNorm(f);
        for (std::size_t i = 0; i < x.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                Nodes xp = x, xm = x;
                xp[i][k] += step;
                xm[i][k] -= step;
                Nodes unused = zeros(x.size());
                PlasticHex8Block bp = block, bm = block;
                const double Up = bp.computeForces(xp, {}, 0.0, unused).elastic_energy;
                const double Um = bm.computeForces(xm, {}, 0.0, unused).elastic_energy;
                EXPECT_NEAR(f[i][k], (Up - Um) / (2 * step), 1e-7 * scale)
                    << "kappa " << kappa << " node " << i << " component " << k;
            }
    }
}

// --- Hourglass resistance and the stable step ---------------------------------

TEST(PlasticHex8Block, HourglassModeOfOneCubeIsResistedWithItsEnergy) {
    // A cube displaced in one hourglass pattern uₐ = d·h_αa·e_k keeps F = 1
    // (no stress) and has Q_α = d·e_k, so U_hg = ½·c_e·d² with
    // c_e = κ(λ + 2G)V₀/ℓ² and ℓ = h/√3; f·u = 2U and every node is pushed back.
    const double h = 0.01, d = 1e-6;
    const Mesh m = boxMesh(1, 1, 1, Vector3d(h, h, h));
    const ElastoPlastic material = steel();
    const double c_e = 0.05 * (material.lameLambda() + 2 * material.shearModulus()) * h * h * h / (h * h / 3.0);
    for (int alpha = 0; alpha < 4; ++alpha)
        for (int k = 0; k < 3; ++k) {
            PlasticHex8Block block(m.conn, m.X, material);
            EXPECT_NEAR(block.hourglassStiffness(0), c_e, 1e-12 * c_e);
            Nodes x = m.X, u = zeros(m.X.size());
            for (int a = 0; a < 8; ++a) {
                u[m.conn[0][a]] = d * hourglassSign(alpha, a) * Vector3d::Unit(k);
                x[m.conn[0][a]] += u[m.conn[0][a]];
            }
            Nodes f = zeros(x.size());
            const PlasticForceResult r = block.computeForces(x, {}, 0.0, f);
            const double U = 0.5 * c_e * d * d;
            EXPECT_NEAR(r.hourglass_energy, U, 1e-9 * U) << "mode " << alpha << " direction " << k;
            EXPECT_NEAR(r.elastic_energy, U, 1e-9 * U) << alpha << ' ' << k;
            double work = 0.0;
            for (std::size_t i = 0; i < f.size(); ++i) {
                work += f[i].dot(u[i]);
                EXPECT_GT(f[i].dot(u[i]), 0.0) << alpha << ' ' << k << " node " << i;
            }
            EXPECT_NEAR(work, 2 * U, 1e-6 * U) << alpha << ' ' << k;  // quadratic energy
        }
}

// ω_max² = max eig(M^-½·K·M^-½) of the block linearised at x by central
// differences of the forces (elastic range), lumped masses of density ρ.
double highestFrequency(const PlasticHex8Block& block, const Nodes& x, double rho) {
    const int n = block.nodeCount();
    std::vector<double> mass(n, 0.0);
    block.accumulateLumpedMasses(std::vector<double>(block.elementCount(), rho), mass);
    Eigen::MatrixXd K(3 * n, 3 * n);
    const double step = 1e-10;  // 1e-8 of an element: linear to ~1e-8 relative
    for (int j = 0; j < 3 * n; ++j) {
        Nodes xp = x, xm = x;
        xp[j / 3][j % 3] += step;
        xm[j / 3][j % 3] -= step;
        Nodes fp = zeros(n), fm = zeros(n);
        PlasticHex8Block bp = block, bm = block;
        bp.computeForces(xp, {}, 0.0, fp);
        bm.computeForces(xm, {}, 0.0, fm);
        for (int i = 0; i < 3 * n; ++i)
            K(i, j) = (fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2.0 * step * std::sqrt(mass[i / 3] * mass[j / 3]));
    }
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ks).eigenvalues().maxCoeff());
}

TEST(PlasticHex8Block, StableStepIsBelowCriticalStepOfLumpedMesh) {
    // Δt = L_min/c against the central-difference limit 2/ω_max of the
    // lumped, linearised mesh (at rest and at an elastically strained state),
    // for κ = 0, the default 0.05 and the largest allowed, 1.
    struct Case {
        const char* name;
        Mesh mesh;
    };
    std::vector<Case> cases;
    cases.push_back({"one cube", boxMesh(1, 1, 1, Vector3d(0.01, 0.01, 0.01))});
    Mesh one = boxMesh(1, 1, 1, Vector3d(0.01, 0.01, 0.01));
    distort(one, 0.0015, false);
    cases.push_back({"one distorted element", one});
    cases.push_back({"brick 4:2:1", boxMesh(1, 1, 1, Vector3d(0.02, 0.01, 0.005))});
    cases.push_back({"row of 4 cubes", boxMesh(4, 1, 1, Vector3d(0.04, 0.01, 0.01))});
    Mesh flat = boxMesh(3, 3, 2, Vector3d(0.03, 0.03, 0.01));
    distort(flat, 0.0015, false);
    cases.push_back({"distorted flat block", flat});
    const ElastoPlastic material = steel();
    const double c = material.dilatationalWaveSpeed();
    const double rho = material.params().density;
    Matrix3d A;
    A << -0.8, 0.3, 0.1, 0.2, -0.5, -0.3, 0.1, 0.2, 0.4;
    const Matrix3d F = Matrix3d::Identity() + 0.3 * yieldStrain(material) * A;
    for (const Case& cs : cases) {
        for (const bool strained : {false, true}) {
            const Nodes x = strained ? mapped(cs.mesh.X, F) : cs.mesh.X;
            double omega_no_hourglass = 0.0;
            for (const double kappa : {0.0, 0.05, 1.0}) {
                const PlasticHex8Block block(cs.mesh.conn, cs.mesh.X, material, kappa);
                double L = std::numeric_limits<double>::infinity();
                for (int e = 0; e < block.elementCount(); ++e) L = std::min(L, block.characteristicLength(e, x));
                const double omega = highestFrequency(block, x, rho);
                const double ratio = (2.0 / omega) / (L / c);
                const std::string label = std::string(cs.name) + (strained ? ", strained" : ", at rest") +
                                          ", kappa " + measured(kappa);
                RecordProperty(label, measured(ratio));
                // Measured 1.11–1.41 (the table in plastic_hex8.h); the bound
                // must hold with no margin taken.
                EXPECT_GE(ratio, 1.0) << label;
                EXPECT_LT(ratio, 1.7) << label << ": the bound should not be wildly conservative";
                if (kappa == 0.0) omega_no_hourglass = omega;
                if (kappa == 0.05) {  // the default raises ω_max by < 0.1 % (measured ≤ 0.013 %)
                    EXPECT_LT(omega, 1.001 * omega_no_hourglass) << label;
                }
            }
        }
    }
}

// --- Stress scale and elimination ---------------------------------------------

// Two distorted elements in the plastic range with hourglass and velocity.
struct TwoElements {
    Mesh m;
    Nodes x, v;
};

TwoElements twoPlasticElements() {
    const double h = 0.01;
    TwoElements t;
    t.m = boxMesh(2, 1, 1, Vector3d(2 * h, h, h));
    distort(t.m, 0.1 * h, false);
    for (std::size_t i = 0; i < t.m.X.size(); ++i) {
        t.x.push_back(plasticF() * t.m.X[i] + 2e-3 * h * wobble(static_cast<int>(i) + 3));
        t.v.push_back(Vector3d(std::cos(0.7 * i), std::sin(0.3 * i), std::cos(1.9 * i)));
    }
    return t;
}

TEST(PlasticHex8Block, StressScaleHalfHalvesTheWholeForceAndEnergy) {
    const TwoElements t = twoPlasticElements();
    const ElastoPlastic material = steel();
    PlasticHex8Block full(t.m.conn, t.m.X, material);
    PlasticHex8Block half(t.m.conn, t.m.X, material);
    for (int e = 0; e < half.elementCount(); ++e) half.setStressScale(e, 0.5);
    EXPECT_EQ(half.stressScale(1), 0.5);
    Nodes f = zeros(t.x.size()), fh = zeros(t.x.size());
    const PlasticForceResult r = full.computeForces(t.x, t.v, 1e-6, f);
    const PlasticForceResult rh = half.computeForces(t.x, t.v, 1e-6, fh);
    ASSERT_GT(r.hourglass_energy, 0.0);
    for (std::size_t i = 0; i < f.size(); ++i)
        EXPECT_LT((fh[i] - 0.5 * f[i]).norm(), 1e-14 * maxNorm(f)) << "node " << i;
    EXPECT_NEAR(rh.elastic_energy, 0.5 * r.elastic_energy, 1e-14 * r.elastic_energy);
    EXPECT_NEAR(rh.hourglass_energy, 0.5 * r.hourglass_energy, 1e-14 * r.hourglass_energy);
    // The history does not depend on the scale.
    for (int e = 0; e < 2; ++e) {
        EXPECT_GT(half.plasticStrain(e), 0.0);
        EXPECT_EQ(half.plasticStrain(e), full.plasticStrain(e));
        EXPECT_EQ(half.equivalentStrain(e), full.equivalentStrain(e));
    }
}

TEST(PlasticHex8Block, EliminatedElementGivesNoForceKeepsItsHistoryAndMayFold) {
    TwoElements t = twoPlasticElements();
    const ElastoPlastic material = steel();
    PlasticHex8Block block(t.m.conn, t.m.X, material);
    Nodes f = zeros(t.x.size());
    block.computeForces(t.x, t.v, 1e-6, f);
    const double ep1 = block.plasticStrain(1), eq1 = block.equivalentStrain(1);
    const Matrix3d sigma1 = block.cauchyStress(1);
    ASSERT_GT(ep1, 0.0);

    // Element 1 eliminated, then folded through element 0: its far nodes
    // (x = 2h) moved to x = −h, centre det F < 0.
    block.setStressScale(1, 0.0);
    Nodes folded = t.x;
    std::vector<int> far_nodes;
    for (int a : {1, 2, 5, 6}) far_nodes.push_back(t.m.conn[1][a]);
    for (int i : far_nodes) folded[i].x() -= 3.0 * 0.01;
    ASSERT_LT(block.meanDeformationGradient(1, folded).determinant(), 0.0);
    std::fill(f.begin(), f.end(), Vector3d::Zero());
    PlasticForceResult r;
    EXPECT_NO_THROW(r = block.computeForces(folded, t.v, 1e-6, f));
    for (int i : far_nodes) EXPECT_EQ(f[i], Vector3d::Zero()) << "node " << i << " belongs to element 1 only";
    EXPECT_EQ(r.min_det_F_element, 0);
    EXPECT_GT(r.min_det_F, 0.0);
    EXPECT_EQ(r.max_equivalent_strain_element, 0);
    EXPECT_EQ(block.plasticStrain(1), ep1);
    EXPECT_EQ(block.equivalentStrain(1), eq1);
    EXPECT_EQ(block.cauchyStress(1), sigma1);

    // Only element 0's force: as a block holding element 0 alone.
    PlasticHex8Block alone({t.m.conn[0]}, t.m.X, material);
    Nodes f_alone = zeros(t.x.size());
    alone.computeForces(t.x, t.v, 1e-6, f_alone);  // the same history as element 0's
    std::fill(f_alone.begin(), f_alone.end(), Vector3d::Zero());
    alone.computeForces(folded, t.v, 1e-6, f_alone);
    for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(f[i], f_alone[i]) << "node " << i;

    // All eliminated: nothing at all.
    block.setStressScale(0, 0.0);
    std::fill(f.begin(), f.end(), Vector3d::Zero());
    r = block.computeForces(folded, t.v, 1e-6, f);
    EXPECT_EQ(maxNorm(f), 0.0);
    EXPECT_EQ(r.elastic_energy, 0.0);
    EXPECT_EQ(r.min_det_F_element, -1);
    EXPECT_EQ(r.max_equivalent_strain_element, -1);

    // The same fold of a live element cannot be evaluated: an error naming it.
    PlasticHex8Block live(t.m.conn, t.m.X, material);
    std::fill(f.begin(), f.end(), Vector3d::Zero());
    try {
        live.computeForces(folded, t.v, 0.0, f);
        ADD_FAILURE() << "a live inverted element must raise";
    } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("element 1 "), std::string::npos) << e.what();
    }
}

TEST(PlasticHex8Block, ReportsTheElementOfTheLargestEquivalentStrainAndSmallestDetF) {
    // Row of three cubes; the middle one stretched more (its far nodes moved
    // further): it has the largest Eq. 26 strain and, being pulled, not the
    // smallest det F; the third, compressed, has that.
    const double h = 0.01;
    const Mesh m = boxMesh(3, 1, 1, Vector3d(3 * h, h, h));
    Nodes x = m.X;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int ix = static_cast<int>(std::lround(m.X[i].x() / h));
        x[i].x() = ix == 0 ? 0.0 : ix == 1 ? 1.001 * h : ix == 2 ? 2.004 * h : 3.003 * h;
    }
    PlasticHex8Block block(m.conn, m.X, steel());
    Nodes f = zeros(x.size());
    const PlasticForceResult r = block.computeForces(x, {}, 0.0, f);
    EXPECT_EQ(r.max_equivalent_strain_element, 1);
    EXPECT_NEAR(r.max_equivalent_strain, block.equivalentStrain(1), 0.0);
    EXPECT_GT(block.equivalentStrain(1), block.equivalentStrain(0));
    EXPECT_EQ(r.min_det_F_element, 2);
    EXPECT_LT(r.min_det_F, 1.0);
}

// --- Masses and geometry ------------------------------------------------------

TEST(PlasticHex8Block, LumpedMassesConserveEachElementsMass) {
    const double h = 0.01;
    Mesh m = boxMesh(2, 2, 2, Vector3d(2 * h, 2 * h, 2 * h));
    distort(m, 0.15 * h, true);  // the box's outer faces stay plane: volume 8h³
    const PlasticHex8Block block(m.conn, m.X, steel());
    std::vector<double> rho;
    double expected = 0.0, volume = 0.0;
    for (int e = 0; e < block.elementCount(); ++e) {
        rho.push_back(7850.0 * (1.0 + e));  // mass scaling element by element
        expected += rho.back() * block.referenceVolume(e);
        volume += block.referenceVolume(e);
    }
    EXPECT_NEAR(volume, 8 * h * h * h, 1e-14 * volume);
    std::vector<double> mass(m.X.size(), 0.0);
    block.accumulateLumpedMasses(rho, mass);
    double total = 0.0;
    for (double mi : mass) {
        EXPECT_GT(mi, 0.0);
        total += mi;
    }
    EXPECT_NEAR(total, expected, 1e-13 * expected);
    // A cube: equal shares ρV/8.
    const Mesh cube = boxMesh(1, 1, 1, Vector3d(h, 2 * h, h));
    const PlasticHex8Block one(cube.conn, cube.X, steel());
    std::vector<double> m8(8, 0.0);
    one.accumulateLumpedMasses({7850.0}, m8);
    for (double mi : m8) EXPECT_NEAR(mi, 7850.0 * 2 * h * h * h / 8, 1e-15);
}

TEST(PlasticHex8Block, CharacteristicLengthAndMeanDeformationGradient) {
    const double h = 0.01;
    const Mesh cube = boxMesh(1, 1, 1, Vector3d(h, h, h));
    const PlasticHex8Block block(cube.conn, cube.X, steel());
    EXPECT_NEAR(block.characteristicLength(0, cube.X), h / std::sqrt(3.0), 1e-15);
    // A 2:1 stretch along x: L = (Σᵢ hᵢ⁻²)^(−1/2).
    const Nodes x = mapped(cube.X, Vector3d(2.0, 1.0, 1.0).asDiagonal());
    EXPECT_NEAR(block.characteristicLength(0, x), 1.0 / std::sqrt(0.25 / (h * h) + 2.0 / (h * h)), 1e-15);
    Mesh d = boxMesh(1, 1, 1, Vector3d(h, h, h));
    distort(d, 0.15 * h, false);
    const PlasticHex8Block distorted(d.conn, d.X, steel());
    EXPECT_LT((distorted.meanDeformationGradient(0, mapped(d.X, plasticF(), Vector3d(1, 2, 3))) - plasticF()).norm(),
              1e-13);
}

// --- Bad input ----------------------------------------------------------------

std::string constructionError(const std::vector<std::array<int, 8>>& conn, const Nodes& X, double kappa = 0.05) {
    try {
        PlasticHex8Block block(conn, X, steel(), kappa);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(PlasticHex8Block, RejectsBadElementsAndHourglassCoefficient) {
    const double h = 0.01;
    Mesh m = boxMesh(2, 1, 1, Vector3d(2 * h, h, h));
    std::vector<std::array<int, 8>> bad_index = m.conn;
    bad_index[1][4] = static_cast<int>(m.X.size());
    std::string msg = constructionError(bad_index, m.X);
    EXPECT_NE(msg.find("element 1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside"), std::string::npos) << msg;
    // Element 1 numbered clockwise about +ζ (mirror image).
    std::vector<std::array<int, 8>> mirrored = m.conn;
    std::swap(mirrored[1][1], mirrored[1][3]);
    std::swap(mirrored[1][5], mirrored[1][7]);
    msg = constructionError(mirrored, m.X);
    EXPECT_NE(msg.find("element 1 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("inverted"), std::string::npos) << msg;
    EXPECT_NE(msg.find("counter-clockwise"), std::string::npos) << msg;
    // Flat: the top face 1e-9 of the edge above the bottom.
    const Mesh flat = boxMesh(1, 1, 1, Vector3d(0.1, 0.1, 1e-10));
    msg = constructionError(flat.conn, flat.X);
    EXPECT_NE(msg.find("element 0 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
    const Mesh thin = boxMesh(1, 1, 1, Vector3d(0.1, 0.1, 1e-3));
    EXPECT_EQ(constructionError(thin.conn, thin.X), "");
    for (const double kappa : {-0.01, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
        msg = constructionError(m.conn, m.X, kappa);
        EXPECT_NE(msg.find("hourglass"), std::string::npos) << kappa << ": " << msg;
    }
    EXPECT_EQ(constructionError(m.conn, m.X, 0.0), "");
    EXPECT_EQ(constructionError(m.conn, m.X, 1.0), "");
}

TEST(PlasticHex8Block, RejectsBadArgumentsOfItsMethods) {
    const double h = 0.01;
    const Mesh m = boxMesh(2, 1, 1, Vector3d(2 * h, h, h));
    PlasticHex8Block block(m.conn, m.X, steel());
    const std::size_t n = m.X.size();
    Nodes f = zeros(n);
    Nodes short_nodes = zeros(n - 1);
    EXPECT_THROW(block.computeForces(short_nodes, {}, 0.0, f), std::invalid_argument);
    EXPECT_THROW(block.computeForces(m.X, {}, 0.0, short_nodes), std::invalid_argument);
    EXPECT_THROW(block.computeForces(m.X, {}, 1e-6, f), std::invalid_argument);  // v needed with β > 0
    EXPECT_THROW(block.computeForces(m.X, m.X, -1e-6, f), std::invalid_argument);
    EXPECT_NO_THROW(block.computeForces(m.X, {}, 0.0, f));
    EXPECT_THROW(block.setStressScale(2, 0.5), std::invalid_argument);
    EXPECT_THROW(block.setStressScale(-1, 0.5), std::invalid_argument);
    EXPECT_THROW(block.setStressScale(0, 1.5), std::invalid_argument);
    EXPECT_THROW(block.setStressScale(0, -0.1), std::invalid_argument);
    EXPECT_THROW(block.setStressScale(0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    std::vector<double> mass(n, 0.0);
    EXPECT_THROW(block.accumulateLumpedMasses({7850.0}, mass), std::invalid_argument);
    EXPECT_THROW(block.accumulateLumpedMasses({7850.0, 0.0}, mass), std::invalid_argument);
    std::vector<double> short_mass(n - 1, 0.0);
    EXPECT_THROW(block.accumulateLumpedMasses({7850.0, 7850.0}, short_mass), std::invalid_argument);
    EXPECT_EQ(*std::max_element(mass.begin(), mass.end()), 0.0);  // nothing added on error
}

}  // namespace
}  // namespace catapult::fe
