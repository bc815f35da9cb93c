// Tests of the tyre mesh generator (subsystems/fe/tyre_mesh.h): the section
// meets the tyre's dimensions, its closed-form volumes agree with an
// independent quadrature, every element is right-handed, the counts and
// numbering are as stated, the rubber and gas volumes converge at second
// order, the gas boundary is a closed, consistently oriented surface, and the
// rim and tread node sets are where the header says. Jacobians, volumes and
// edge checks are computed here from the trilinear hexahedron by hand, never
// by calling the generator's own helpers.
#include "subsystems/fe/tyre_mesh.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include "tests/fe/hex_measures.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace catapult::fe {
namespace {

using test_support::kPi;

// The nose tyre 22×6.6-10 (the struct defaults) and the main tyre
// 30×11.5-14.5 of parameters.md, with assumed rubber thicknesses.
TyreGeometry noseTyre() {
    return TyreGeometry{};
}

TyreGeometry mainTyre() {
    TyreGeometry g;
    g.outer_radius = 0.381;
    g.rim_radius = 0.184;
    g.section_width = 0.292;
    g.tread_thickness = 0.025;
    g.carcass_thickness = 0.012;
    return g;
}

TyreGeometry withCounts(TyreGeometry g, int around, int across, int through) {
    g.elements_around = around;
    g.elements_across = across;
    g.elements_through = through;
    return g;
}

double radius(const Eigen::Vector3d& p) {
    return std::hypot(p.x(), p.y());
}

using namespace test_meshes;  // kSign, cornerWithSigns, cornerJacobians, hexVolume

double meshRubberVolume(const TyreMesh& m) {
    double v = 0;
    for (const auto& h : m.hexahedra) v += hexVolume(m.nodes, h);
    return v;
}

// (1/3)∮x·n dA over the quads split into triangles (0,1,2) and (0,2,3); for a
// triangle (a, b, c) this is det[a, b, c]/6.
double enclosedVolume(const std::vector<Eigen::Vector3d>& x,
                      const std::vector<std::array<int, 4>>& quads) {
    double v = 0;
    auto tri = [&](int a, int b, int c) { return x[a].dot(x[b].cross(x[c])) / 6.0; };
    for (const auto& q : quads) v += tri(q[0], q[1], q[2]) + tri(q[0], q[2], q[3]);
    return v;
}

std::vector<std::array<int, 4>> cavitySurface(const TyreMesh& m) {
    std::vector<std::array<int, 4>> s = m.inner_quads;
    s.insert(s.end(), m.rim_quads.begin(), m.rim_quads.end());
    return s;
}

// Closed form of the header: I = ∫ρ² dz along an arc from −φ_b to φ_b.
double arcIntegral(const SectionArc& a) {
    const double s = std::sin(a.bead_angle), c = std::cos(a.bead_angle);
    return a.axial *
           (2 * a.centre * a.centre * s + 2 * a.centre * a.radial * (a.bead_angle + s * c) +
            2 * a.radial * a.radial * (s - s * s * s / 3));
}

// Independent of Green's theorem: V = ∫π(ρ_top² − ρ_bottom²) dz over the
// region inside an arc and above the rim seat ρ = r_rim for |z| ≤ z_seat, with
// z = C·sin ψ (smooth in ψ), composite Simpson on [0, ψ_seat] and
// [ψ_seat, π/2], doubled for the two halves.
double revolvedByQuadrature(const SectionArc& a, double r_rim, double z_seat) {
    auto integrand = [&](double psi, bool on_seat) {
        const double top = a.centre + a.radial * std::cos(psi);
        const double bottom = on_seat ? r_rim : a.centre - a.radial * std::cos(psi);
        return kPi * (top * top - bottom * bottom) * a.axial * std::cos(psi);
    };
    auto simpson = [&](double lo, double hi, bool on_seat) {
        const int n = 4000;
        const double h = (hi - lo) / n;
        double sum = integrand(lo, on_seat) + integrand(hi, on_seat);
        for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(lo + k * h, on_seat);
        return sum * h / 3.0;
    };
    const double psi_seat = std::asin(z_seat / a.axial);
    return 2.0 * (simpson(0.0, psi_seat, true) + simpson(psi_seat, 0.5 * kPi, false));
}

struct Expected {
    double rubber, cavity;
};

Expected closedFormVolumes(const TyreGeometry& g) {
    const TyreSection s = tyreSection(g);
    const double r = g.rim_radius, b = s.rim_width, zb = s.inner_bead_z;
    const double cavity = kPi * (arcIntegral(s.inner) - 2 * r * r * zb);
    const double rubber = kPi * (arcIntegral(s.outer) - r * r * b) - cavity;
    return {rubber, cavity};
}

// ---------------------------------------------------------------------------

TEST(TyreMeshSection, ArcsMeetTheTyreDimensions) {
    for (const TyreGeometry& g : {noseTyre(), mainTyre()}) {
        const TyreSection s = tyreSection(g);
        const double R = g.outer_radius, W = g.section_width, r = g.rim_radius;
        const double tt = g.tread_thickness, tc = g.carcass_thickness;
        // Default rim width 0.7·W; the inner bead is t_c inside the flange.
        EXPECT_DOUBLE_EQ(s.rim_width, 0.7 * W);
        EXPECT_NEAR(s.inner_bead_z, 0.5 * s.rim_width - tc, 1e-15);
        // Rounding of a few sin/cos/sqrt: 1e-14 m is far below any mesh size.
        const double tol = 1e-14;
        // Crown, widest point and bead point of each arc.
        EXPECT_NEAR(s.outer.point(0).x(), R, tol);
        EXPECT_NEAR(s.outer.point(0.5 * kPi).y(), 0.5 * W, tol);
        EXPECT_NEAR(s.outer.point(s.outer.bead_angle).x(), r, tol);
        EXPECT_NEAR(s.outer.point(s.outer.bead_angle).y(), 0.5 * s.rim_width, tol);
        EXPECT_NEAR(s.outer.point(-s.outer.bead_angle).y(), -0.5 * s.rim_width, tol);
        EXPECT_NEAR(s.inner.point(0).x(), R - tt, tol);
        EXPECT_NEAR(s.inner.point(0.5 * kPi).y(), 0.5 * W - tc, tol);
        EXPECT_NEAR(s.inner.point(s.inner.bead_angle).x(), r, tol);
        EXPECT_NEAR(s.inner.point(s.inner.bead_angle).y(), s.inner_bead_z, tol);
        // The beads are below the arcs' centres: the section bulges out over the rim.
        EXPECT_GT(s.outer.bead_angle, 0.5 * kPi);
        EXPECT_LT(s.outer.bead_angle, kPi);
        EXPECT_GT(s.inner.bead_angle, 0.5 * kPi);
        EXPECT_LT(s.inner.bead_angle, kPi);
    }
}

// Beads thicker than the sidewall (the default model's: twice): the rim
// closure narrows to b/2 − t_b, the inner contour still passes through the
// crown and the widest point, so the rubber thickens smoothly from the
// sidewall down to the bead; the volumes stay the closed forms.
TEST(TyreMeshSection, ThickBeadsNarrowTheRimClosureAndTaperIntoTheSidewall) {
    TyreGeometry g = noseTyre();
    g.tread_thickness = 0.015;
    g.carcass_thickness = 0.008;
    g.bead_thickness = 0.016;
    const TyreSection s = tyreSection(g), thin = tyreSection([&] {
        TyreGeometry t = g;
        t.bead_thickness = 0;  // selects the carcass thickness
        return t;
    }());
    EXPECT_NEAR(s.inner_bead_z, 0.5 * s.rim_width - 0.016, 1e-15);
    EXPECT_NEAR(thin.inner_bead_z, 0.5 * s.rim_width - 0.008, 1e-15);
    EXPECT_NEAR(s.inner.point(0.5 * kPi).y(), 0.5 * g.section_width - g.carcass_thickness, 1e-14);
    EXPECT_NEAR(s.inner.point(s.inner.bead_angle).y(), s.inner_bead_z, 1e-14);
    EXPECT_GT(s.rubber_volume, thin.rubber_volume);
    EXPECT_LT(s.cavity_volume, thin.cavity_volume);
    const Expected e = closedFormVolumes(g);
    EXPECT_NEAR(s.cavity_volume, revolvedByQuadrature(s.inner, g.rim_radius, s.inner_bead_z), 1e-10 * e.cavity);
    // Through-thickness length of the mesh lines from the bead up the
    // sidewall: it falls from the bead's 16 mm to about the sidewall's 8 mm
    // (at 16 across, lines 0–2 are the lower sidewall; it thickens again
    // over the shoulder into the tread).
    const TyreMesh m = generateTyreMesh(g);
    auto thickness = [&](int i) { return (m.nodes[m.node(0, i, m.through)] - m.nodes[m.node(0, i, 0)]).norm(); };
    EXPECT_NEAR(thickness(0), 0.016, 1e-12);
    EXPECT_LT(thickness(1), thickness(0));
    EXPECT_LT(thickness(2), thickness(1));
    EXPECT_NEAR(thickness(2), 0.008, 0.001);
    for (const auto& h : m.hexahedra)
        for (const Corner& c : cornerJacobians(m.nodes, h)) ASSERT_GT(c.det, 0.0);
}

TEST(TyreMeshSection, ClosedFormVolumesMatchQuadrature) {
    for (const TyreGeometry& g : {noseTyre(), mainTyre()}) {
        const TyreSection s = tyreSection(g);
        const Expected e = closedFormVolumes(g);
        EXPECT_NEAR(s.cavity_volume, e.cavity, 1e-15);
        EXPECT_NEAR(s.rubber_volume, e.rubber, 1e-15);
        const double cavity = revolvedByQuadrature(s.inner, g.rim_radius, s.inner_bead_z);
        const double whole = revolvedByQuadrature(s.outer, g.rim_radius, 0.5 * s.rim_width);
        // Simpson with 4000 panels on a smooth integrand: ~1e-13 relative.
        EXPECT_NEAR(s.cavity_volume, cavity, 1e-10 * cavity);
        EXPECT_NEAR(s.rubber_volume, whole - cavity, 1e-10 * whole);
    }
    // For the record (not asserted): gas volume and rubber mass of the
    // assumed thicknesses.
    const TyreSection nose = tyreSection(noseTyre());
    std::printf("[ figures  ] nose tyre: gas %.4f L, rubber %.4f L (%.2f kg at 1150 kg/m^3)\n",
                nose.cavity_volume * 1e3, nose.rubber_volume * 1e3, nose.rubber_volume * 1150);
    const TyreSection main = tyreSection(mainTyre());
    std::printf("[ figures  ] main tyre: gas %.4f L, rubber %.4f L (%.2f kg at 1150 kg/m^3)\n",
                main.cavity_volume * 1e3, main.rubber_volume * 1e3, main.rubber_volume * 1150);
}

TEST(TyreMesh, EveryCornerJacobianIsPositive) {
    const int counts[][3] = {{3, 2, 1},   {4, 3, 1},   {12, 6, 1},
                             {48, 16, 1}, {48, 16, 3}, {96, 33, 2}};
    for (const TyreGeometry& base : {noseTyre(), mainTyre()})
        for (const auto& c : counts) {
            const TyreMesh m = generateTyreMesh(withCounts(base, c[0], c[1], c[2]));
            double smallest = std::numeric_limits<double>::infinity();
            for (const auto& h : m.hexahedra)
                for (const Corner& c : cornerJacobians(m.nodes, h)) smallest = std::min(smallest, c.det);
            EXPECT_GT(smallest, 0.0)
                << "R " << base.outer_radius << ", counts " << c[0] << "x" << c[1] << "x" << c[2];
        }
}

// Scaled Jacobian det[e_ξ, e_η, e_ζ]/(|e_ξ||e_η||e_ζ|) at the worst corner.
double worstScaledJacobian(const TyreMesh& m) {
    double worst = 1.0;
    for (const auto& h : m.hexahedra)
        for (int a = 0; a < 8; ++a) {
            const int sx = kSign[a][0], sy = kSign[a][1], sz = kSign[a][2];
            const Eigen::Vector3d e1 =
                m.nodes[h[cornerWithSigns(1, sy, sz)]] - m.nodes[h[cornerWithSigns(-1, sy, sz)]];
            const Eigen::Vector3d e2 =
                m.nodes[h[cornerWithSigns(sx, 1, sz)]] - m.nodes[h[cornerWithSigns(sx, -1, sz)]];
            const Eigen::Vector3d e3 =
                m.nodes[h[cornerWithSigns(sx, sy, 1)]] - m.nodes[h[cornerWithSigns(sx, sy, -1)]];
            worst = std::min(worst, e1.dot(e2.cross(e3)) / (e1.norm() * e2.norm() * e3.norm()));
        }
    return worst;
}

TEST(TyreMesh, ElementsAreWellShapedForTheDefaultTyres) {
    // Lines through the thickness nearly normal to the rubber: the worst
    // corner is at the bead, where the sidewall leaves the rim seat at about
    // 40–50°; 0.6 leaves room for other counts while catching skewed pairing
    // (0.4–0.5 when both contours are split at equal arc-angle fractions).
    for (const TyreGeometry& g : {noseTyre(), mainTyre()}) {
        const double worst = worstScaledJacobian(generateTyreMesh(g));
        std::printf("[ figures  ] R %.3f m, default counts: worst scaled Jacobian %.3f\n",
                    g.outer_radius, worst);
        EXPECT_GT(worst, 0.6);
    }
}

TEST(TyreMesh, CountsAndNumberingAreAsStated) {
    const int Nk = 10, Ns = 7, Nt = 3;
    const TyreMesh m = generateTyreMesh(withCounts(mainTyre(), Nk, Ns, Nt));
    EXPECT_EQ(m.around, Nk);
    EXPECT_EQ(m.across, Ns);
    EXPECT_EQ(m.through, Nt);
    EXPECT_EQ(m.nodes.size(), std::size_t(Nk * (Ns + 1) * (Nt + 1)));
    EXPECT_EQ(m.hexahedra.size(), std::size_t(Nk * Ns * Nt));
    EXPECT_EQ(m.region.size(), m.hexahedra.size());
    EXPECT_EQ(m.inner_quads.size(), std::size_t(Nk * Ns));
    EXPECT_EQ(m.outer_quads.size(), std::size_t(Nk * Ns));
    EXPECT_EQ(m.rim_quads.size(), std::size_t(Nk));
    EXPECT_EQ(m.rim_nodes.size(), std::size_t(2 * Nk * (Nt + 1)));
    // node(k, i, j) of the header, with k wrapping around.
    EXPECT_EQ(m.node(0, 0, 0), 0);
    EXPECT_EQ(m.node(2, 3, 1), (2 * (Ns + 1) + 3) * (Nt + 1) + 1);
    EXPECT_EQ(m.node(Nk, 1, 2), m.node(0, 1, 2));
    EXPECT_EQ(m.node(-1, 1, 2), m.node(Nk - 1, 1, 2));
    // Hexahedron (k, i, l) and its inner face.
    const int k = 4, i = 5, l = 0;
    const auto& h = m.hexahedra[(k * Ns + i) * Nt + l];
    const std::array<int, 8> expected = {m.node(k, i, l),
                                         m.node(k + 1, i, l),
                                         m.node(k + 1, i + 1, l),
                                         m.node(k, i + 1, l),
                                         m.node(k, i, l + 1),
                                         m.node(k + 1, i, l + 1),
                                         m.node(k + 1, i + 1, l + 1),
                                         m.node(k, i + 1, l + 1)};
    EXPECT_EQ(h, expected);
    const auto& q = m.inner_quads[k * Ns + i];
    EXPECT_EQ(q, (std::array<int, 4>{h[0], h[1], h[2], h[3]}));
    const auto& top = m.hexahedra[(k * Ns + i) * Nt + Nt - 1];
    EXPECT_EQ(m.outer_quads[k * Ns + i], (std::array<int, 4>{top[4], top[5], top[6], top[7]}));
    // Stations at θ_k = 2πk/N_θ; layer j at j/N_t of the thickness segment.
    const Eigen::Vector3d p = m.nodes[m.node(3, 2, 0)];
    EXPECT_NEAR(std::atan2(p.y(), p.x()), 2 * kPi * 3 / Nk, 1e-12);
    const Eigen::Vector3d in = m.nodes[m.node(3, 2, 0)], out = m.nodes[m.node(3, 2, Nt)];
    EXPECT_LT((m.nodes[m.node(3, 2, 1)] - (in + (out - in) / Nt)).norm(), 1e-14);
}

TEST(TyreMesh, NoDuplicateOrOrphanNodes) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const TyreMesh m = generateTyreMesh(withCounts(base, 64, 24, 2));
        // Sort along x and compare neighbours within the merge tolerance.
        const double tol = 1e-6 * base.outer_radius;  // far below the smallest element edge (mm)
        std::vector<int> order(m.nodes.size());
        for (std::size_t n = 0; n < order.size(); ++n) order[n] = int(n);
        std::sort(order.begin(), order.end(),
                  [&](int a, int b) { return m.nodes[a].x() < m.nodes[b].x(); });
        int duplicates = 0;
        for (std::size_t a = 0; a < order.size(); ++a)
            for (std::size_t b = a + 1;
                 b < order.size() && m.nodes[order[b]].x() - m.nodes[order[a]].x() < tol; ++b)
                if ((m.nodes[order[a]] - m.nodes[order[b]]).norm() < tol) ++duplicates;
        EXPECT_EQ(duplicates, 0);
        // Every node belongs to a hexahedron, so every node gets mass.
        std::vector<bool> used(m.nodes.size(), false);
        for (const auto& h : m.hexahedra)
            for (int n : h) used[n] = true;
        EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
    }
}

