// The elastic-plastic metal of the release element against closed forms:
// Eq. 26 on hand-computed strain states, uniaxial tension (elastic slope,
// yield, the hardening curve, elastic unloading), the tensile test the curve
// is fitted to, the damage law, a stress-free
// reference and objectivity, and its bad input.
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "subsystems/fe/elastoplastic.h"

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;

TEST(EquivalentStrain, Eq26OnHandComputedStates) {
    const double nu = 0.29;
    // Uniaxial stress, elastic: ε = diag(e, −νe, −νe) gives ε_eq = e (the
    // reason for the 1/(1 + ν)).
    const double e = 0.01;
    EXPECT_NEAR(ElastoPlastic::equivalentStrain(Eigen::Vector3d(e, -nu * e, -nu * e).asDiagonal(), nu), e, 1e-15);
    // Pure shear, tensor shear strain g: √3·g/(1 + ν).
    Matrix3d s = Matrix3d::Zero();
    s(0, 1) = s(1, 0) = 0.02;
    EXPECT_NEAR(ElastoPlastic::equivalentStrain(s, nu), std::sqrt(3.0) * 0.02 / 1.29, 1e-15);
    // General: ε11 = 0.03, ε22 = −0.01, ε33 = 0.005, ε12 = 0.004, ε13 = −0.002,
    // ε23 = 0.001: ½(0.04² + 0.025² + 0.015²) + 3(0.004² + 0.002² + 0.001²)
    // = 0.001225 + 0.000063 = 0.001288; √ = 0.0358887..., over 1.29.
    Matrix3d g;
    g << 0.03, 0.004, -0.002, 0.004, -0.01, 0.001, -0.002, 0.001, 0.005;
    EXPECT_NEAR(ElastoPlastic::equivalentStrain(g, nu), std::sqrt(0.001288) / 1.29, 1e-15);
}

// Uniaxial stress along x at axial stretch s: the lateral stretch found so
// that the lateral Kirchhoff stress vanishes (secant on a copy of the
// point's history), the point then updated; returns τ_xx.
double uniaxial(const ElastoPlastic& m, ElastoPlasticPoint& point, double s, double& lateral) {
    auto lateralStress = [&](double t) {
        ElastoPlasticPoint trial = point;
        return m.kirchhoffStress(Eigen::Vector3d(s, t, t).asDiagonal(), trial)(1, 1);
    };
    double a = lateral, b = lateral * (1 + 1e-6);
    double fa = lateralStress(a), fb = lateralStress(b);
    for (int i = 0; i < 60 && std::abs(fb) > 1e-9 * m.params().yield && fb != fa; ++i) {
        const double c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = c;
        fb = lateralStress(b);
    }
    lateral = b;
    return m.kirchhoffStress(Eigen::Vector3d(s, b, b).asDiagonal(), point)(0, 0);
}

// For the default steel (205 GPa, σ_y 450, σ_u 585 MPa, ε_u 0.12) the
// elastic stretches stay where ln and exp are their series; a 20 GPa metal's
// (2.25 % elastic strain at yield) leave that range on the way to yield, so
// the principal-axes path is checked by the same closed forms.
class UniaxialTension : public ::testing::TestWithParam<double> {};
INSTANTIATE_TEST_SUITE_P(SeriesAndPrincipalAxes, UniaxialTension, ::testing::Values(205e9, 20e9));

TEST_P(UniaxialTension, FollowsTheElasticLineTheHardeningCurveAndUnloadsElastically) {
    ElastoPlasticParams p;
    p.youngs_modulus = GetParam();
    const ElastoPlastic m(p);
    ElastoPlasticPoint point;
    double lateral = 1.0;
    // Elastic: τ = E·ln(s) to round-off of the secant.
    const double s_el = std::exp(0.5 * p.yield / p.youngs_modulus);
    EXPECT_NEAR(uniaxial(m, point, s_el, lateral), p.youngs_modulus * std::log(s_el), 1e-6 * p.yield);
    EXPECT_EQ(point.plastic_strain, 0.0);
    // Loading in small increments to 40 % log strain: past yield the stress
    // is the flow stress of the accumulated plastic strain, which is the log
    // strain less the elastic part τ/E.
    double eps = 0.0, tau = 0.0;
    for (int i = 1; i <= 400; ++i) {
        eps = 0.001 * i;
        tau = uniaxial(m, point, std::exp(eps), lateral);
        if (point.plastic_strain > 0) {
            EXPECT_NEAR(tau, m.flowStress(point.plastic_strain), 1e-6 * p.yield) << "log strain " << eps;
            EXPECT_NEAR(point.plastic_strain, eps - tau / p.youngs_modulus, 1e-9) << eps;
        } else {
            EXPECT_LE(tau, p.yield * (1 + 1e-9));
        }
    }
    // The curve is Ludwik's σ_y + K·ε̄p^n by its own closed form.
    const double ep_end = point.plastic_strain;
    EXPECT_NEAR(tau, p.yield + m.hardeningCoefficient() * std::pow(ep_end, m.hardeningExponent()), 1e-6 * p.yield);
    // Yield at σ_y: the first plastic increment starts at ε = σ_y/E.
    ElastoPlasticPoint fresh;
    double lat = 1.0;
    uniaxial(m, fresh, std::exp(0.999 * p.yield / p.youngs_modulus), lat);
    EXPECT_EQ(fresh.plastic_strain, 0.0);
    uniaxial(m, fresh, std::exp(1.001 * p.yield / p.youngs_modulus), lat);
    EXPECT_GT(fresh.plastic_strain, 0.0);
    // Unloading: elastic with slope E, the plastic strain kept.
    const double back = uniaxial(m, point, std::exp(eps - 0.001), lateral);
    EXPECT_NEAR(tau - back, p.youngs_modulus * 0.001, 1e-6 * p.youngs_modulus * 0.001);
    EXPECT_EQ(point.plastic_strain, ep_end);
}

