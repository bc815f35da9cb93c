// Tests of the breaking pin's mesh generator (subsystems/fe/pin_mesh.h): the
// counts follow the stated formulas, every element is right-handed, the
// surface nodes lie on the profile r(x), the mesh volume is exactly the
// inscribed polygon's frustums and converges at second order to the solid of
// revolution, quarter and full meshes agree, the full section's mirrored
// nodes are merged, the node sets are on their planes, and every invalid
// input is rejected naming its attribute. Jacobians, volumes and the profile
// are computed here by hand from the trilinear hexahedron and the header's
// formulas, never from the generator's helpers.
#include "subsystems/fe/pin_mesh.h"
#include "tests/fe/fe_test_support.h"

#include <gtest/gtest.h>

#include "tests/fe/hex_measures.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace catapult::fe {
namespace {

using test_support::kPi;

PinGeometry withCounts(int core, int ring, int neck, int transition, int shank, bool quarter = true) {
    PinGeometry g;
    g.core = core;
    g.ring = ring;
    g.along_neck = neck;
    g.along_transition = transition;
    g.along_shank = shank;
    g.quarter = quarter;
    return g;
}

PinGeometry full(PinGeometry g) {
    g.quarter = false;
    return g;
}

// Nodes and elements of one section, by the header's formulas.
int sectionNodes(const PinGeometry& g) {
    const int n = g.core, m = g.ring;
    return g.quarter ? (n + 1) * (n + 1) + m * (2 * n + 1) : (2 * n + 1) * (2 * n + 1) + 8 * n * m;
}
int sectionElements(const PinGeometry& g) {
    const int n = g.core, m = g.ring;
    return (g.quarter ? 1 : 4) * (n * n + 2 * n * m);
}
int elementLayers(const PinGeometry& g) {
    return 2 * g.along_shank + 2 * g.along_transition + g.along_neck;
}

// The profile of the header, written out again.
double profileRadius(const PinGeometry& g, double x) {
    const double rb = 0.5 * g.bar_diameter, rn = 0.5 * g.neck_diameter;
    const double L = 2 * g.shank_length + 2 * g.transition_length + g.neck_length;
    const double u = std::min(x, L - x);  // mirror symmetric
    if (u <= g.shank_length) return rb;
    if (u >= g.shank_length + g.transition_length) return rn;
    const double s = (u - g.shank_length) / g.transition_length;
    return rn + (rb - rn) * 0.5 * (1 + std::cos(kPi * s));
}

// V = ∫πr² dx in closed form (header): π[2L_s r_b² + L_n r_n² + 2L_t(m² + Δ²/8)].
double solidVolume(const PinGeometry& g) {
    const double rb = 0.5 * g.bar_diameter, rn = 0.5 * g.neck_diameter;
    const double m = 0.5 * (rb + rn), d = rb - rn;
    return kPi * (2 * g.shank_length * rb * rb + g.neck_length * rn * rn +
                  2 * g.transition_length * (m * m + d * d / 8));
}

// Area of the polygon through 8n equally spaced points of the unit circle
// over π (the header's c_n).
double polygonShare(int core) {
    const int sides = 8 * core;
    return sides / (2 * kPi) * std::sin(2 * kPi / sides);
}

using namespace test_meshes;  // kSign, cornerWithSigns, cornerJacobians, hexVolume

double meshVolume(const PinMesh& m) {
    double v = 0;
    for (const auto& h : m.hexahedra) v += hexVolume(m.nodes, h);
    return v;
}

// Volume of the real pin the mesh stands for (the quarter times 4).
double pinVolume(const PinMesh& m) {
    return meshVolume(m) / m.section_fraction;
}

// The distinct node x positions, ascending: the node layers.
std::vector<double> layerPositions(const PinMesh& m) {
    std::set<double> xs;
    for (const auto& p : m.nodes) xs.insert(p.x());
    return {xs.begin(), xs.end()};
}

// The layer positions the header states: uniform within each region.
std::vector<double> expectedLayers(const PinGeometry& g) {
    std::vector<double> x;
    const std::pair<int, double> regions[5] = {{g.along_shank, g.shank_length},
                                               {g.along_transition, g.transition_length},
                                               {g.along_neck, g.neck_length},
                                               {g.along_transition, g.transition_length},
                                               {g.along_shank, g.shank_length}};
    double start = 0;
    for (const auto& [count, length] : regions) {
        for (int k = 0; k < count; ++k) x.push_back(start + length * k / count);
        start += length;
    }
    x.push_back(start);
    return x;
}

std::vector<int> nodesWhere(const PinMesh& m, const std::function<bool(const Eigen::Vector3d&)>& on) {
    std::vector<int> s;
    for (int i = 0; i < int(m.nodes.size()); ++i)
        if (on(m.nodes[i])) s.push_back(i);
    return s;
}

double radial(const Eigen::Vector3d& p) {
    return std::hypot(p.y(), p.z());
}

// ---------------------------------------------------------------------------

TEST(PinMesh, CountsFollowTheStatedFormulas) {
    const PinGeometry cases[] = {PinGeometry{}, full(PinGeometry{}), withCounts(4, 3, 6, 3, 1),
                                 withCounts(2, 1, 4, 2, 1, false), withCounts(5, 4, 12, 5, 3, false)};
    for (const PinGeometry& g : cases) {
        SCOPED_TRACE("core " + std::to_string(g.core) + " ring " + std::to_string(g.ring) +
                     (g.quarter ? " quarter" : " full"));
        const PinMesh m = makePinMesh(g);
        const int layers = elementLayers(g);
        EXPECT_EQ(int(m.nodes.size()), sectionNodes(g) * (layers + 1));
        EXPECT_EQ(int(m.hexahedra.size()), sectionElements(g) * layers);
        EXPECT_EQ(m.element_layer.size(), m.hexahedra.size());
        EXPECT_EQ(m.in_neck.size(), m.hexahedra.size());
        EXPECT_EQ(int(std::count(m.in_neck.begin(), m.in_neck.end(), 1)), sectionElements(g) * g.along_neck);
        EXPECT_EQ(int(m.deck_end.size()), sectionNodes(g));
        EXPECT_EQ(int(m.fitting_end.size()), sectionNodes(g));
        // Quarter: the planes y = 0 and z = 0 each cut n + 1 square and m ring
        // nodes per layer.
        const int on_plane = g.quarter ? (g.core + 1 + g.ring) * (layers + 1) : 0;
        EXPECT_EQ(int(m.symmetry_y.size()), on_plane);
        EXPECT_EQ(int(m.symmetry_z.size()), on_plane);
        EXPECT_DOUBLE_EQ(m.total_length, 2 * g.shank_length + 2 * g.transition_length + g.neck_length);
        EXPECT_EQ(m.section_fraction, g.quarter ? 0.25 : 1.0);
    }
    // The defaults, spelled out: 21 elements and 30 nodes per quarter layer,
    // 22 element layers.
    const PinMesh m = makePinMesh(PinGeometry{});
    EXPECT_EQ(m.nodes.size(), 690u);
    EXPECT_EQ(m.hexahedra.size(), 462u);
    EXPECT_DOUBLE_EQ(m.total_length, 0.081);
}

TEST(PinMesh, EveryCornerJacobianIsPositive) {
    const PinGeometry cases[] = {PinGeometry{},
                                 full(PinGeometry{}),
                                 withCounts(2, 1, 4, 2, 1),
                                 withCounts(2, 1, 4, 2, 1, false),
                                 withCounts(8, 1, 10, 4, 2),
                                 withCounts(2, 4, 10, 4, 2, false),
                                 withCounts(6, 3, 20, 8, 4, false)};
    for (const PinGeometry& g : cases) {
        SCOPED_TRACE("core " + std::to_string(g.core) + " ring " + std::to_string(g.ring) +
                     (g.quarter ? " quarter" : " full"));
        const PinMesh m = makePinMesh(g);
        double worst = std::numeric_limits<double>::infinity();
        for (std::size_t e = 0; e < m.hexahedra.size(); ++e)
            for (const Corner& c : cornerJacobians(m.nodes, m.hexahedra[e])) {
                ASSERT_GT(c.det, 0.0) << "element " << e;
                worst = std::min(worst, c.scaled);
            }
        // The O-grid's 135° corners give 0.707 in the section; the steepest
        // part of the transitions (slope π(r_b − r_n)/(2L_t) = 0.79, 38°)
        // tilts the axial edges of the surface elements: measured 0.59–0.68
        // for these counts (0.64 at the defaults); 0.5 leaves room.
        EXPECT_GT(worst, 0.5);
    }
}

TEST(PinMesh, NodeLayersAndSurfaceFollowTheProfile) {
    for (const PinGeometry& g : {PinGeometry{}, full(withCounts(4, 2, 8, 6, 3))}) {
        const PinMesh m = makePinMesh(g);
        const std::vector<double> xs = layerPositions(m);
        const std::vector<double> expected = expectedLayers(g);
        ASSERT_EQ(xs.size(), expected.size());
        for (std::size_t l = 0; l < xs.size(); ++l) EXPECT_NEAR(xs[l], expected[l], 1e-15) << "layer " << l;
        // Outermost node of each layer on r(x)/√c_n (the equal-area
        // section); nothing outside it. The surface nodes carry rounding of
        // cos/sin, the scale and the profile's cos only.
        const double scale = 1.0 / std::sqrt(polygonShare(g.core));
        for (double x : xs) {
            double outer = 0;
            for (const auto& p : m.nodes)
                if (p.x() == x) {
                    outer = std::max(outer, radial(p));
                }
            EXPECT_NEAR(outer, scale * profileRadius(g, x), 1e-15) << "x = " << x;
        }
        for (const auto& p : m.nodes) EXPECT_LE(radial(p), scale * profileRadius(g, p.x()) + 1e-15);
    }
}

TEST(PinMesh, VolumeIsTheEqualAreaPolygonsFrustums) {
    // V_mesh = Σ π·h·(r₀² + r₀r₁ + r₁²)/3 over the element layers: the
    // discrete model of the header (c_n scaled out), to rounding.
    for (const PinGeometry& g :
         {PinGeometry{}, full(PinGeometry{}), withCounts(5, 1, 7, 3, 2), withCounts(2, 3, 4, 9, 1, false)}) {
        const PinMesh m = makePinMesh(g);
        const std::vector<double> xs = layerPositions(m);
        double frustums = 0;
        for (std::size_t l = 0; l + 1 < xs.size(); ++l) {
            const double r0 = profileRadius(g, xs[l]), r1 = profileRadius(g, xs[l + 1]);
            frustums += kPi * (xs[l + 1] - xs[l]) * (r0 * r0 + r0 * r1 + r1 * r1) / 3;
        }
        EXPECT_NEAR(pinVolume(m) / frustums, 1.0, 1e-12);
    }
}

TEST(PinMeshConvergence, TheSectionCountLeavesTheVolumeAlone) {
    // Equal area: refining the section only changes nothing but rounding
    // (the transitions' chords, fixed here, are the whole error).
    std::vector<double> err;
    for (int core : {2, 3, 6, 12}) {
        const PinGeometry g = withCounts(core, std::max(1, 2 * core / 3), 10, 4, 2);
        err.push_back(1.0 - pinVolume(makePinMesh(g)) / solidVolume(g));
    }
    std::printf("section refinement: volume errors %.6e %.6e %.6e %.6e\n", err[0], err[1], err[2], err[3]);
    for (double e : err) EXPECT_NEAR(e, err[0], 1e-12);
    EXPECT_GT(err[0], 0.0);  // the chords of the transitions cut inside them
}

TEST(PinMeshConvergence, VolumeErrorFallsAtSecondOrderUnderUniformRefinement) {
    // Every count doubled: section and transition chords both second order.
    std::vector<double> err;
    for (int f : {1, 2, 4}) {
        const PinGeometry g = withCounts(3 * f, 2 * f, 10 * f, 4 * f, 2 * f);
        err.push_back(1.0 - pinVolume(makePinMesh(g)) / solidVolume(g));
    }
    for (std::size_t k = 0; k + 1 < err.size(); ++k) {
        const double order = std::log2(err[k] / err[k + 1]);
        std::printf("uniform refinement %zu: error %.4e -> %.4e, order %.3f\n", k, err[k], err[k + 1], order);
        EXPECT_GT(err[k + 1], 0.0);
        EXPECT_GT(order, 1.9);
    }
}

TEST(PinMeshConvergence, VolumeErrorAtTheDefaultsIsTheTransitionsChords) {
    // The equal-area section leaves the transitions' chords: 0.07 %.
    const PinGeometry g;
    const double err = 1.0 - pinVolume(makePinMesh(g)) / solidVolume(g);
    std::printf("default volume error %.4e\n", err);
    EXPECT_GT(err, 0.0);
    EXPECT_LT(err, 1e-3);
}

TEST(PinMesh, QuarterTimesFourIsTheFullMesh) {
    for (const PinGeometry& g : {PinGeometry{}, withCounts(4, 3, 6, 5, 1), withCounts(2, 1, 4, 2, 1)}) {
        const double quarter = meshVolume(makePinMesh(g));
        const double whole = meshVolume(makePinMesh(full(g)));
        EXPECT_NEAR(4 * quarter / whole, 1.0, 1e-13);
    }
}

TEST(PinMesh, NeckElementsCarryTheNeckSectionAtMidNeck) {
    for (const PinGeometry& g : {PinGeometry{}, full(PinGeometry{}), withCounts(6, 3, 9, 4, 2)}) {
        const PinMesh m = makePinMesh(g);
        const double rn = 0.5 * g.neck_diameter;
        const double x_lo = g.shank_length + g.transition_length, x_hi = x_lo + g.neck_length;
        // The neck elements are the neck: all their nodes on the uniform part.
        for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
            if (!m.in_neck[e]) continue;
            for (int a : m.hexahedra[e]) {
                EXPECT_GE(m.nodes[a].x(), x_lo - 1e-15);
                EXPECT_LE(m.nodes[a].x(), x_hi + 1e-15);
                EXPECT_LE(radial(m.nodes[a]), rn / std::sqrt(polygonShare(g.core)) + 1e-15);
            }
        }
        // Section area of the element layer holding mid-neck: volume over
        // thickness (prisms there).
        const double x_mid = 0.5 * (x_lo + x_hi);
        double volume = 0, thickness = 0;
        for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
            const auto& h = m.hexahedra[e];
            const double lo = m.nodes[h[0]].x(), hi = m.nodes[h[4]].x();
            if (!(lo <= x_mid && x_mid < hi)) continue;
            EXPECT_TRUE(m.in_neck[e]);
            volume += hexVolume(m.nodes, h);
            thickness = hi - lo;
        }
        const double area = volume / thickness;
        const double exact = m.section_fraction * kPi * rn * rn;
        std::printf("core %d: mid-neck area / (section_fraction*pi*r_n^2) = %.6f\n", g.core, area / exact);
        // Equal area: the neck's section, which carries σ_u·A, is the circle's.
        EXPECT_NEAR(area / exact, 1.0, 1e-12);
    }
}

