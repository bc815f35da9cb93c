// Unit tests of the St Venant–Kirchhoff quadrilateral membrane
// (subsystems/fe/membrane.h): rigid-motion invariance, homogeneous stretches
// against the closed-form plane-stress law, force as the exact gradient of the
// energy, a pressurised cylinder against p·r, masses and the stable step, and
// the vectorised kernels against their scalar instantiation.
// Expectations are computed here from the header's equations, never by
// calling the implementation, except where a test checks one method against
// another (as stated).
#include "subsystems/fe/membrane.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace catapult::fe {
namespace {

using test_support::expectThrowsWith;
using test_support::kPi;
using test_support::Nodes;
using test_support::Quads;

struct Mesh {
    Nodes X;
    Quads quads;
    int nx = 0, ny = 0;
    int node(int i, int j) const { return j * (nx + 1) + i; }
};

// A W×H sheet in the plane z = 0 with nx×ny quads (counter-clockwise seen
// from +z); interior nodes moved by up to `distortion` of a cell so that the
// quads are general (not parallelograms).
Mesh sheet(double W, double H, int nx, int ny, double distortion, unsigned seed = 7) {
    Mesh m;
    m.nx = nx;
    m.ny = ny;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double hx = W / nx, hy = H / ny;
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            double x = i * hx, y = j * hy;
            if (i > 0 && i < nx && j > 0 && j < ny) {
                x += distortion * hx * u(rng);
                y += distortion * hy * u(rng);
            }
            m.X.emplace_back(x, y, 0.0);
        }
    }
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            m.quads.push_back({m.node(i, j), m.node(i + 1, j), m.node(i + 1, j + 1), m.node(i, j + 1)});
        }
    }
    return m;
}

MembraneMaterial fabric() {
    MembraneMaterial mat;
    mat.youngs_modulus = 2.0e9;
    mat.poisson_ratio = 0.3;
    mat.thickness = 1.2e-3;
    mat.density = 1.1e3;
    return mat;
}

Eigen::Matrix3d someRotation() {
    return Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
}

Nodes transformed(const Nodes& X, const Eigen::Matrix3d& A, const Eigen::Vector3d& c) {
    Nodes x;
    for (const Eigen::Vector3d& p : X) x.push_back(A * p + c);
    return x;
}

Nodes zeros(std::size_t n) { return Nodes(n, Eigen::Vector3d::Zero()); }

TEST(MembraneKinematics, RigidTranslationAndRotationGiveNoForceAndNoEnergy) {
    // A curved, distorted sheet (non-planar quads), moved rigidly far from its place.
    Mesh m = sheet(0.4, 0.3, 6, 5, 0.25);
    for (Eigen::Vector3d& p : m.X) p.z() = 0.05 * std::sin(8.0 * p.x()) * std::cos(6.0 * p.y());
    const MembraneBlock block(m.quads, m.X, fabric());
    const Nodes x = transformed(m.X, someRotation(), Eigen::Vector3d(3.0, -2.0, 110.0));
    Nodes f = zeros(x.size());
    const double U = block.addInternalForces(x, f);
    // Scale of a force from a unit strain: E·t·h ≈ 2e9·1.2e-3·0.06 ≈ 1.4e5 N; the
    // strain from round-off of a rotation at coordinates ~110 m is ~1e-14.
    const double f_scale = 2.0e9 * 1.2e-3 * 0.06;
    for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_LT(f[i].norm(), 1e-10 * f_scale) << "node " << i << " force " << f[i].transpose();
    }
    EXPECT_LT(std::abs(U), 1e-18 * 2.0e9 * 1.2e-3 * 0.12) << "U = " << U;
}

// Closed-form plane-stress St Venant–Kirchhoff for x = diag(λ₁, λ₂)·X.
struct PlaneStressSVK {
    double E, nu;
    double S11(double l1, double l2) const {
        const double E11 = 0.5 * (l1 * l1 - 1.0), E22 = 0.5 * (l2 * l2 - 1.0);
        return E / (1.0 - nu * nu) * (E11 + nu * E22);
    }
    double S22(double l1, double l2) const { return S11(l2, l1); }
    double energyDensity(double l1, double l2) const {  // ½S:E per unit reference volume
        const double E11 = 0.5 * (l1 * l1 - 1.0), E22 = 0.5 * (l2 * l2 - 1.0);
        return 0.5 * (S11(l1, l2) * E11 + S22(l1, l2) * E22);
    }
};

