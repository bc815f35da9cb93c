// Unit and convergence tests of the tyre's gas cavity (subsystems/fe/gas_cavity.h):
// the exact volume of bilinear-faced closed surfaces, second-order convergence
// on curved ones, the adiabatic law of Eq. 22, pressure loads as the exact
// gradient of the volume, their zero resultant on a closed surface, and the
// pressure work against the gas energy. Expectations come from closed forms
// computed here, except where a test compares one method with another.
#include "subsystems/fe/gas_cavity.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace catapult::fe {
namespace {

using test_support::expectThrowsWith;
using test_support::kPi;
using test_support::Nodes;
using test_support::Quads;

struct Surface {
    Nodes x;
    Quads quads;
};

// The surface of the cube [−1, 1]³ with n×n quads per face, outward normals
// (counter-clockwise seen from outside). Grid line k sits at coordinate
// spacing(k/n) ∈ [−1, 1], so the spacing can be made non-uniform.
Surface cubeSurface(int n, const std::function<double(double)>& spacing = [](double s) { return 2.0 * s - 1.0; }) {
    Surface S;
    std::map<std::tuple<int, int, int>, int> index;
    auto node = [&](int i, int j, int k) {
        const std::tuple<int, int, int> key(i, j, k);
        const auto it = index.find(key);
        if (it != index.end()) return it->second;
        const int id = static_cast<int>(S.x.size());
        S.x.emplace_back(spacing(double(i) / n), spacing(double(j) / n), spacing(double(k) / n));
        index.emplace(key, id);
        return id;
    };
    for (int axis = 0; axis < 3; ++axis) {
        const int b = (axis + 1) % 3, c = (axis + 2) % 3;  // e_b × e_c = e_axis
        for (int side : {0, n}) {
            for (int p = 0; p < n; ++p) {
                for (int q = 0; q < n; ++q) {
                    std::array<int, 4> ids;
                    const int pb[4] = {p, p + 1, p + 1, p};
                    const int qc[4] = {q, q, q + 1, q + 1};
                    for (int a = 0; a < 4; ++a) {
                        int ijk[3];
                        ijk[axis] = side;
                        ijk[b] = pb[a];
                        ijk[c] = qc[a];
                        ids[a] = node(ijk[0], ijk[1], ijk[2]);
                    }
                    if (side == 0) std::swap(ids[1], ids[3]);  // the −axis face looks the other way
                    S.quads.push_back(ids);
                }
            }
        }
    }
    return S;
}

// A torus of tube radius r around a circle of radius R0 in the xy plane,
// nu×nv quads, outward normals.
Surface torus(double R0, double r, int nu, int nv) {
    Surface S;
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
            const double u = 2.0 * kPi * i / nu, v = 2.0 * kPi * j / nv;
            S.x.emplace_back((R0 + r * std::cos(v)) * std::cos(u), (R0 + r * std::cos(v)) * std::sin(u),
                             r * std::sin(v));
        }
    }
    auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
    // ∂x/∂u × ∂x/∂v = (cos v·e_ρ + sin v·e_z)·|…| points out of the tube.
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) S.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
    return S;
}

GasCavityParams tyreGas() {
    GasCavityParams p;
    p.initial_pressure = 2.5e6;
    p.gamma = 1.4;
    p.ambient_pressure = 101325.0;
    return p;
}

Nodes zeros(std::size_t n) { return Nodes(n, Eigen::Vector3d::Zero()); }

void perturb(Nodes& x, double amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Vector3d& p : x) p += amplitude * Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(GasCavityVolume, CubeIsExactForAnySpacingAndPlace) {
    // A 0.3 m cube (side 2 scaled by 0.15) with graded grid lines, moved to
    // x = 110 m along the deck: V = 0.027 m³ to round-off.
    const Surface S = cubeSurface(5, [](double s) { return -1.0 + 2.0 * s * s; });
    Nodes x;
    for (const Eigen::Vector3d& p : S.x) x.push_back(0.15 * p + Eigen::Vector3d(110.0, -3.0, 0.4));
    const GasCavity gas(S.quads, {}, x, tyreGas());
    EXPECT_NEAR(gas.volume(x), 0.027, 1e-15);
    EXPECT_NEAR(gas.initialVolume(), 0.027, 1e-15);
}