TEST(TyreMesh, MeshIsMirrorSymmetricAboutTheMidPlane) {
    const TyreMesh m = generateTyreMesh(withCounts(noseTyre(), 8, 9, 2));
    for (int k = 0; k < m.around; ++k)
        for (int i = 0; i <= m.across; ++i)
            for (int j = 0; j <= m.through; ++j) {
                const Eigen::Vector3d& a = m.nodes[m.node(k, i, j)];
                const Eigen::Vector3d& b = m.nodes[m.node(k, m.across - i, j)];
                EXPECT_EQ(a.x(), b.x());
                EXPECT_EQ(a.y(), b.y());
                EXPECT_EQ(a.z(), -b.z());
            }
}

// Error of a sequence of meshes refined by 2 around and across, and the
// observed orders log₂(e_h/e_{h/2}).
void expectSecondOrder(const char* what, const std::vector<double>& values, double exact) {
    std::vector<double> err;
    for (double v : values) err.push_back(std::abs(v - exact) / exact);
    for (std::size_t n = 0; n < values.size(); ++n)
        std::printf("[ figures  ] %s: mesh %zu: %.9e m^3, relative error %.4e%s\n", what, n,
                    values[n], err[n],
                    n ? (", order " + std::to_string(std::log2(err[n - 1] / err[n]))).c_str() : "");
    for (std::size_t n = 1; n < err.size(); ++n) {
        const double order = std::log2(err[n - 1] / err[n]);
        // Chord errors are O(h²) with an O(h⁴) remainder: the order is 2 to
        // within a few percent once h is a fraction of the section.
        EXPECT_NEAR(order, 2.0, 0.1) << what << ": errors " << err[n - 1] << " -> " << err[n];
    }
}