// Stretches a distorted sheet homogeneously in its own (tilted) plane and
// checks: interior nodes carry no force, the edge resultants are t·H·λ₁·S₁₁
// (right edge, along the stretched e₁) and t·W·λ₂·S₂₂ (top edge, along e₂),
// and U = ½S:E·t·W·H.
void checkHomogeneousStretch(double l1, double l2) {
    const double W = 0.5, H = 0.3;
    const MembraneMaterial mat = fabric();
    const Mesh m = sheet(W, H, 5, 4, 0.3);
    const Eigen::Matrix3d Q = someRotation();
    const Eigen::Vector3d c(1.0, 2.0, 0.5);
    const Nodes X = transformed(m.X, Q, c);
    const MembraneBlock block(m.quads, X, mat);
    const Eigen::Matrix3d stretch = Eigen::Vector3d(l1, l2, 1.0).asDiagonal();
    const Nodes x = transformed(m.X, Q * stretch, Eigen::Vector3d(-0.3, 0.1, 0.2));
    Nodes f = zeros(x.size());
    const double U = block.addInternalForces(x, f);

    const PlaneStressSVK law{mat.youngs_modulus, mat.poisson_ratio};
    const double t = mat.thickness;
    const double F1 = t * H * l1 * law.S11(l1, l2);
    const double F2 = t * W * l2 * law.S22(l1, l2);
    const double f_scale = std::abs(F1) + std::abs(F2) + 1.0;
    // Bilinear quads reproduce a linear displacement field exactly: the only
    // error is round-off, about 1e-15 of the force scale per operation.
    const double tol = 1e-11 * f_scale;

    Eigen::Vector3d right = Eigen::Vector3d::Zero(), top = Eigen::Vector3d::Zero();
    for (int j = 0; j <= m.ny; ++j) right += f[m.node(m.nx, j)];
    for (int i = 0; i <= m.nx; ++i) top += f[m.node(i, m.ny)];
    const Eigen::Vector3d e1 = Q.col(0), e2 = Q.col(1), e3 = Q.col(2);
    EXPECT_NEAR(right.dot(e1), F1, tol);
    EXPECT_NEAR(right.dot(e2), 0.0, tol);
    EXPECT_NEAR(right.dot(e3), 0.0, tol);
    // The top edge's corner nodes also carry half an edge cell of the e₁
    // traction, so only its e₂ and e₃ components are the top resultant.
    EXPECT_NEAR(top.dot(e2), F2, tol);
    EXPECT_NEAR(top.dot(e3), 0.0, tol);
    for (int j = 1; j < m.ny; ++j) {
        for (int i = 1; i < m.nx; ++i) {
            EXPECT_LT(f[m.node(i, j)].norm(), tol) << "interior node (" << i << ", " << j << ")";
        }
    }
    const double U_expected = law.energyDensity(l1, l2) * t * W * H;
    EXPECT_NEAR(U, U_expected, 1e-11 * U_expected);
    EXPECT_NEAR(block.strainEnergy(x), U, 1e-12 * U);  // both methods agree
}

TEST(MembraneStretch, UniaxialStretchMatchesPlaneStressStVenantKirchhoff) {
    // Uniaxial stress: S₂₂ = 0 ⇒ E₂₂ = −ν·E₁₁ ⇒ λ₂ = sqrt(1 − ν(λ₁² − 1)), and
    // then S₁₁ = E·E₁₁ (the plane-stress factor cancels).
    const double nu = fabric().poisson_ratio, E = fabric().youngs_modulus;
    const double l1 = 1.2;
    const double l2 = std::sqrt(1.0 - nu * (l1 * l1 - 1.0));
    const PlaneStressSVK law{E, nu};
    EXPECT_NEAR(law.S22(l1, l2), 0.0, 1e-6 * E);                 // the state is uniaxial
    EXPECT_NEAR(law.S11(l1, l2), E * 0.5 * (l1 * l1 - 1.0), 1e-6 * E);
    checkHomogeneousStretch(l1, l2);
}

TEST(MembraneStretch, BiaxialStretchMatchesPlaneStressStVenantKirchhoff) {
    checkHomogeneousStretch(1.1, 1.05);
    checkHomogeneousStretch(1.3, 0.95);  // tension one way, compression the other
}