TEST(PinMesh, ElementLayersRunFromTheDeckEnd) {
    const PinGeometry g = withCounts(3, 2, 6, 3, 2);
    const PinMesh m = makePinMesh(g);
    const std::vector<double> xs = layerPositions(m);
    ASSERT_EQ(int(xs.size()), elementLayers(g) + 1);
    for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
        const int l = m.element_layer[e];
        ASSERT_GE(l, 0);
        ASSERT_LT(l, elementLayers(g));
        for (int a = 0; a < 4; ++a) EXPECT_EQ(m.nodes[m.hexahedra[e][a]].x(), xs[l]);
        for (int a = 4; a < 8; ++a) EXPECT_EQ(m.nodes[m.hexahedra[e][a]].x(), xs[l + 1]);
        const bool neck_layer =
            l >= g.along_shank + g.along_transition && l < g.along_shank + g.along_transition + g.along_neck;
        EXPECT_EQ(m.in_neck[e], neck_layer ? 1 : 0) << "element " << e;
    }
}

TEST(PinMeshNodeSets, EndsAndSymmetryPlanesHoldExactlyTheNodesOnThem) {
    for (const PinGeometry& g : {PinGeometry{}, withCounts(4, 3, 5, 2, 1), full(PinGeometry{})}) {
        const PinMesh m = makePinMesh(g);
        EXPECT_EQ(m.deck_end, nodesWhere(m, [](const Eigen::Vector3d& p) { return p.x() == 0.0; }));
        EXPECT_EQ(m.fitting_end,
                  nodesWhere(m, [&](const Eigen::Vector3d& p) { return p.x() == m.total_length; }));
        EXPECT_EQ(int(m.deck_end.size()), sectionNodes(g));
        if (g.quarter) {
            EXPECT_EQ(m.symmetry_y, nodesWhere(m, [](const Eigen::Vector3d& p) { return p.y() == 0.0; }));
            EXPECT_EQ(m.symmetry_z, nodesWhere(m, [](const Eigen::Vector3d& p) { return p.z() == 0.0; }));
            // The quarter lies in y, z ≥ 0.
            for (const auto& p : m.nodes) {
                EXPECT_GE(p.y(), 0.0);
                EXPECT_GE(p.z(), 0.0);
            }
        } else {
            EXPECT_TRUE(m.symmetry_y.empty());
            EXPECT_TRUE(m.symmetry_z.empty());
        }
        for (const auto* set : {&m.deck_end, &m.fitting_end, &m.symmetry_y, &m.symmetry_z})
            EXPECT_TRUE(std::is_sorted(set->begin(), set->end()));
    }
}