// Volume of the trilinear hexahedron x(ξ) = Σ N_a(ξ)·x_a on [0,1]³: ∫det J.
// Each column of J is bilinear in the other two coordinates, so det J has
// degree ≤ 2 per coordinate and 2-point Gauss per direction is exact.
double trilinearHexVolume(const Eigen::Vector3d c[8]) {
    // Corner a has (ξ, η, ζ) = (a&1, (a>>1)&1, (a>>2)&1).
    const double gp[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    double V = 0.0;
    for (double xi : gp) {
        for (double eta : gp) {
            for (double zeta : gp) {
                Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
                for (int a = 0; a < 8; ++a) {
                    const double s[3] = {double(a & 1), double((a >> 1) & 1), double((a >> 2) & 1)};
                    const double f[3] = {s[0] ? xi : 1 - xi, s[1] ? eta : 1 - eta, s[2] ? zeta : 1 - zeta};
                    const double sg[3] = {s[0] ? 1.0 : -1.0, s[1] ? 1.0 : -1.0, s[2] ? 1.0 : -1.0};
                    J.col(0) += sg[0] * f[1] * f[2] * c[a];
                    J.col(1) += sg[1] * f[0] * f[2] * c[a];
                    J.col(2) += sg[2] * f[0] * f[1] * c[a];
                }
                V += 0.125 * J.determinant();
            }
        }
    }
    return V;
}

TEST(GasCavityVolume, HexahedronWithWarpedFacesIsExact) {
    // On every SIMD target (the face loops are kernels, kernels.h).
    test_support::forEachSimdTarget([] {
        // Six non-planar bilinear faces: the divergence-theorem volume must equal
        // the trilinear hexahedron's ∫det J, which splitting faces into triangles
        // would miss by O(warp).
        Eigen::Vector3d c[8];
        for (int a = 0; a < 8; ++a) c[a] = Eigen::Vector3d(a & 1, (a >> 1) & 1, (a >> 2) & 1);
        Nodes x(c, c + 8);
        perturb(x, 0.2, 3);
        for (int a = 0; a < 8; ++a) c[a] = x[a];
        // Faces of the unit hexahedron, outward.
        const Quads faces{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        const GasCavity gas(faces, {}, x, tyreGas());
        const double V = trilinearHexVolume(c);
        EXPECT_NEAR(gas.volume(x), V, 1e-14) << "trilinear volume " << V;
        // The faces really are warped: a split into triangles along one diagonal differs.
        double V_tri = 0.0;
        for (const std::array<int, 4>& q : faces) {
            V_tri += x[q[0]].dot(x[q[1]].cross(x[q[2]])) / 6.0 + x[q[0]].dot(x[q[2]].cross(x[q[3]])) / 6.0;
        }
        EXPECT_GT(std::abs(V_tri - V), 1e-4);
    });
}

// Observed orders of convergence of the volume of meshes n, 2n, 4n, … of a
// smooth closed shape against its exact volume.
std::vector<double> observedOrders(const std::function<Surface(int)>& mesh, double V_exact,
                                   const std::vector<int>& ns) {
    std::vector<double> err;
    for (int n : ns) {
        const Surface S = mesh(n);
        const GasCavity gas(S.quads, {}, S.x, tyreGas());
        err.push_back(std::abs(gas.volume(S.x) - V_exact));
    }
    std::vector<double> orders;
    for (std::size_t i = 1; i < err.size(); ++i) orders.push_back(std::log2(err[i - 1] / err[i]));
    return orders;
}

TEST(GasCavityVolume, SphereConvergesAtSecondOrder) {
    const double R = 0.3;
    auto sphere = [R](int n) {
        Surface S = cubeSurface(n, [](double s) { return std::tan(kPi / 4.0 * (2.0 * s - 1.0)); });
        for (Eigen::Vector3d& p : S.x) p = R * p.normalized();
        return S;
    };
    const std::vector<double> orders = observedOrders(sphere, 4.0 / 3.0 * kPi * R * R * R, {4, 8, 16, 32});
    // The error is a·h² + O(h⁴), so the observed order tends to 2 from below
    // like 2 − O(h²): within 0.06 on the coarsest pair, 0.01 on the finest.
    for (double p : orders) EXPECT_NEAR(p, 2.0, 0.06) << "observed order";
    EXPECT_NEAR(orders.back(), 2.0, 0.01) << "observed order on the finest pair";
}

TEST(GasCavityVolume, TorusConvergesAtSecondOrder) {
    // A tyre-like torus: V = 2π²·R₀·r².
    const double R0 = 0.2, r = 0.08;
    auto mesh = [&](int n) { return torus(R0, r, 2 * n, n); };
    const std::vector<double> orders = observedOrders(mesh, 2.0 * kPi * kPi * R0 * r * r, {8, 16, 32, 64});
    // The error is a·h² + O(h⁴), so the observed order tends to 2 from below
    // like 2 − O(h²): within 0.06 on the coarsest pair, 0.01 on the finest.
    for (double p : orders) EXPECT_NEAR(p, 2.0, 0.06) << "observed order";
    EXPECT_NEAR(orders.back(), 2.0, 0.01) << "observed order on the finest pair";
}

TEST(GasCavityPressure, AdiabaticLawHoldsUnderPrescribedVolumeChange) {
    const Surface S = torus(0.2, 0.08, 32, 16);
    const GasCavityParams p = tyreGas();
    const GasCavity gas(S.quads, {}, S.x, p);
    const double V0 = gas.initialVolume();
    const double C = p.initial_pressure * std::pow(V0, 1.4);
    Nodes f = zeros(S.x.size());
    EXPECT_NEAR(gas.addPressureForces(S.x, f).pressure, p.initial_pressure, 1e-9 * p.initial_pressure);
    // A flattening like a loaded tyre's, and uniform growth and shrinkage.
    for (double squash : {0.95, 0.8, 1.0}) {
        for (double scale : {0.9, 1.0, 1.1}) {
            Nodes x;
            for (const Eigen::Vector3d& q : S.x) x.emplace_back(scale * q.x(), scale * q.y(), scale * squash * q.z());
            Nodes fx = zeros(x.size());
            const GasCavityState st = gas.addPressureForces(x, fx);
            EXPECT_NEAR(st.volume, V0 * scale * scale * scale * squash, 1e-12 * V0);  // affine map
            EXPECT_NEAR(st.pressure * std::pow(st.volume, 1.4), C, 1e-9 * C)
                << "squash " << squash << " scale " << scale;
        }
    }
}

TEST(GasCavityPressure, PressureForceIsPressureTimesCentralDifferenceOfVolume) {
    // On every SIMD target (the face loops are kernels, kernels.h).
    test_support::forEachSimdTarget([] {
        Surface S = cubeSurface(3, [](double s) { return std::tan(kPi / 4.0 * (2.0 * s - 1.0)); });
        for (Eigen::Vector3d& q : S.x) q = 0.25 * q.normalized();
        const GasCavity gas(S.quads, {}, S.x, tyreGas());
        Nodes x = S.x;
        perturb(x, 0.02, 5);  // non-planar faces
        Nodes f = zeros(x.size());
        const GasCavityState st = gas.addPressureForces(x, f);
        const double dp = st.pressure - tyreGas().ambient_pressure;
        // V is cubic in x: the central difference is exact but for h²/6·V''' ≈
        // h²·(face size) ≈ 1e-14 m² at h = 1e-6 m, and round-off V·1e-16/h ≈ 1e-12 m².
        const double h = 1e-6;
        double g_max = 0.0;
        for (const Eigen::Vector3d& fi : f) g_max = std::max(g_max, fi.norm() / dp);
        for (std::size_t i = 0; i < x.size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                Nodes xp = x, xm = x;
                xp[i](k) += h;
                xm[i](k) -= h;
                const double dVdx = (gas.volume(xp) - gas.volume(xm)) / (2.0 * h);
                EXPECT_NEAR(f[i](k), dp * dVdx, 1e-8 * dp * g_max) << "node " << i << " component " << k;
            }
        }
        Nodes g = zeros(x.size());
        EXPECT_NEAR(gas.addVolumeGradient(x, g), st.volume, 1e-17);
        for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((dp * g[i] - f[i]).norm(), 1e-12 * dp * g_max);
    });
}

TEST(GasCavityPressure, PressureLoadsOnAClosedSurfaceHaveNoResultantNorMoment) {
    // Uniform pressure on a closed surface: ∮n dA = 0 and ∮x×n dA = 0, exactly
    // for bilinear faces; here on a warped torus far from the origin.
    Surface S = torus(0.2, 0.08, 24, 12);
    for (Eigen::Vector3d& q : S.x) q += Eigen::Vector3d(110.0, 1.5, 0.3);
    perturb(S.x, 0.005, 9);
    const GasCavity gas(S.quads, {}, S.x, tyreGas());
    Nodes f = zeros(S.x.size());
    gas.addPressureForces(S.x, f);
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero(), F_abs = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < f.size(); ++i) {
        F += f[i];
        M += (S.x[i] - Eigen::Vector3d(110.0, 1.5, 0.3)).cross(f[i]);
        F_abs += f[i].cwiseAbs();
    }
    // Round-off: ~1e-15 per nodal force summed over ~300 nodes.
    EXPECT_LT(F.norm(), 1e-12 * F_abs.norm()) << F.transpose();
    EXPECT_LT(M.norm(), 1e-12 * F_abs.norm() * 0.3) << M.transpose();
}