TEST(TyreMeshConvergence, RubberVolumeConvergesAtSecondOrder) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const double exact = closedFormVolumes(base).rubber;
        std::vector<double> v;
        for (int r : {1, 2, 4})
            v.push_back(meshRubberVolume(generateTyreMesh(withCounts(base, 24 * r, 8 * r, 1))));
        expectSecondOrder(base.outer_radius < 0.3 ? "nose rubber" : "main rubber", v, exact);
        // Layers through the thickness are linear interpolation: no change.
        const double layered = meshRubberVolume(generateTyreMesh(withCounts(base, 24, 8, 3)));
        EXPECT_NEAR(layered, v[0], 1e-12 * v[0]);
    }
}

TEST(TyreMeshConvergence, AroundAndAcrossErrorsAreEachSecondOrder) {
    // Around: the nodes of both stations of a hexahedron share (ρ, z), so the
    // trilinear map factorises and det J carries sin Δθ exactly: the mesh
    // volume is f(N_θ)·2π∬ρ dA of the polygonal section, with
    // f(N) = N·sin(2π/N)/(2π) = 1 − (2π/N)²/6 + …, second order.
    auto f = [](int n) { return n * std::sin(2 * kPi / n) / (2 * kPi); };
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const double v24 = meshRubberVolume(generateTyreMesh(withCounts(base, 24, 8, 1)));
        const double v48 = meshRubberVolume(generateTyreMesh(withCounts(base, 48, 8, 1)));
        // Sums of 192 and 384 element volumes: a few ulp each.
        EXPECT_NEAR(v24 / v48, f(24) / f(48), 1e-13);
        // Across: the revolved polygonal section, V/f(N_θ), alone.
        std::vector<double> across;
        for (int ns : {8, 16, 32})
            across.push_back(meshRubberVolume(generateTyreMesh(withCounts(base, 24, ns, 1))) /
                             f(24));
        expectSecondOrder(
            base.outer_radius < 0.3 ? "nose rubber, across only" : "main rubber, across only",
            across, closedFormVolumes(base).rubber);
    }
}