TEST(PinMesh, FullSectionMergesTheMirroredNodes) {
    for (const PinGeometry& g : {full(PinGeometry{}), withCounts(4, 3, 4, 2, 1, false),
                                 withCounts(2, 1, 4, 2, 1, false), PinGeometry{}}) {
        const PinMesh m = makePinMesh(g);
        // No two nodes closer than 1e-9 m (the smallest edge here is 0.1 mm):
        // sorted by x, compare within each layer.
        std::vector<int> order(m.nodes.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
        std::sort(order.begin(), order.end(), [&](int a, int b) { return m.nodes[a].x() < m.nodes[b].x(); });
        double closest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < order.size(); ++i)
            for (std::size_t j = i + 1; j < order.size(); ++j) {
                const Eigen::Vector3d d = m.nodes[order[j]] - m.nodes[order[i]];
                if (d.x() > 1e-9) break;
                closest = std::min(closest, d.norm());
            }
        EXPECT_GT(closest, 1e-9);
        // Every node belongs to an element.
        std::vector<char> used(m.nodes.size(), 0);
        for (const auto& h : m.hexahedra)
            for (int a : h) used[a] = 1;
        EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
    }
}

TEST(PinMeshSection, SquareEdgeEqualsTheRingStepOnTheDiagonal) {
    // The header's choice a = n/(m + √2·n), measured on the deck-end layer:
    // the square's side from the nodes on y = 0, the diagonal's ring step
    // from the nodes on y = z.
    for (const PinGeometry& g : {PinGeometry{}, withCounts(5, 1, 10, 4, 2), withCounts(2, 4, 10, 4, 2)}) {
        const PinMesh m = makePinMesh(g);
        // The equal-area section is the unit section scaled by 1/√c_n.
        const double rb = 0.5 * g.bar_diameter / std::sqrt(polygonShare(g.core)), n = g.core, ring = g.ring;
        std::vector<double> on_axis, on_diagonal;
        for (int i : m.deck_end) {
            const Eigen::Vector3d& p = m.nodes[i];
            if (p.y() == 0.0) on_axis.push_back(p.z());
            if (p.y() > 0 && std::abs(p.y() - p.z()) < 1e-15) on_diagonal.push_back(radial(p));
        }
        std::sort(on_axis.begin(), on_axis.end());
        std::sort(on_diagonal.begin(), on_diagonal.end());
        ASSERT_EQ(on_axis.size(), std::size_t(g.core + 1 + g.ring));
        ASSERT_EQ(on_diagonal.size(), std::size_t(g.core + g.ring));
        const double a = on_axis[g.core] / rb;
        EXPECT_NEAR(a, n / (ring + std::sqrt(2.0) * n), 1e-14);
        EXPECT_NEAR(a, pinCoreFraction(g.core, g.ring), 1e-14);
        const double square_edge = on_axis[1] - on_axis[0];
        const double ring_step = on_diagonal.back() - on_diagonal[on_diagonal.size() - 2];
        EXPECT_NEAR(ring_step / square_edge, 1.0, 1e-12);
        EXPECT_NEAR(on_diagonal.back(), rb, 1e-15);
    }
}