TEST(GasCavityPressure, RimFacesCarryThePressureOnTheRim) {
    // A box whose floor (z = −1, normal −z, area 4) is the rim: its load is
    // (P − P_amb)·4·(−e_z), and the wall takes the opposite.
    const Surface S = cubeSurface(2);
    Quads wall, rim;
    for (const std::array<int, 4>& q : S.quads) {
        bool floor = true;
        for (int n : q) floor = floor && S.x[n].z() == -1.0;
        (floor ? rim : wall).push_back(q);
    }
    ASSERT_EQ(rim.size(), 4u);
    const GasCavity gas(wall, rim, S.x, tyreGas());
    Nodes f = zeros(S.x.size());
    const GasCavityState st = gas.addPressureForces(S.x, f);
    const double dp = 2.5e6 - 101325.0;
    EXPECT_NEAR(st.volume, 8.0, 1e-14);
    EXPECT_NEAR(st.rim_force.z(), -4.0 * dp, 1e-9 * dp);
    EXPECT_NEAR(st.rim_force.x(), 0.0, 1e-9 * dp);
    EXPECT_NEAR(st.rim_force.y(), 0.0, 1e-9 * dp);
}

// Simpson over [0, 1] with n (even) intervals.
double simpson(const std::function<double(double)>& g, int n) {
    const double h = 1.0 / n;
    double s = g(0.0) + g(1.0);
    for (int i = 1; i < n; ++i) s += g(i * h) * (i % 2 ? 4.0 : 2.0);
    return s * h / 3.0;
}