// The fitted curve meets the tensile test it was fitted to: the engineering
// stress F/A₀ = τ·exp(−ε) of uniaxial tension peaks at σ_u, at the uniform
// strain, found here by scanning the material's own uniaxial response.
TEST(ElastoPlastic, TensileTestPeaksAtTheUltimateStrengthAtTheUniformStrain) {
    for (const double eu : {0.05, 0.12, 0.20}) {
        ElastoPlasticParams p;
        p.uniform_strain = eu;
        const ElastoPlastic m(p);
        ElastoPlasticPoint point;
        double lateral = 1.0, best = 0.0, ep_best = 0.0;
        for (int i = 1; i <= 4000; ++i) {
            const double eps = 1e-4 * i;
            const double tau = uniaxial(m, point, std::exp(eps), lateral);
            const double engineering = tau * std::exp(-eps);
            if (engineering > best) {
                best = engineering;
                ep_best = point.plastic_strain;
            }
        }
        EXPECT_NEAR(best, p.ultimate, 1e-6 * p.ultimate) << "uniform strain " << eu;
        EXPECT_NEAR(ep_best, eu, 2e-4) << "uniform strain " << eu;  // the scan's resolution is 1e-4
        EXPECT_GT(m.hardeningExponent(), 0.0);
        EXPECT_LE(m.hardeningExponent(), 1.0);
    }
}

TEST(ElastoPlastic, DamageRisesLinearlyFromItsOnsetToItsValueAtFracture) {
    ElastoPlasticParams p;  // onset 0.20, D_m 0.20 at ε_m 0.30
    const ElastoPlastic m(p);
    EXPECT_EQ(m.damage(0.0), 0.0);
    EXPECT_EQ(m.damage(0.20), 0.0);
    EXPECT_NEAR(m.damage(0.25), 0.10, 1e-15);
    EXPECT_NEAR(m.damage(0.30), 0.20, 1e-15);
    EXPECT_NEAR(m.damage(0.50), 0.20, 1e-15);
    p.damage_onset = 0.35;  // past fracture: no damage before it
    EXPECT_EQ(ElastoPlastic(p).damage(0.34), 0.0);
    EXPECT_EQ(ElastoPlastic(p).damage(0.40), 0.0);
}

// The eigenvalue-only form of Eq. 26 on log strain is the tensor form.
TEST(EquivalentStrain, FromThePrincipalStretchesIsTheTensorForm) {
    Matrix3d F;
    F << 1.21, 0.07, -0.03, 0.02, 0.93, 0.05, -0.04, 0.01, 0.97;
    const Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 1).normalized()).toRotationMatrix();
    for (const Matrix3d& f : {Matrix3d(Matrix3d::Identity()), F, Matrix3d(R * F), Matrix3d(F * R)}) {
        const double tensor = ElastoPlastic::equivalentStrain(ElastoPlastic::logarithmicStrain(f), 0.29);
        EXPECT_NEAR(ElastoPlastic::equivalentLogStrain(f, 0.29), tensor, 1e-12);
    }
}

TEST(ElastoPlastic, StressFreeAtTheReferenceAndObjective) {
    const ElastoPlastic m(ElastoPlasticParams{});
    ElastoPlasticPoint a;
    EXPECT_LT(m.kirchhoffStress(Matrix3d::Identity(), a).norm(), 1e-6);
    // A plastic state, then the same stretch under a rotation: the stress rotates.
    Matrix3d F;
    F << 1.05, 0.02, 0.0, 0.01, 0.98, 0.03, 0.0, -0.02, 1.01;
    const Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    ElastoPlasticPoint p1, p2;
    const Matrix3d t1 = m.kirchhoffStress(F, p1), t2 = m.kirchhoffStress(R * F, p2);
    EXPECT_GT(p1.plastic_strain, 0.0);
    EXPECT_LT((t2 - R * t1 * R.transpose()).norm(), 1e-9 * t1.norm());
    EXPECT_NEAR(p2.plastic_strain, p1.plastic_strain, 1e-15);
}

TEST(ElastoPlastic, BadParametersNameTheAttribute) {
    auto expectBad = [](ElastoPlasticParams p, const std::string& attribute) {
        try {
            ElastoPlastic m(p);
            ADD_FAILURE() << "accepted a bad " << attribute;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(attribute + " = "), std::string::npos) << e.what();
        }
    };
    ElastoPlasticParams p;
    p.ultimate = 400e6;  // below the 450 MPa yield
    expectBad(p, "ultimate");
    p = {};
    p.uniform_strain = 0.0;
    expectBad(p, "uniform_strain");
    p.uniform_strain = 0.6;  // 450/585 MPa cannot harden that long with one peak: n > 1
    expectBad(p, "uniform_strain");
    p = {};
    p.damage_at_fracture = 1.0;
    expectBad(p, "damage_at_fracture");
    p = {};
    p.damage_onset = -0.1;
    expectBad(p, "damage_onset");
    p = {};
    p.fracture_strain = 0.0;
    expectBad(p, "fracture_strain");
    p.fracture_strain = 1.2;
    expectBad(p, "fracture_strain");
    p = {};
    p.poisson_ratio = 0.5;
    expectBad(p, "nu");
    ElastoPlasticPoint point;
    EXPECT_THROW(ElastoPlastic(ElastoPlasticParams{}).kirchhoffStress(-Matrix3d::Identity(), point), std::domain_error);
}

}  // namespace
}  // namespace catapult::fe