TEST(TyreMeshConvergence, CavityVolumeConvergesAtSecondOrder) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const double exact = closedFormVolumes(base).cavity;
        std::vector<double> v;
        for (int r : {1, 2, 4}) {
            const TyreMesh m = generateTyreMesh(withCounts(base, 24 * r, 8 * r, 1));
            v.push_back(enclosedVolume(m.nodes, cavitySurface(m)));
        }
        expectSecondOrder(base.outer_radius < 0.3 ? "nose gas" : "main gas", v, exact);
    }
}

TEST(TyreMeshCavity, InnerAndRimQuadsFormAClosedConsistentlyOrientedTorus) {
    for (const auto& c : {std::array<int, 3>{3, 2, 1}, std::array<int, 3>{20, 9, 2}}) {
        const TyreMesh m = generateTyreMesh(withCounts(mainTyre(), c[0], c[1], c[2]));
        const auto surface = cavitySurface(m);
        std::map<std::pair<int, int>, int> directed;
        std::set<int> vertices;
        for (const auto& q : surface)
            for (int e = 0; e < 4; ++e) {
                ++directed[{q[e], q[(e + 1) % 4]}];
                vertices.insert(q[e]);
            }
        int bad = 0;
        std::set<std::pair<int, int>> undirected;
        for (const auto& [edge, count] : directed) {
            const auto back = directed.find({edge.second, edge.first});
            // Each edge used once in each direction: closed and consistently oriented.
            if (count != 1 || back == directed.end() || back->second != 1) ++bad;
            undirected.insert(
                {std::min(edge.first, edge.second), std::max(edge.first, edge.second)});
        }
        EXPECT_EQ(bad, 0);
        // Euler characteristic V − E + F = 0: a torus (the gas ring).
        EXPECT_EQ(int(vertices.size()) - int(undirected.size()) + int(surface.size()), 0);
        // Outward (out of the gas) normals enclose a positive volume.
        EXPECT_GT(enclosedVolume(m.nodes, surface), 0.0);
    }
}

