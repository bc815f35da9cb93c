// Unit tests of the compressible Mooney–Rivlin law (subsystems/fe/mooney_rivlin.h,
// Eq. 23 as read in seed/notes.md) against closed forms. The expected stresses
// are written out here from W's derivatives,
//   W_I = A,  W_II = B,  W_III = −2C·III⁻³ + 2D·(III − 1),
//   σ = (2/J)·[W_I·b + W_II·(I·b − b²) + III·W_III·1],  b = F·Fᵀ,
// never by calling the class (except where a test checks one of its methods
// against another, as stated).
#include "subsystems/fe/mooney_rivlin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;

// The class and the hand formulas evaluate the same polynomial in a different
// order; at ν = 0.49 the volumetric and deviatoric terms cancel to within a
// factor K/G = 50 of each other, so round-off is ≈ 1e-13 relative. 1e-9 is far
// inside the 1e-6 the design asks for and still catches any wrong term.
constexpr double kRel = 1e-9;

struct HandCoefficients {
    double A, B, C, D;
    explicit HandCoefficients(const MooneyRivlinParams& p)
        : A(p.A), B(p.B), C(0.5 * p.A + p.B),
          D((p.A * (5.0 * p.nu - 2.0) + p.B * (11.0 * p.nu - 5.0)) / (2.0 * (1.0 - 2.0 * p.nu))) {}
    double W_III(double III) const { return -2.0 * C / (III * III * III) + 2.0 * D * (III - 1.0); }
};

// The parameter sets of the tests: our tread rubber, a B-heavy rubber, and the
// near-incompressible end of parameters.md's range.
std::vector<MooneyRivlinParams> rubbers() {
    MooneyRivlinParams tread;
    MooneyRivlinParams b_heavy;
    b_heavy.A = 0.3e6;
    b_heavy.B = 0.5e6;
    b_heavy.nu = 0.495;
    MooneyRivlinParams stiff_bulk;
    stiff_bulk.nu = 0.4995;
    return {tread, b_heavy, stiff_bulk};
}

// Principal Cauchy stresses for principal stretches (l1, l2, l3), from the
// formula at the top: σᵢ = (2/J)·[A·lᵢ² + B·(I·lᵢ² − lᵢ⁴) + III·W_III].
Eigen::Vector3d handPrincipalCauchy(const HandCoefficients& h, double l1, double l2, double l3) {
    const Eigen::Vector3d sq(l1 * l1, l2 * l2, l3 * l3);
    const double I = sq.sum();
    const double III = sq.prod();
    const double J = l1 * l2 * l3;
    Eigen::Vector3d sigma;
    for (int i = 0; i < 3; ++i)
        sigma[i] = 2.0 / J * (h.A * sq[i] + h.B * (I * sq[i] - sq[i] * sq[i]) + III * h.W_III(III));
    return sigma;
}