TEST(GasCavityPressure, PressureWorkOverAMotionEqualsLossOfPotential) {
    // x(s) = x₀ + s·D(x₀), s ∈ [0, 1]: a smooth non-affine squash and bulge of
    // a torus. The loads' work ∫ f·dx/ds ds must equal −ΔΠ = −Δ(E_gas + P_amb·V),
    // and with P_amb = 0, −ΔE_gas with E_gas = P·V/(γ − 1).
    const Surface S = torus(0.2, 0.08, 24, 12);
    auto D = [](const Eigen::Vector3d& q) {
        return Eigen::Vector3d(0.02 * std::sin(5.0 * q.z()) + 0.03 * q.x(), -0.01 * q.y() * q.y(),
                               -0.25 * q.z() + 0.01 * std::cos(3.0 * q.x()));
    };
    for (double p_amb : {101325.0, 0.0}) {
        GasCavityParams p = tyreGas();
        p.ambient_pressure = p_amb;
        const GasCavity gas(S.quads, {}, S.x, p);
        auto at = [&](double s) {
            Nodes x;
            for (const Eigen::Vector3d& q : S.x) x.push_back(q + s * D(q));
            return x;
        };
        auto power = [&](double s) {
            const Nodes x = at(s);
            Nodes f = zeros(x.size());
            gas.addPressureForces(x, f);
            double P = 0.0;
            for (std::size_t i = 0; i < x.size(); ++i) P += f[i].dot(D(S.x[i]));
            return P;
        };
        const double W = simpson(power, 200);
        const double V0 = gas.volume(at(0.0)), V1 = gas.volume(at(1.0));
        ASSERT_LT(V1, 0.8 * V0);  // a real compression
        const double dPi = gas.potentialEnergy(V1) - gas.potentialEnergy(V0);
        // Simpson with 200 intervals of a smooth power: error ≪ 1e-8 relative.
        EXPECT_NEAR(W, -dPi, 1e-8 * std::abs(dPi)) << "P_amb = " << p_amb;
        if (p_amb == 0.0) {
            const double P0 = p.initial_pressure, P1 = P0 * std::pow(V0 / V1, 1.4);
            const double dE = (P1 * V1 - P0 * V0) / 0.4;
            EXPECT_NEAR(W, -dE, 1e-8 * std::abs(dE));
        }
    }
}