TEST(MembraneStretch, EqualBiaxialStressReportedAtEveryGaussPoint) {
    // Equal biaxial stretch is isotropic in the plane, so every Gauss point's
    // local frame sees S₁₁ = S₂₂ = E/(1−ν)·(λ²−1)/2 and S₁₂ = 0.
    const MembraneMaterial mat = fabric();
    const Mesh m = sheet(0.2, 0.2, 3, 3, 0.3);
    const MembraneBlock block(m.quads, m.X, mat);
    const double l = 1.07;
    const Nodes x = transformed(m.X, Eigen::Vector3d(l, l, 1.0).asDiagonal(), Eigen::Vector3d::Zero());
    const double Eg = 0.5 * (l * l - 1.0);
    const double S = mat.youngs_modulus / (1.0 - mat.poisson_ratio) * Eg;
    for (std::size_t e = 0; e < block.size(); ++e) {
        for (int g = 0; g < 4; ++g) {
            Eigen::Vector3d strain, stress;
            block.strainStress(e, g, x, strain, stress);
            EXPECT_NEAR(strain(0), Eg, 1e-13);
            EXPECT_NEAR(strain(1), Eg, 1e-13);
            EXPECT_NEAR(strain(2), 0.0, 1e-13);
            EXPECT_NEAR(stress(0), S, 1e-11 * S);
            EXPECT_NEAR(stress(1), S, 1e-11 * S);
            EXPECT_NEAR(stress(2), 0.0, 1e-11 * S);
        }
    }
}

TEST(MembraneForces, ForceIsCentralDifferenceOfStrainEnergy) {
    // A warped, distorted sheet in a general large deformation.
    Mesh m = sheet(0.3, 0.2, 4, 3, 0.3);
    for (Eigen::Vector3d& p : m.X) p.z() = 0.04 * std::sin(9.0 * p.x() + 4.0 * p.y());
    const MembraneBlock block(m.quads, m.X, fabric());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Nodes x = transformed(m.X, someRotation() * Eigen::Vector3d(1.15, 0.9, 1.0).asDiagonal(),
                          Eigen::Vector3d(0.2, 0.0, 0.0));
    for (Eigen::Vector3d& p : x) p += 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Nodes f = zeros(x.size());
    block.addInternalForces(x, f);
    double f_max = 0.0;
    for (const Eigen::Vector3d& fi : f) f_max = std::max(f_max, fi.norm());
    // U is a quartic polynomial of x: the central difference error is
    // h²/6·U''' ≈ h²/6·f_max/L² with L ≈ 0.05 m, ≈ 1e-9 f_max at h = 1e-6 m,
    // above cancellation (U·1e-16/h ≈ 1e-10 f_max).
    const double h = 1e-6;
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            Nodes xp = x, xm = x;
            xp[i](k) += h;
            xm[i](k) -= h;
            const double fd = (block.strainEnergy(xp) - block.strainEnergy(xm)) / (2.0 * h);
            EXPECT_NEAR(f[i](k), fd, 1e-7 * f_max) << "node " << i << " component " << k;
        }
    }
}