TEST(PinMeshValidation, CoarsestAllowedCountsResolveTheNeck) {
    // The smallest counts pass; the section rule (arc π·r_n/(4·core) ≤ D_n/4)
    // holds for every core ≥ 2, measured here on the mesh's neck surface.
    PinGeometry g = withCounts(2, 1, 4, 2, 1);
    g.neck_length = 0.04;  // axial element exactly D_n/2 = 10 mm: allowed
    const PinMesh m = makePinMesh(g);
    const double rn = 0.5 * g.neck_diameter / std::sqrt(polygonShare(g.core));  // the equal-area surface
    const double x_mid = g.shank_length + g.transition_length + 0.5 * g.neck_length;
    double longest = 0;
    for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
        const auto& h = m.hexahedra[e];
        if (!m.in_neck[e] || !(m.nodes[h[0]].x() <= x_mid && x_mid < m.nodes[h[4]].x())) continue;
        for (int k = 0; k < 4; ++k) {
            const Eigen::Vector3d& p = m.nodes[h[k]];
            const Eigen::Vector3d& q = m.nodes[h[(k + 1) % 4]];
            if (std::abs(radial(p) - rn) < 1e-14 && std::abs(radial(q) - rn) < 1e-14)
                longest = std::max(longest, (q - p).norm());
        }
    }
    EXPECT_GT(longest, 0.0);
    EXPECT_LE(longest, 0.25 * g.neck_diameter);
}