// Lateral stretch μ of uniaxial stress F = diag(λ, μ, μ): the root of the
// lateral stress σ₂(λ, μ, μ) = 0 by bisection (σ₂ rises monotonically with μ:
// the III⁻² term drives it to −∞ as μ → 0, the D term to +∞ as μ grows).
double lateralStretch(const HandCoefficients& h, double lambda) {
    double lo = 1e-3;
    double hi = 10.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (handPrincipalCauchy(h, lambda, mid, mid)[1] < 0.0) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(MooneyRivlin, ReferenceStateIsStressAndEnergyFree) {
    for (const MooneyRivlinParams& p : rubbers()) {
        const MooneyRivlin rubber(p);
        const Matrix3d I = Matrix3d::Identity();
        // W(1) = A·0 + B·0 + C·0 + D·0 and S(1) = 2A + 4B − 4C = 0 in exact
        // arithmetic; the terms are ~1e6 Pa, so round-off leaves ~1e-9 Pa.
        EXPECT_NEAR(rubber.energyDensity(I), 0.0, 1e-9);
        EXPECT_NEAR(rubber.secondPiolaKirchhoff(I).norm(), 0.0, 1e-9);
        EXPECT_NEAR(rubber.cauchyStress(I).norm(), 0.0, 1e-9);
        // A rigid rotation is also the reference state of the material. RᵀR = 1
        // only to ε ≈ 1e-16, and the bulk term turns that into ~K·ε of stress.
        const Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        const double round_off = 1e-14 * rubber.bulkModulus();
        EXPECT_NEAR(rubber.energyDensity(R.transpose() * R), 0.0, round_off);
        EXPECT_NEAR(rubber.cauchyStress(R).norm(), 0.0, round_off);
    }
}

TEST(MooneyRivlin, VolumetricCoefficientsFollowEq23) {
    const MooneyRivlin rubber;  // A = 0.8 MPa, B = 0.2 MPa, ν = 0.49
    // C = 0.4e6 + 0.2e6; D = [0.8e6·0.45 + 0.2e6·0.39]/(2·0.02) = 0.438e6/0.04.
    EXPECT_NEAR(rubber.coefficientC(), 0.6e6, 1e-6);   // exact decimal arithmetic
    EXPECT_NEAR(rubber.coefficientD(), 10.95e6, 1e-3); // 1e-10 relative
}

TEST(MooneyRivlin, UniaxialStretchMatchesClosedForm) {
    for (const MooneyRivlinParams& p : rubbers()) {
        const MooneyRivlin rubber(p);
        const HandCoefficients h(p);
        for (double lambda : {0.6, 0.8, 0.95, 1.05, 1.2, 1.5, 2.0}) {
            const double mu = lateralStretch(h, lambda);
            const Eigen::Vector3d expected = handPrincipalCauchy(h, lambda, mu, mu);
            const Matrix3d F = Eigen::Vector3d(lambda, mu, mu).asDiagonal();
            const Matrix3d sigma = rubber.cauchyStress(F);
            const double scale = std::abs(expected[0]);
            SCOPED_TRACE(testing::Message() << "nu = " << p.nu << ", lambda = " << lambda
                                            << ", mu = " << mu);
            EXPECT_NEAR(sigma(0, 0), expected[0], kRel * scale);
            // Lateral stresses vanish: μ is solved to round-off, and ∂σ₂/∂μ ~ 4K
            // turns δμ ~ 1e-16 into ~1e-7 Pa, far below kRel·σ₁.
            EXPECT_NEAR(sigma(1, 1), 0.0, kRel * scale);
            EXPECT_NEAR(sigma(2, 2), 0.0, kRel * scale);
            EXPECT_NEAR(sigma(0, 1), 0.0, kRel * scale);
            // Tension stretches, compression shortens.
            EXPECT_EQ(sigma(0, 0) > 0.0, lambda > 1.0);
            // Near incompressible: the volume changes by far less than the stretch.
            EXPECT_LT(std::abs(lambda * mu * mu - 1.0), 0.1 * std::abs(lambda - 1.0));
        }
    }
}

TEST(MooneyRivlin, SimpleShearMatchesClosedForm) {
    for (const MooneyRivlinParams& p : rubbers()) {
        const MooneyRivlin rubber(p);
        const HandCoefficients h(p);
        for (double gamma : {0.01, 0.1, 0.3, 0.6, 1.0}) {
            Matrix3d F = Matrix3d::Identity();
            F(0, 1) = gamma;
            // J = 1, III = 1, I = 3 + γ², b = [[1+γ², γ, 0], [γ, 1, 0], [0, 0, 1]]:
            //   σ = 2A·b + 2B·(I·b − b²) − 4C·1
            //   σ₁₂ = 2(A + B)·γ,  σ₁₁ = 2(A + B)·γ²,  σ₂₂ = 0,  σ₃₃ = 2B·γ²
            // (using 4C = 2A + 4B); the volumetric D term is absent at J = 1.
            const double g2 = gamma * gamma;
            Matrix3d expected = Matrix3d::Zero();
            expected(0, 1) = expected(1, 0) = 2.0 * (h.A + h.B) * gamma;
            expected(0, 0) = 2.0 * (h.A + h.B) * g2;
            expected(1, 1) = 2.0 * h.A * 1.0 + 2.0 * h.B * ((3.0 + g2) * 1.0 - (g2 + 1.0)) - 4.0 * h.C;
            expected(2, 2) = 2.0 * h.B * g2;
            const Matrix3d sigma = rubber.cauchyStress(F);
            const double scale = 2.0 * (h.A + h.B) * gamma;  // the shear stress
            SCOPED_TRACE(testing::Message() << "nu = " << p.nu << ", gamma = " << gamma);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) EXPECT_NEAR(sigma(i, j), expected(i, j), kRel * scale);
        }
    }
}