TEST(MembraneCylinder, PressurisedCylinderCarriesHoopForcePr) {
    // A cylinder of radius R, expanded uniformly to r = λR with no axial
    // stretch: each facet is a rectangle stretched λ along its chord, so the
    // hoop force per unit length is T = t·λ·S₁₁, S₁₁ = E/(1−ν²)·(λ²−1)/2.
    // Membrane equilibrium with an internal pressure p: T = p·r, i.e. the hoop
    // stress σ = p·r/t. On N facets an interior node carries the radial force
    // 2·T·h·sin(π/N) and the pressure on its four facets (chord c = 2r·sin(π/N),
    // axial pitch h) loads it with p·c·h·cos(π/N), so the discrete balance is
    // T = p·r·cos(π/N): the smooth law to within (π/N)²/2.
    const int N = 64, Nz = 4;
    const double R = 0.2, Lz = 0.1, lambda = 1.04;
    const MembraneMaterial mat = fabric();
    Nodes X;
    Quads quads;
    for (int j = 0; j <= Nz; ++j) {
        for (int i = 0; i < N; ++i) {
            const double th = 2.0 * kPi * i / N;
            X.emplace_back(R * std::cos(th), R * std::sin(th), Lz * j / Nz);
        }
    }
    auto id = [&](int i, int j) { return j * N + (i % N); };
    for (int j = 0; j < Nz; ++j) {
        for (int i = 0; i < N; ++i) quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
    const MembraneBlock block(quads, X, mat);
    const Nodes x = transformed(X, Eigen::Vector3d(lambda, lambda, 1.0).asDiagonal(), Eigen::Vector3d::Zero());
    Nodes f = zeros(x.size());
    block.addInternalForces(x, f);

    const double r = lambda * R, h = Lz / Nz;
    const double T = mat.thickness * lambda * mat.youngs_modulus / (1.0 - mat.poisson_ratio * mat.poisson_ratio) *
                     0.5 * (lambda * lambda - 1.0);
    const double c = 2.0 * r * std::sin(kPi / N);
    for (int j = 1; j < Nz; ++j) {
        for (int i = 0; i < N; ++i) {
            const Eigen::Vector3d& p = x[id(i, j)];
            const Eigen::Vector3d e_r = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
            const Eigen::Vector3d& fi = f[id(i, j)];
            // f_int points outward: expanding the ring stores more energy.
            const double p_node = fi.dot(e_r) / (c * h * std::cos(kPi / N));
            EXPECT_NEAR(p_node * r * std::cos(kPi / N), T, 1e-10 * T) << "node " << i << ", " << j;
            EXPECT_NEAR(p_node * r, T, 0.6 * (kPi / N) * (kPi / N) * T);  // smooth σ = p·r/t
            EXPECT_LT((fi - fi.dot(e_r) * e_r).norm(), 1e-10 * fi.norm());  // purely radial
        }
    }
}

TEST(MembraneMass, LumpedMassesSumToTotalMassAndSplitEquallyOnASquare) {
    const MembraneMaterial mat = fabric();
    const Mesh m = sheet(0.3, 0.2, 4, 3, 0.3);
    const MembraneBlock block(m.quads, m.X, mat);
    std::vector<double> mass(m.X.size(), 0.0);
    block.addLumpedMasses(mass);
    double sum = 0.0;
    for (double mi : mass) sum += mi;
    const double expected = mat.density * mat.thickness * 0.3 * 0.2;
    EXPECT_NEAR(sum, expected, 1e-14 * expected);
    EXPECT_NEAR(block.totalMass(), expected, 1e-14 * expected);

    const Nodes X{{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
    const MembraneBlock square({{0, 1, 2, 3}}, X, mat);
    std::vector<double> ms(4, 0.0);
    square.addLumpedMasses(ms);
    for (double mi : ms) EXPECT_NEAR(mi, mat.density * mat.thickness * 0.01 / 4.0, 1e-15);
    EXPECT_NEAR(square.referenceArea(0), 0.01, 1e-16);
}

// Largest ω² of the in-plane linearised lumped-mass element at its reference
// state, and the number of zero-energy in-plane modes; the stiffness comes
// from central differences of the element's own forces (f is quadratic near
// the reference state, so the difference is exact but for round-off).
void inPlaneSpectrum(const Nodes& X, const MembraneMaterial& mat, double& omega2_max, int& zero_modes) {
    const MembraneBlock block({{0, 1, 2, 3}}, X, mat);
    std::vector<double> mass(4, 0.0);
    block.addLumpedMasses(mass);
    Eigen::Matrix<double, 8, 8> K;
    const double h = 1e-7;
    for (int col = 0; col < 8; ++col) {
        Nodes xp = X, xm = X;
        xp[col / 2](col % 2) += h;
        xm[col / 2](col % 2) -= h;
        Nodes fp = zeros(4), fm = zeros(4);
        block.addInternalForces(xp, fp);
        block.addInternalForces(xm, fm);
        for (int row = 0; row < 8; ++row) {
            K(row, col) = (fp[row / 2](row % 2) - fm[row / 2](row % 2)) / (2.0 * h) /
                          std::sqrt(mass[row / 2] * mass[col / 2]);
        }
    }
    const Eigen::Matrix<double, 8, 8> Ks = 0.5 * (K + K.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>> eig(Ks);
    omega2_max = eig.eigenvalues().maxCoeff();
    zero_modes = 0;
    for (int i = 0; i < 8; ++i) zero_modes += std::abs(eig.eigenvalues()(i)) < 1e-8 * omega2_max;
}

TEST(MembraneStableStep, EstimateIsBelowTheElementsLumpedMassLimit) {
    // An explicit step is stable below 2/ω_max; the element bound is an upper
    // bound of the assembled mesh's ω_max.
    const MembraneMaterial mat = fabric();
    const std::vector<Nodes> shapes{
        {{0, 0, 0}, {0.02, 0, 0}, {0.02, 0.02, 0}, {0, 0.02, 0}},              // square
        {{0, 0, 0}, {0.04, 0, 0}, {0.04, 0.01, 0}, {0, 0.01, 0}},              // 4:1 strip
        {{0, 0, 0}, {0.025, 0.003, 0}, {0.02, 0.018, 0}, {-0.004, 0.015, 0}},  // general
    };
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        double w2 = 0.0;
        int zero_modes = 0;
        inPlaneSpectrum(shapes[s], mat, w2, zero_modes);
        // Exactly the three in-plane rigid motions: 2×2 integration leaves no hourglass mode.
        EXPECT_EQ(zero_modes, 3) << "shape " << s;
        const MembraneBlock block({{0, 1, 2, 3}}, shapes[s], mat);
        const double dt = block.stableTimeStep(shapes[s]);
        EXPECT_LT(dt, 2.0 / std::sqrt(w2)) << "shape " << s;
        // …and not wastefully small: within a factor 2 of the element's limit.
        EXPECT_GT(dt, 0.5 * 2.0 / std::sqrt(w2)) << "shape " << s;
    }
    const double c = std::sqrt(2.0e9 / (1.1e3 * (1.0 - 0.09)));
    const MembraneBlock square({{0, 1, 2, 3}}, shapes[0], mat);
    EXPECT_NEAR(square.waveSpeed(), c, 1e-12 * c);
    EXPECT_NEAR(square.characteristicLength(0, shapes[0]), 0.02 / std::sqrt(2.0), 1e-15);
}

// Straightforward evaluation of the header's equations, element by element
// and Gauss point by Gauss point (local frame, J⁻¹, F, E, S, F·S·∂N/∂s), kept
// here to check that the block's restructured kernel computes the same
// forces and energy. Returns U and adds the forces into f.
double referenceInternalForces(const Quads& quads, const Nodes& X, const MembraneMaterial& mat, const Nodes& x,
                               Nodes& f) {
    const double g0 = 1.0 / std::sqrt(3.0);
    const double gxi[4] = {-g0, g0, g0, -g0}, geta[4] = {-g0, -g0, g0, g0};
    const double nxi[4] = {-1, 1, 1, -1}, neta[4] = {-1, -1, 1, 1};
    const double E = mat.youngs_modulus, nu = mat.poisson_ratio, t = mat.thickness;
    double U = 0.0;
    for (const std::array<int, 4>& q : quads) {
        for (int g = 0; g < 4; ++g) {
            Eigen::Matrix<double, 4, 2> dNdxi;
            for (int a = 0; a < 4; ++a) {
                dNdxi(a, 0) = 0.25 * nxi[a] * (1.0 + neta[a] * geta[g]);
                dNdxi(a, 1) = 0.25 * neta[a] * (1.0 + nxi[a] * gxi[g]);
            }
            Eigen::Vector3d Gxi = Eigen::Vector3d::Zero(), Geta = Eigen::Vector3d::Zero();
            for (int a = 0; a < 4; ++a) {
                Gxi += dNdxi(a, 0) * X[q[a]];
                Geta += dNdxi(a, 1) * X[q[a]];
            }
            const Eigen::Vector3d e1 = Gxi.normalized();
            const Eigen::Vector3d e2 = Gxi.cross(Geta).normalized().cross(e1);
            Eigen::Matrix2d J;
            J << e1.dot(Gxi), e1.dot(Geta), e2.dot(Gxi), e2.dot(Geta);
            const Eigen::Matrix<double, 4, 2> dNds = dNdxi * J.inverse();
            const double dA = J.determinant();
            Eigen::Matrix<double, 3, 2> F = Eigen::Matrix<double, 3, 2>::Zero();
            for (int a = 0; a < 4; ++a) F += x[q[a]] * dNds.row(a);
            const Eigen::Matrix2d Eg = 0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity());
            Eigen::Matrix2d S;
            S(0, 0) = E / (1.0 - nu * nu) * (Eg(0, 0) + nu * Eg(1, 1));
            S(1, 1) = E / (1.0 - nu * nu) * (Eg(1, 1) + nu * Eg(0, 0));
            S(0, 1) = S(1, 0) = E / (1.0 + nu) * Eg(0, 1);
            U += 0.5 * t * dA * (S.array() * Eg.array()).sum();
            const Eigen::Matrix<double, 3, 2> P = F * S;
            for (int a = 0; a < 4; ++a) f[q[a]] += t * dA * P * dNds.row(a).transpose();
        }
    }
    return U;
}

// Compares the block with the reference on mesh (quads, X) deformed to x:
// forces to 1e-12 of the largest nodal force, energy to 1e-12 relative.
void expectMatchesReference(const Quads& quads, const Nodes& X, const Nodes& x, const std::string& what) {
    const MembraneMaterial mat = fabric();
    const MembraneBlock block(quads, X, mat);
    Nodes f = zeros(x.size()), f_ref = zeros(x.size());
    const double U = block.addInternalForces(x, f);
    const double U_ref = referenceInternalForces(quads, X, mat, x, f_ref);
    double f_max = 0.0;
    for (const Eigen::Vector3d& fi : f_ref) f_max = std::max(f_max, fi.norm());
    ASSERT_GT(f_max, 0.0) << what;
    ASSERT_GT(U_ref, 0.0) << what;
    for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_LT((f[i] - f_ref[i]).norm(), 1e-12 * f_max) << what << ": node " << i;
    }
    EXPECT_NEAR(U, U_ref, 1e-12 * U_ref) << what;
    EXPECT_NEAR(block.strainEnergy(x), U_ref, 1e-12 * U_ref) << what;
}

TEST(MembraneForces, AgreeWithAStraightforwardEvaluationOfTheEquations) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // A warped, distorted sheet in a large general deformation (stretch,
    // compression, shear, noise), far from the origin.
    Mesh m = sheet(0.3, 0.2, 6, 4, 0.3);
    for (Eigen::Vector3d& p : m.X) p.z() = 0.04 * std::sin(9.0 * p.x() + 4.0 * p.y());
    Eigen::Matrix3d A = someRotation() * Eigen::Vector3d(1.2, 0.85, 1.0).asDiagonal();
    A(0, 1) += 0.3;
    Nodes x = transformed(m.X, A, Eigen::Vector3d(110.0, -2.0, 0.5));
    for (Eigen::Vector3d& p : x) p += 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    expectMatchesReference(m.quads, m.X, x, "warped sheet");

    // A ring of non-planar quads (a tyre-like torus sector), inflated unevenly.
    Nodes X;
    Quads quads;
    const int N = 24, M = 8;
    for (int i = 0; i < N; ++i) {
        for (int j = 0; j < M; ++j) {
            const double th = 2.0 * kPi * i / N, ph = 2.0 * kPi * j / M;
            X.emplace_back((0.2 + 0.08 * std::cos(ph)) * std::cos(th), (0.2 + 0.08 * std::cos(ph)) * std::sin(th),
                           0.08 * std::sin(ph));
        }
    }
    for (int i = 0; i < N; ++i) {
        for (int j = 0; j < M; ++j) {
            quads.push_back({i * M + j, ((i + 1) % N) * M + j, ((i + 1) % N) * M + (j + 1) % M, i * M + (j + 1) % M});
        }
    }
    Nodes y;
    for (const Eigen::Vector3d& p : X) {
        y.push_back(Eigen::Vector3d(1.05 * p.x(), 1.03 * p.y(), 0.97 * p.z()) +
                    0.003 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    expectMatchesReference(quads, X, y, "torus");
}

TEST(MembraneForces, DoNotDependOnTheQuadsNodeOrder) {
    // The header: the orientation only fixes the local frame. Reversing every
    // quad and starting it at another corner gives the same forces and energy.
    Mesh m = sheet(0.3, 0.2, 4, 3, 0.3);
    for (Eigen::Vector3d& p : m.X) p.z() = 0.03 * std::cos(7.0 * p.x() - 5.0 * p.y());
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Nodes x = transformed(m.X, someRotation() * Eigen::Vector3d(1.1, 0.95, 1.0).asDiagonal(), Eigen::Vector3d::Zero());
    for (Eigen::Vector3d& p : x) p += 0.005 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Quads other;
    for (const std::array<int, 4>& q : m.quads) other.push_back({q[1], q[0], q[3], q[2]});
    const MembraneBlock a(m.quads, m.X, fabric()), b(other, m.X, fabric());
    Nodes fa = zeros(x.size()), fb = zeros(x.size());
    const double Ua = a.addInternalForces(x, fa), Ub = b.addInternalForces(x, fb);
    double f_max = 0.0;
    for (const Eigen::Vector3d& fi : fa) f_max = std::max(f_max, fi.norm());
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((fa[i] - fb[i]).norm(), 1e-12 * f_max) << "node " << i;
    EXPECT_NEAR(Ua, Ub, 1e-12 * Ua);
}

// The vectorised kernels (groups of detail::kMembraneLanes quads, the last
// group padded with copies of the last quad) against their scalar
// instantiation, quad by quad (detail::membraneScalarInternalForces): a
// randomly distorted, warped sheet of nx×ny quads, stretched, sheared and
// perturbed; forces added into non-zero f. `reversed` numbers the nodes
// backwards, so that the node array's last node (whose gather is guarded
// against reading past the array) is in the first group instead of the last.
void expectVectorisedMatchesScalar(int nx, int ny, bool reversed, unsigned seed) {
    const std::string what = std::to_string(nx) + "x" + std::to_string(ny) + (reversed ? " reversed" : "");
    Mesh m = sheet(0.05 * nx, 0.04 * ny, nx, ny, 0.3, seed);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Vector3d& p : m.X) p.z() = 0.01 * u(rng);
    Quads quads = m.quads;
    Nodes X = m.X;
    if (reversed) {
        const int N = static_cast<int>(X.size());
        std::reverse(X.begin(), X.end());
        for (std::array<int, 4>& q : quads)
            for (int& a : q) a = N - 1 - a;
    }
    const MembraneBlock block(quads, X, fabric());
    Eigen::Matrix3d A = someRotation() * Eigen::Vector3d(1.25, 0.9, 1.0).asDiagonal();
    A(0, 1) += 0.2;
    Nodes x = transformed(X, A, Eigen::Vector3d(3.0, -1.0, 0.5));
    for (Eigen::Vector3d& p : x) p += 0.004 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Nodes f0(x.size());
    for (Eigen::Vector3d& fi : f0) fi = 1e3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Nodes f = f0, f_scalar = f0;
    const double U = block.addInternalForces(x, f);
    const double U_scalar = detail::membraneScalarInternalForces(block, x, f_scalar);
    double f_max = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) f_max = std::max(f_max, (f_scalar[i] - f0[i]).norm());
    ASSERT_GT(f_max, 1e4) << what;  // a large deformation: forces far above the initial 1e3
    ASSERT_GT(U_scalar, 0.0) << what;
    for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_LT((f[i] - f_scalar[i]).norm(), 1e-12 * f_max) << what << ": node " << i;
    }
    EXPECT_NEAR(U, U_scalar, 1e-12 * U_scalar) << what;
    EXPECT_NEAR(block.strainEnergy(x), U_scalar, 1e-12 * U_scalar) << what;
    EXPECT_NEAR(detail::membraneScalarStrainEnergy(block, x), U_scalar, 1e-12 * U_scalar) << what;
}