// The header's formulas evaluated as written (b, c, d, the weights α_a, β_a,
// V = ⅓·Σ (x_a − o)·g_a about the mean of the surface's nodes), kept here to
// check the restructured kernels: adds ∂V/∂x into dVdx, Σ g_a of the faces
// flagged in is_rim into rim_g and Σ |g_a| of them into rim_abs, and returns V.
double referenceVolumeGradient(const Quads& faces, const std::vector<bool>& is_rim, const Nodes& x, Nodes& dVdx,
                               Eigen::Vector3d& rim_g, double& rim_abs) {
    std::vector<int> nodes;
    for (const std::array<int, 4>& q : faces) nodes.insert(nodes.end(), q.begin(), q.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    Eigen::Vector3d o = Eigen::Vector3d::Zero();
    for (int n : nodes) o += x[n];
    o /= static_cast<double>(nodes.size());
    const double alpha[4] = {1.0 / 12, 1.0 / 6, 1.0 / 6, 1.0 / 12}, beta[4] = {1.0 / 12, 1.0 / 12, 1.0 / 6, 1.0 / 6};
    double flux = 0.0;
    rim_g.setZero();
    rim_abs = 0.0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const std::array<int, 4>& q = faces[f];
        const Eigen::Vector3d b = x[q[1]] - x[q[0]], c = x[q[3]] - x[q[0]];
        const Eigen::Vector3d d = x[q[0]] - x[q[1]] + x[q[2]] - x[q[3]];
        for (int a = 0; a < 4; ++a) {
            const Eigen::Vector3d g = 0.25 * b.cross(c) + alpha[a] * b.cross(d) + beta[a] * d.cross(c);
            flux += (x[q[a]] - o).dot(g);
            dVdx[q[a]] += g;
            if (is_rim[f]) {
                rim_g += g;
                rim_abs += g.norm();
            }
        }
    }
    return flux / 3.0;
}