TEST(MooneyRivlin, SecondPiolaKirchhoffIsTwiceEnergyDerivative) {
    // A general finite strain (stretch, shear, 4 % volume change).
    Matrix3d F;
    F << 1.3, 0.2, -0.1,
         0.05, 0.85, 0.15,
         -0.1, 0.1, 0.95;
    const Matrix3d C = F.transpose() * F;
    for (const MooneyRivlinParams& p : rubbers()) {
        const MooneyRivlin rubber(p);
        const Matrix3d S = rubber.secondPiolaKirchhoff(C);
        // Central difference, symmetric perturbation: S_ij = 2∂W/∂C_ij, and a
        // perturbation of C_ij and C_ji together gives ∂W/∂C_ij + ∂W/∂C_ji.
        // h = 1e-5: truncation h²·W''' ~ 1e-10·K ~ 1e-1 Pa at ν = 0.4995,
        // round-off ε·W/h ~ 1e-3 Pa; against |S| ~ 1e6 Pa, 1e-6 relative.
        const double h = 1e-5;
        for (int i = 0; i < 3; ++i) {
            for (int j = i; j < 3; ++j) {
                Matrix3d dC = Matrix3d::Zero();
                dC(i, j) += h;
                if (i != j) dC(j, i) += h;
                const double dW = (rubber.energyDensity(C + dC) - rubber.energyDensity(C - dC)) / (2.0 * h);
                const double fd = i == j ? 2.0 * dW : dW;
                EXPECT_NEAR(S(i, j), fd, 1e-6 * S.norm()) << "S(" << i << "," << j << "), nu = " << p.nu;
                EXPECT_NEAR(S(j, i), S(i, j), 1e-12 * S.norm());  // symmetric to round-off
            }
        }
        // P and σ from the same S (methods checked against each other).
        const Matrix3d P = rubber.firstPiolaKirchhoff(F);
        EXPECT_NEAR((P - F * S).norm(), 0.0, 1e-12 * P.norm());
        const Matrix3d sigma = rubber.cauchyStress(F);
        EXPECT_NEAR((sigma - P * F.transpose() / F.determinant()).norm(), 0.0, 1e-12 * sigma.norm());
    }
}

TEST(MooneyRivlin, CauchyStressIsObjective) {
    // σ(R·F) = R·σ(F)·Rᵀ: W depends on C = FᵀF only.
    const MooneyRivlin rubber;
    Matrix3d F;
    F << 1.5, 0.3, 0.0,
         0.0, 0.8, 0.1,
         0.2, 0.0, 0.9;
    const Matrix3d R = Eigen::AngleAxisd(2.1, Eigen::Vector3d(-1, 0.5, 2).normalized()).toRotationMatrix();
    const Matrix3d sigma = rubber.cauchyStress(F);
    const Matrix3d rotated = rubber.cauchyStress(R * F);
    EXPECT_NEAR((rotated - R * sigma * R.transpose()).norm(), 0.0, 1e-12 * sigma.norm());  // round-off
}