TEST(TyreMeshCavity, QuadNormalsPointOutOfTheGas) {
    const TyreMesh m = generateTyreMesh(withCounts(noseTyre(), 24, 10, 2));
    auto normal = [&](const std::array<int, 4>& q) {
        return Eigen::Vector3d(
            (m.nodes[q[2]] - m.nodes[q[0]]).cross(m.nodes[q[3]] - m.nodes[q[1]]));
    };
    auto centroid = [&](const auto& ids) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int n : ids) c += m.nodes[n];
        return Eigen::Vector3d(c / double(ids.size()));
    };
    // Inner quad: into its hexahedron (the rubber). Outer quad: out of its hexahedron.
    for (int k = 0; k < m.around; ++k)
        for (int i = 0; i < m.across; ++i) {
            const auto& inner = m.inner_quads[k * m.across + i];
            const auto& h0 = m.hexahedra[(k * m.across + i) * m.through];
            EXPECT_GT(normal(inner).dot(centroid(h0) - centroid(inner)), 0.0);
            const auto& outer = m.outer_quads[k * m.across + i];
            const auto& h1 = m.hexahedra[(k * m.across + i) * m.through + m.through - 1];
            EXPECT_LT(normal(outer).dot(centroid(h1) - centroid(outer)), 0.0);
        }
    // Rim quad: toward the axle.
    for (const auto& q : m.rim_quads) {
        const Eigen::Vector3d c = centroid(q);
        EXPECT_LT(normal(q).dot(Eigen::Vector3d(c.x(), c.y(), 0.0)), 0.0);
    }
}