TEST(GasCavityPressure, AgreesWithAStraightforwardEvaluationOfTheEquations) {
    // On every SIMD target (the face loops are kernels, kernels.h).
    test_support::forEachSimdTarget([] {
        // A warped torus far from the origin, its lowest band of faces the rim.
        Surface S = torus(0.2, 0.08, 32, 12);
        perturb(S.x, 0.004, 17);
        for (Eigen::Vector3d& q : S.x) q += Eigen::Vector3d(110.0, -1.5, 0.3);
        Quads wall, rim, all;
        for (std::size_t f = 0; f < S.quads.size(); ++f) (f % 12 == 6 ? rim : wall).push_back(S.quads[f]);
        all = wall;
        all.insert(all.end(), rim.begin(), rim.end());
        std::vector<bool> is_rim(all.size(), false);
        std::fill(is_rim.begin() + static_cast<long>(wall.size()), is_rim.end(), true);
        const GasCavity gas(wall, rim, S.x, tyreGas());

        Nodes x = S.x;
        perturb(x, 0.003, 19);
        Nodes g_ref = zeros(x.size());
        Eigen::Vector3d rim_g;
        double rim_abs = 0.0;
        const double V_ref = referenceVolumeGradient(all, is_rim, x, g_ref, rim_g, rim_abs);
        double g_max = 0.0;
        for (const Eigen::Vector3d& gi : g_ref) g_max = std::max(g_max, gi.norm());

        EXPECT_NEAR(gas.volume(x), V_ref, 1e-13 * V_ref);
        Nodes g = zeros(x.size());
        EXPECT_NEAR(gas.addVolumeGradient(x, g), V_ref, 1e-13 * V_ref);
        for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LT((g[i] - g_ref[i]).norm(), 1e-13 * g_max) << "node " << i;

        Nodes f = zeros(x.size());
        const GasCavityState st = gas.addPressureForces(x, f);
        const double P = tyreGas().initial_pressure * std::pow(gas.initialVolume() / V_ref, tyreGas().gamma);
        const double dp = P - tyreGas().ambient_pressure;
        EXPECT_NEAR(st.volume, V_ref, 1e-13 * V_ref);
        EXPECT_NEAR(st.pressure, P, 1e-12 * P);
        for (std::size_t i = 0; i < x.size(); ++i) {
            EXPECT_LT((f[i] - dp * g_ref[i]).norm(), 1e-12 * dp * g_max) << "node " << i;
        }
        // The rim band's loads nearly cancel around the ring: compare against
        // the scale of the terms summed, not the small resultant.
        EXPECT_LT((st.rim_force - dp * rim_g).norm(), 1e-13 * dp * rim_abs);
    });
}

TEST(GasCavityValidation, RejectsOpenReversedAndMisorientedSurfaces) {
    const Surface S = cubeSurface(2);
    Quads open(S.quads.begin() + 1, S.quads.end());
    expectThrowsWith([&] { GasCavity(open, {}, S.x, tyreGas()); }, "not closed");
    Quads reversed = S.quads;
    for (std::array<int, 4>& q : reversed) std::swap(q[1], q[3]);
    expectThrowsWith([&] { GasCavity(reversed, {}, S.x, tyreGas()); }, "normals must point out of the gas");
    Quads one_flipped = S.quads;
    std::swap(one_flipped[5][1], one_flipped[5][3]);
    expectThrowsWith([&] { GasCavity(one_flipped, {}, S.x, tyreGas()); }, "same direction");
    Quads bad_index = S.quads;
    bad_index[2][0] = 1000;
    expectThrowsWith([&] { GasCavity(bad_index, {}, S.x, tyreGas()); }, "wall face 2 node 0 = 1000");
}

TEST(GasCavityValidation, RejectsInvalidParametersNamingThem) {
    const Surface S = cubeSurface(1);
    GasCavityParams p = tyreGas();
    p.gamma = 1.0;
    expectThrowsWith([&] { GasCavity(S.quads, {}, S.x, p); }, "gamma");
    p = tyreGas();
    p.initial_pressure = 0.0;
    expectThrowsWith([&] { GasCavity(S.quads, {}, S.x, p); }, "initial_pressure");
    p = tyreGas();
    p.ambient_pressure = -1.0;
    expectThrowsWith([&] { GasCavity(S.quads, {}, S.x, p); }, "ambient_pressure");
}

}  // namespace
}  // namespace catapult::fe