TEST(MembraneVectorised, MatchesScalarKernelWithPaddedLastGroup) {
    constexpr int kL = detail::kMembraneLanes;
    static_assert((7 * 5) % kL != 0 && 7 * 5 > 2 * kL, "several groups, the last one padded");
    static_assert(5 < kL, "a single, padded group");
    test_support::forEachSimdTarget([] {
        expectVectorisedMatchesScalar(7, 5, false, 41);
        expectVectorisedMatchesScalar(7, 5, true, 42);
        expectVectorisedMatchesScalar(5, 1, false, 43);
        expectVectorisedMatchesScalar(5, 1, true, 44);
        expectVectorisedMatchesScalar(1, 1, false, 45);
        expectVectorisedMatchesScalar(4, 2 * kL / 4, false, 46);  // whole groups only
    });
}

TEST(MembraneVectorised, EveryQuadCountsOnceInTheLastGroup) {
    // n quads, one per block of the same sheet, against the block of all n:
    // the padded lanes of the last group must add neither energy nor force.
    test_support::forEachSimdTarget([] {
    for (int n : {1, 5, 3, detail::kMembraneLanes + 3}) {
        const Mesh m = sheet(0.04 * n, 0.05, n, 1, 0.3, 50 + n);
        const MembraneBlock block(m.quads, m.X, fabric());
        const Nodes x = transformed(m.X, Eigen::Vector3d(1.1, 0.97, 1.0).asDiagonal(), Eigen::Vector3d::Zero());
        Nodes f = zeros(x.size()), f_sum = zeros(x.size());
        const double U = block.addInternalForces(x, f);
        double U_sum = 0.0;
        for (const std::array<int, 4>& q : m.quads) {
            const MembraneBlock one({q}, m.X, fabric());
            U_sum += one.addInternalForces(x, f_sum);
        }
        double f_max = 0.0;
        for (const Eigen::Vector3d& fi : f_sum) f_max = std::max(f_max, fi.norm());
        for (std::size_t i = 0; i < x.size(); ++i)
            EXPECT_LT((f[i] - f_sum[i]).norm(), 1e-12 * f_max) << n << " quads: node " << i;
        EXPECT_NEAR(U, U_sum, 1e-12 * U_sum) << n;
    }
    });
}