TEST(TyreMeshNodeSets, RimNodesAreTheBeadFacesOnTheRimSeat) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const TyreMesh m = generateTyreMesh(withCounts(base, 30, 12, 3));
        const TyreSection s = tyreSection(base);
        std::set<int> rim(m.rim_nodes.begin(), m.rim_nodes.end());
        EXPECT_EQ(rim.size(), m.rim_nodes.size());
        EXPECT_TRUE(std::is_sorted(m.rim_nodes.begin(), m.rim_nodes.end()));
        for (int n : m.rim_nodes) {
            // cos/sin of θ_k and a hypot: a few ulp of r_rim.
            EXPECT_NEAR(radius(m.nodes[n]), base.rim_radius, 1e-15);
            const double az = std::abs(m.nodes[n].z());
            EXPECT_GE(az, s.inner_bead_z - 1e-15);
            EXPECT_LE(az, 0.5 * s.rim_width + 1e-15);
        }
        // No other node lies on the rim seat.
        for (std::size_t n = 0; n < m.nodes.size(); ++n)
            if (!rim.count(int(n))) {
                EXPECT_GT(radius(m.nodes[n]), base.rim_radius + 1e-6);
            }
        // The rim quads use rim nodes only.
        for (const auto& q : m.rim_quads)
            for (int n : q) EXPECT_TRUE(rim.count(n));
    }
}