TEST(PinMeshValidation, InvalidGeometryIsRejectedNamingTheAttribute) {
    struct Case {
        const char* label;
        std::function<void(PinGeometry&)> edit;
        std::string expected;  // a substring of the message
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Case> cases;
    const std::pair<const char*, double PinGeometry::*> lengths[] = {
        {"neck_diameter", &PinGeometry::neck_diameter},
        {"neck_length", &PinGeometry::neck_length},
        {"bar_diameter", &PinGeometry::bar_diameter},
        {"transition_length", &PinGeometry::transition_length},
        {"shank_length", &PinGeometry::shank_length}};
    for (const auto& [name, member] : lengths) {
        const std::string attr = std::string("pin: ") + name + " = ";
        cases.push_back(
            {name, [member = member](PinGeometry& g) { g.*member = 0.0; }, attr + "0 m is not > 0"});
        cases.push_back(
            {name, [member = member](PinGeometry& g) { g.*member = -0.01; }, attr + "-0.01 m is not > 0"});
        cases.push_back({name, [member = member, nan](PinGeometry& g) { g.*member = nan; }, attr});
        cases.push_back({name, [member = member, inf](PinGeometry& g) { g.*member = inf; },
                         attr + "inf m is not finite"});
    }
    cases.push_back({"neck wider than bar", [](PinGeometry& g) { g.neck_diameter = 0.04; },
                     "pin: neck_diameter = 0.04 m is not < bar_diameter (0.032 m)"});
    cases.push_back({"neck as wide as bar", [](PinGeometry& g) { g.neck_diameter = 0.032; },
                     "pin: neck_diameter = 0.032 m is not < bar_diameter (0.032 m)"});
    cases.push_back({"core", [](PinGeometry& g) { g.core = 1; }, "pin: core = 1 is not >= 2"});
    cases.push_back({"ring", [](PinGeometry& g) { g.ring = 0; }, "pin: ring = 0 is not >= 1"});
    cases.push_back({"ring negative", [](PinGeometry& g) { g.ring = -3; }, "pin: ring = -3 is not >= 1"});
    cases.push_back(
        {"along_neck", [](PinGeometry& g) { g.along_neck = 3; }, "pin: along_neck = 3 is not >= 4"});
    cases.push_back({"along_transition", [](PinGeometry& g) { g.along_transition = 1; },
                     "pin: along_transition = 1 is not >= 2"});
    cases.push_back(
        {"along_shank", [](PinGeometry& g) { g.along_shank = 0; }, "pin: along_shank = 0 is not >= 1"});
    cases.push_back({"neck too coarse",
                     [](PinGeometry& g) {
                         g.neck_length = 0.05;
                         g.along_neck = 4;
                     },
                     "pin: along_neck = 4 gives 12.5 mm elements along the neck, coarser than "
                     "neck_diameter/2 = 10 mm; raise along_neck"});
    cases.push_back({"too many nodes", [](PinGeometry& g) { g.core = 100000; }, "lower core"});

    for (const Case& c : cases) {
        PinGeometry g;
        c.edit(g);
        try {
            makePinMesh(g);
            ADD_FAILURE() << c.label << ": no exception";
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(c.expected), std::string::npos)
                << c.label << ": message \"" << what << "\" lacks \"" << c.expected << "\"";
        }
        // The same rule, without building a mesh.
        EXPECT_THROW(validatePinGeometry(g), std::invalid_argument) << c.label;
    }
}

}  // namespace
}  // namespace catapult::fe