TEST(MembraneValidation, RejectsNodeArraysOfTheWrongSize) {
    const Mesh m = sheet(0.2, 0.1, 2, 1, 0.0);
    const MembraneBlock block(m.quads, m.X, fabric());
    Nodes f = zeros(m.X.size()), shorter = zeros(m.X.size() - 1);
    const std::string forces = "MembraneBlock::addInternalForces: x and f_int need 6 nodes";
    const std::string energy = "MembraneBlock::strainEnergy: x needs 6 nodes";
    for (auto call : {std::function<void()>([&] { block.addInternalForces(shorter, f); }),
                      std::function<void()>([&] { block.addInternalForces(m.X, shorter); }),
                      std::function<void()>([&] { detail::membraneScalarInternalForces(block, shorter, f); })}) {
        try {
            call();
            ADD_FAILURE() << "no exception";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()), forces);
        }
    }
    for (auto call : {std::function<void()>([&] { block.strainEnergy(shorter); }),
                      std::function<void()>([&] { detail::membraneScalarStrainEnergy(block, shorter); })}) {
        try {
            call();
            ADD_FAILURE() << "no exception";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()), energy);
        }
    }
}

TEST(MembraneValidation, RejectsDegenerateQuadsNamingTheElement) {
    const Nodes X{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}};
    const MembraneMaterial mat = fabric();
    // Element 1 has its nodes on a line: zero area.
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}, {1, 4, 5, 4}}, X, mat); }, "element 1");
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}, {1, 4, 5, 4}}, X, mat); }, "zero reference area");
    // Element 1 is a bow tie (two edges crossing): folded.
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}, {1, 4, 2, 6}}, X, mat); }, "element 1");
    // A node index outside the node array.
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 7}}, X, mat); }, "element 0 node 3 = 7");
    // A non-planar quad is a valid membrane.
    const Nodes warped{{0, 0, 0}, {1, 0, 0.2}, {1, 1, 0}, {0, 1, 0.2}};
    EXPECT_NO_THROW(MembraneBlock({{0, 1, 2, 3}}, warped, mat));
}

TEST(MembraneValidation, RejectsInvalidMaterialNamingTheParameter) {
    const Nodes X{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    auto with = [&](auto edit) {
        MembraneMaterial m = fabric();
        edit(m);
        return m;
    };
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}}, X, with([](MembraneMaterial& m) { m.youngs_modulus = 0; })); },
                     "youngs_modulus");
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}}, X, with([](MembraneMaterial& m) { m.poisson_ratio = 0.6; })); },
                     "poisson_ratio");
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}}, X, with([](MembraneMaterial& m) { m.thickness = -1e-3; })); },
                     "thickness");
    expectThrowsWith([&] { MembraneBlock({{0, 1, 2, 3}}, X, with([](MembraneMaterial& m) { m.density = 0; })); },
                     "density");
}

}  // namespace
}  // namespace catapult::fe