TEST(TyreMeshNodeSets, TreadNodesAreTheOutermostBand) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const TyreMesh m = generateTyreMesh(withCounts(base, 36, 16, 2));
        const TyreSection s = tyreSection(base);
        const std::set<int> tread(m.tread_nodes.begin(), m.tread_nodes.end());
        EXPECT_TRUE(std::is_sorted(m.tread_nodes.begin(), m.tread_nodes.end()));
        ASSERT_FALSE(tread.empty());
        // The node farthest from the axle is a tread node.
        std::size_t far = 0;
        for (std::size_t n = 0; n < m.nodes.size(); ++n)
            if (radius(m.nodes[n]) > radius(m.nodes[far])) far = n;
        EXPECT_TRUE(tread.count(int(far)));
        EXPECT_NEAR(radius(m.nodes[far]), base.outer_radius, 1e-12);
        int per_station = 0;
        for (int i = 0; i <= m.across; ++i) {
            const int outer = m.node(0, i, m.through);
            const bool in_band = radius(m.nodes[outer]) >= s.outer.centre - 1e-12;
            per_station += in_band;
            for (int k = 0; k < m.around; ++k) {
                const int n = m.node(k, i, m.through);
                // Tread = outer-surface nodes at or above the widest point.
                EXPECT_EQ(tread.count(n) == 1, in_band) << "i " << i << " k " << k;
                // A tread node is the outermost on its line through the thickness.
                if (!in_band) continue;
                for (int j = 0; j < m.through; ++j)
                    EXPECT_GT(radius(m.nodes[n]), radius(m.nodes[m.node(k, i, j)]));
            }
        }
        EXPECT_EQ(m.tread_nodes.size(), std::size_t(per_station * m.around));
        // Every tread node is farther out than every outer node off the band.
        double lowest_tread = 1e9, highest_other = 0;
        for (int k = 0; k < m.around; ++k)
            for (int i = 0; i <= m.across; ++i) {
                const int n = m.node(k, i, m.through);
                if (tread.count(n))
                    lowest_tread = std::min(lowest_tread, radius(m.nodes[n]));
                else
                    highest_other = std::max(highest_other, radius(m.nodes[n]));
            }
        EXPECT_GT(lowest_tread, highest_other);
    }
}

// The deck contact's candidates: every outer-surface node but the bead faces'
// (held on the rim seat), so that a tyre pressed so far that its sidewalls
// fold onto the deck bears on it there too; the tread band is among them.
TEST(TyreMeshNodeSets, DeckNodesAreTheOuterSurfaceOffTheBeadFaces) {
    for (const TyreGeometry& base : {noseTyre(), mainTyre()}) {
        const TyreMesh m = generateTyreMesh(withCounts(base, 36, 16, 2));
        EXPECT_TRUE(std::is_sorted(m.deck_nodes.begin(), m.deck_nodes.end()));
        const std::set<int> deck(m.deck_nodes.begin(), m.deck_nodes.end());
        const std::set<int> rim(m.rim_nodes.begin(), m.rim_nodes.end());
        EXPECT_EQ(m.deck_nodes.size(), std::size_t((m.across - 1) * m.around));
        for (int k = 0; k < m.around; ++k)
            for (int i = 0; i <= m.across; ++i)
                for (int j = 0; j <= m.through; ++j) {
                    const int n = m.node(k, i, j);
                    EXPECT_EQ(deck.count(n) == 1, j == m.through && !rim.count(n)) << k << " " << i << " " << j;
                }
        for (int n : m.tread_nodes) EXPECT_TRUE(deck.count(n)) << n;
        EXPECT_GT(m.deck_nodes.size(), m.tread_nodes.size());
    }
}