TEST(MooneyRivlin, SmallStrainModuliAreShearAndBulkOfLinearElasticity) {
    for (const MooneyRivlinParams& p : rubbers()) {
        const MooneyRivlin rubber(p);
        const double G = 2.0 * (p.A + p.B);
        const double K = 2.0 * G * (1.0 + p.nu) / (3.0 * (1.0 - 2.0 * p.nu));
        EXPECT_NEAR(rubber.shearModulus(), G, 1e-12 * G);
        EXPECT_NEAR(rubber.bulkModulus(), K, 1e-12 * K);
        EXPECT_NEAR(rubber.lameLambda(), K - 2.0 * G / 3.0, 1e-12 * K);
        EXPECT_NEAR(rubber.youngsModulus(), 2.0 * G * (1.0 + p.nu), 1e-12 * G);
        // The small-strain limit of W itself (header): λ = 8A + 20B + 8D equals
        // 2Gν/(1 − 2ν), so K of W is exactly the formula above.
        const HandCoefficients h(p);
        EXPECT_NEAR(8.0 * h.A + 20.0 * h.B + 8.0 * h.D, 2.0 * G * p.nu / (1.0 - 2.0 * p.nu), 1e-9 * K);

        // And through the class's stress: shear γ = 1e-6 gives σ₁₂ = G·γ exactly
        // (σ₁₂ = 2(A + B)γ is linear at any γ); dilatation ε = 1e-7 gives
        // p = K·3ε·(1 + O(ε)), so 1e-5 relative covers the O(ε) terms
        // (K'·ε with K' ~ 10) and round-off (~1e-9 Pa on 30 Pa).
        Matrix3d F = Matrix3d::Identity();
        F(0, 1) = 1e-6;
        EXPECT_NEAR(rubber.cauchyStress(F)(0, 1) / 1e-6, G, 1e-6 * G);
        const double eps = 1e-7;
        const Matrix3d dilated = (1.0 + eps) * Matrix3d::Identity();
        const double pressure = rubber.cauchyStress(dilated).trace() / 3.0;
        const double volumetric_strain = std::pow(1.0 + eps, 3) - 1.0;
        EXPECT_NEAR(pressure / volumetric_strain, K, 1e-5 * K) << "nu = " << p.nu;
    }
}

TEST(MooneyRivlin, DilatationalWaveSpeedOfTreadRubber) {
    const MooneyRivlin rubber;
    // G = 2 MPa, K = 2·2e6·1.49/(3·0.02) = 99.33 MPa, ρ = 1150 kg/m³:
    // c = √((K + 4G/3)/ρ) = √(102.0e6/1150) = 297.8 m/s.
    const double G = 2e6;
    const double K = 2.0 * G * 1.49 / (3.0 * 0.02);
    EXPECT_NEAR(rubber.dilatationalWaveSpeed(), std::sqrt((K + 4.0 * G / 3.0) / 1150.0), 1e-9);
    EXPECT_NEAR(rubber.dilatationalWaveSpeed(), 297.8, 0.05);  // 4-digit hand value
    EXPECT_DOUBLE_EQ(rubber.density(), 1150.0);
}

std::string thrownMessage(const MooneyRivlinParams& p) {
    try {
        MooneyRivlin rubber(p);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(MooneyRivlin, RejectsParametersOutsideTheirRange) {
    MooneyRivlinParams p;
    p.A = 0.1e6;
    p.B = -0.1e6;
    std::string msg = thrownMessage(p);
    EXPECT_NE(msg.find("A + B"), std::string::npos) << msg;
    EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;

    for (double nu : {0.5, 0.6, -0.1, std::nan("")}) {
        p = MooneyRivlinParams{};
        p.nu = nu;
        msg = thrownMessage(p);
        EXPECT_NE(msg.find("nu"), std::string::npos) << "nu = " << nu << ": " << msg;
        EXPECT_NE(msg.find("[0, 0.5)"), std::string::npos) << msg;
    }

    for (double density : {0.0, -1150.0}) {
        p = MooneyRivlinParams{};
        p.density = density;
        msg = thrownMessage(p);
        EXPECT_NE(msg.find("density"), std::string::npos) << msg;
    }

    // The edges of the allowed ranges are accepted.
    p = MooneyRivlinParams{};
    p.nu = 0.0;
    p.A = 0.0;
    EXPECT_EQ(thrownMessage(p), "");
}

TEST(MooneyRivlin, InvertedDeformationHasNoCauchyStress) {
    const MooneyRivlin rubber;
    const Matrix3d mirror = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
    EXPECT_THROW(rubber.cauchyStress(mirror), std::invalid_argument);
}

}  // namespace
}  // namespace catapult::fe