TEST(TyreMeshNodeSets, TreadElementsAreOnTheCrownSidewallElementsReachTheBeads) {
    const TyreMesh m = generateTyreMesh(withCounts(mainTyre(), 20, 14, 2));
    const TyreSection s = tyreSection(mainTyre());
    const std::set<int> tread(m.tread_nodes.begin(), m.tread_nodes.end());
    const std::set<int> rim(m.rim_nodes.begin(), m.rim_nodes.end());
    int tread_elements = 0;
    for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
        const auto& h = m.hexahedra[e];
        const int i = int(e / m.through) % m.across;
        const int top_a = m.node(0, i, m.through), top_b = m.node(0, i + 1, m.through);
        const bool on_crown = radius(m.nodes[top_a]) >= s.outer.centre - 1e-12 &&
                              radius(m.nodes[top_b]) >= s.outer.centre - 1e-12;
        EXPECT_EQ(m.region[e] == TyreRegion::Tread, on_crown) << "element " << e;
        tread_elements += m.region[e] == TyreRegion::Tread;
        if (rim.count(h[0]) || rim.count(h[2])) {
            EXPECT_EQ(m.region[e], TyreRegion::Sidewall);
        }
    }
    EXPECT_GT(tread_elements, 0);
    EXPECT_LT(tread_elements, int(m.hexahedra.size()));
}

TEST(TyreMeshValidation, InvalidGeometryNamesTheAttributeAndWhatIsAllowed) {
    struct Case {
        std::function<void(TyreGeometry&)> change;
        std::string attribute, allowed;
    };
    const std::vector<Case> cases = {
        {[](TyreGeometry& g) { g.outer_radius = -0.2; }, "outer_radius", "is not > 0"},
        {[](TyreGeometry& g) { g.outer_radius = std::nan(""); }, "outer_radius", "is not > 0"},
        {[](TyreGeometry& g) { g.outer_radius = HUGE_VAL; }, "outer_radius", "is not finite"},
        {[](TyreGeometry& g) { g.rim_radius = 0; }, "rim_radius", "is not > 0"},
        {[](TyreGeometry& g) { g.rim_radius = 0.3; }, "rim_radius", "is not < outer_radius"},
        {[](TyreGeometry& g) { g.section_width = 0; }, "section_width", "is not > 0"},
        {[](TyreGeometry& g) { g.rim_width = -0.1; }, "rim_width", "is not >= 0"},
        {[](TyreGeometry& g) { g.rim_width = 0.168; }, "rim_width", "is not < section_width"},
        {[](TyreGeometry& g) { g.tread_thickness = 0; }, "tread_thickness", "is not > 0"},
        {[](TyreGeometry& g) { g.tread_thickness = 0.16; }, "tread_thickness",
         "is not < outer_radius - rim_radius"},
        {[](TyreGeometry& g) { g.carcass_thickness = -1e-3; }, "carcass_thickness", "is not > 0"},
        {[](TyreGeometry& g) { g.carcass_thickness = 0.06; }, "carcass_thickness",
         "is not < rim_width/2"},
        {[](TyreGeometry& g) { g.bead_thickness = -1e-3; }, "bead_thickness", "is not 0 or in [carcass_thickness"},
        {[](TyreGeometry& g) { g.bead_thickness = 0.005; }, "bead_thickness", "is not 0 or in [carcass_thickness"},
        {[](TyreGeometry& g) { g.bead_thickness = 0.0588; }, "bead_thickness", "rim_width/2"},
        {[](TyreGeometry& g) { g.elements_around = 2; }, "elements_around", "is not >= 3"},
        {[](TyreGeometry& g) { g.elements_across = 1; }, "elements_across", "is not >= 2"},
        {[](TyreGeometry& g) { g.elements_through = 0; }, "elements_through", "is not >= 1"},
        {[](TyreGeometry& g) {
             g.elements_around = 100000;
             g.elements_across = 10000;
         },
         "elements_around", "must be <= 1e8"},
        // Within every single rule but so thick that the bead elements fold.
        {[](TyreGeometry& g) { g.tread_thickness = 0.10; }, "tread_thickness",
         "use thinner rubber"},
    };
    for (const Case& c : cases) {
        TyreGeometry g = noseTyre();
        c.change(g);
        try {
            generateTyreMesh(g);
            ADD_FAILURE() << c.attribute << ": no error";
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("'" + c.attribute + "'"), std::string::npos) << what;
            EXPECT_NE(what.find(c.allowed), std::string::npos) << what;
        }
    }
    // An explicit rim width is used as given.
    TyreGeometry g = noseTyre();
    g.rim_width = 0.11;
    EXPECT_DOUBLE_EQ(rimWidth(g), 0.11);
    EXPECT_DOUBLE_EQ(tyreSection(g).inner_bead_z, 0.055 - g.carcass_thickness);
}

}  // namespace
}  // namespace catapult::fe
