#include "subsystems/fe/pin_mesh.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace catapult::fe {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrtHalf = 0.70710678118654752440;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

[[noreturn]] void fail(const std::string& what) {
    throw std::invalid_argument("pin: " + what);
}

void requirePositiveLength(const char* name, double v) {
    // Written as !(ok) so that NaN fails.
    if (!(v > 0.0)) fail(std::string(name) + " = " + num(v) + " m is not > 0");
    if (!std::isfinite(v)) fail(std::string(name) + " = " + num(v) + " m is not finite");
}

void requireCount(const char* name, int v, int least, const char* why) {
    if (v < least)
        fail(std::string(name) + " = " + std::to_string(v) + " is not >= " + std::to_string(least) + " (" +
             why + ")");
}

// The cross-section of one node layer at unit radius, in the (y, z) plane:
// points and quadrilaterals anticlockwise about +x (y × z = x).
struct Section {
    std::vector<Eigen::Vector2d> points;
    std::vector<std::array<int, 4>> quads;
};

// The O-grid of the quarter disc y, z ≥ 0 (header comment): square nodes
// S(i, j) = (a·i/n, a·j/n); block Y joins the square's edge y = a to the arc
// 0 ≤ θ ≤ π/4, its node Y(j, k) at the fraction k/m of the straight line from
// (a, a·j/n) to (cos θ_j, sin θ_j), θ_j = (π/4)·j/n; block Z is block Y
// mirrored in the diagonal y = z. Y(j, 0) = S(n, j), Z(i, 0) = S(i, n) and
// Z(n, k) = Y(n, k) (the diagonal) are one node each.
Section quarterSection(int n, int m) {
    const double a = pinCoreFraction(n, m);
    Section s;
    const int base_y = (n + 1) * (n + 1);
    const int base_z = base_y + m * (n + 1);
    auto S = [n](int i, int j) { return i + (n + 1) * j; };
    auto Y = [&](int j, int k) { return k == 0 ? S(n, j) : base_y + (k - 1) * (n + 1) + j; };
    auto Z = [&](int i, int k) {
        if (k == 0) return S(i, n);
        if (i == n) return Y(n, k);
        return base_z + (k - 1) * n + i;
    };
    s.points.resize(base_z + m * n);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) s.points[S(i, j)] = {a * i / n, a * j / n};
    for (int k = 1; k <= m; ++k) {
        const double f = double(k) / m;
        for (int j = 0; j <= n; ++j) {
            const double t = 0.25 * kPi * j / n;
            // The diagonal exactly on y = z (cos and sin of π/4 differ in the last bit).
            const Eigen::Vector2d arc =
                j == n ? Eigen::Vector2d(kSqrtHalf, kSqrtHalf) : Eigen::Vector2d(std::cos(t), std::sin(t));
            const Eigen::Vector2d p = (1.0 - f) * Eigen::Vector2d(a, a * j / n) + f * arc;
            s.points[Y(j, k)] = p;
            if (j < n) s.points[Z(j, k)] = {p.y(), p.x()};
        }
    }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) s.quads.push_back({S(i, j), S(i + 1, j), S(i + 1, j + 1), S(i, j + 1)});
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < m; ++k) s.quads.push_back({Y(j, k), Y(j, k + 1), Y(j + 1, k + 1), Y(j + 1, k)});
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < m; ++k) s.quads.push_back({Z(i, k), Z(i + 1, k), Z(i + 1, k + 1), Z(i, k + 1)});
    return s;
}

// The full disc: the quarter mirrored into the four quadrants (sy, sz), a
// quarter node on y = 0 (z = 0) being the same node in the quadrants that
// differ only in sy (sz). Quadrant q = [sy < 0] + 2·[sz < 0]; a node's first
// copy is in the quadrant with the signs of the planes it lies on cleared,
// which comes no later, so each coincident node is created once. A mirror in
// one plane turns the quads clockwise: their order is reversed there.
Section fullSection(const Section& quarter) {
    const int nq = int(quarter.points.size());
    std::vector<std::vector<int>> index(4, std::vector<int>(nq, -1));
    Section s;
    for (int q = 0; q < 4; ++q) {
        const double sy = (q & 1) ? -1.0 : 1.0, sz = (q & 2) ? -1.0 : 1.0;
        for (int p = 0; p < nq; ++p) {
            const Eigen::Vector2d& u = quarter.points[p];
            const int first = q & ~((u.x() == 0.0 ? 1 : 0) | (u.y() == 0.0 ? 2 : 0));
            if (first != q) {
                index[q][p] = index[first][p];
            } else {
                index[q][p] = int(s.points.size());
                s.points.push_back({sy * u.x(), sz * u.y()});
            }
        }
        const bool mirrored = sy * sz < 0.0;
        for (const auto& c : quarter.quads) {
            const std::array<int, 4> e = {index[q][c[0]], index[q][c[1]], index[q][c[2]], index[q][c[3]]};
            s.quads.push_back(mirrored ? std::array<int, 4>{e[0], e[3], e[2], e[1]} : e);
        }
    }
    return s;
}

}  // namespace

double pinCoreFraction(int core, int ring) {
    return core / (ring + std::sqrt(2.0) * core);
}

void validatePinGeometry(const PinGeometry& g) {
    requirePositiveLength("neck_diameter", g.neck_diameter);
    requirePositiveLength("neck_length", g.neck_length);
    requirePositiveLength("bar_diameter", g.bar_diameter);
    requirePositiveLength("transition_length", g.transition_length);
    requirePositiveLength("shank_length", g.shank_length);
    if (!(g.neck_diameter < g.bar_diameter))
        fail("neck_diameter = " + num(g.neck_diameter) + " m is not < bar_diameter (" + num(g.bar_diameter) +
             " m)");
    requireCount("core", g.core, 2, "elements along each edge of the section's central square");
    requireCount("ring", g.ring, 1, "elements between the central square and the surface");
    requireCount("along_neck", g.along_neck, 4, "element layers along the neck");
    requireCount("along_transition", g.along_transition, 2, "element layers along each transition");
    requireCount("along_shank", g.along_shank, 1, "element layers along each shank");

    // Node indices are int: keep the count well inside its range (and the
    // memory reasonable) before anything is allocated.
    const double layers = 2.0 * g.along_shank + 2.0 * g.along_transition + double(g.along_neck) + 1.0;
    const double per_layer = g.quarter ? (g.core + 1.0) * (g.core + 1.0) + g.ring * (2.0 * g.core + 1.0)
                                       : (2.0 * g.core + 1.0) * (2.0 * g.core + 1.0) + 8.0 * g.core * g.ring;
    if (layers * per_layer > kPinMaxNodes)
        fail("the counts give " + num(layers * per_layer) + " nodes, more than " + num(kPinMaxNodes) +
             "; lower core, ring, along_neck, along_transition or along_shank");

    // Resolution of the neck, where the pin yields and breaks.
    const double h_axial = g.neck_length / g.along_neck;
    if (!(h_axial <= 0.5 * g.neck_diameter))
        fail("along_neck = " + std::to_string(g.along_neck) + " gives " + num(1e3 * h_axial) +
             " mm elements along the neck, coarser than neck_diameter/2 = " +
             num(1e3 * 0.5 * g.neck_diameter) + " mm; raise along_neck");
    const double h_section = kPi * 0.5 * g.neck_diameter / (4.0 * g.core);
    if (!(h_section <= 0.25 * g.neck_diameter))
        fail("core = " + std::to_string(g.core) + " gives " + num(1e3 * h_section) +
             " mm elements around the neck surface, coarser than neck_diameter/4 = " +
             num(1e3 * 0.25 * g.neck_diameter) + " mm; raise core");
}

double pinPolygonShare(int core) {
    const double sides = 8.0 * core;
    return sides / (2.0 * kPi) * std::sin(2.0 * kPi / sides);
}

PinMesh makePinMesh(const PinGeometry& g) {
    validatePinGeometry(g);
    const double r_n = 0.5 * g.neck_diameter, r_b = 0.5 * g.bar_diameter;

    // Axial regions, deck end first: element layers, length, and the radius
    // at the fraction s ∈ [0, 1) along the region.
    enum class Kind { Shank, Narrowing, Neck, Widening };
    struct Region {
        Kind kind;
        int layers;
        double length;
    };
    const Region regions[5] = {{Kind::Shank, g.along_shank, g.shank_length},
                               {Kind::Narrowing, g.along_transition, g.transition_length},
                               {Kind::Neck, g.along_neck, g.neck_length},
                               {Kind::Widening, g.along_transition, g.transition_length},
                               {Kind::Shank, g.along_shank, g.shank_length}};
    auto radius = [&](Kind kind, double s) {
        switch (kind) {
        case Kind::Shank: return r_b;
        case Kind::Neck: return r_n;
        // r = r_n + (r_b − r_n)·(1 + cos πs)/2 from r_b to r_n, and mirrored.
        case Kind::Narrowing: return s == 0.0 ? r_b : r_n + (r_b - r_n) * 0.5 * (1.0 + std::cos(kPi * s));
        case Kind::Widening: return r_n + (r_b - r_n) * 0.5 * (1.0 - std::cos(kPi * s));
        }
        return r_b;
    };

    std::vector<double> layer_x, layer_r;
    std::vector<char> layer_in_neck;  // per element layer
    double x0 = 0.0;
    for (const Region& reg : regions) {
        for (int k = 0; k < reg.layers; ++k) {
            const double s = double(k) / reg.layers;
            layer_x.push_back(x0 + reg.length * s);
            layer_r.push_back(radius(reg.kind, s));
            layer_in_neck.push_back(reg.kind == Kind::Neck ? 1 : 0);
        }
        x0 += reg.length;
    }
    layer_x.push_back(x0);
    layer_r.push_back(r_b);

    const Section quarter = quarterSection(g.core, g.ring);
    const Section section = g.quarter ? quarter : fullSection(quarter);
    const int n_sec = int(section.points.size());
    const int n_layers = int(layer_x.size());

    PinMesh mesh;
    mesh.total_length = x0;
    mesh.section_fraction = g.quarter ? 0.25 : 1.0;
    mesh.nodes.reserve(std::size_t(n_sec) * n_layers);
    // Equal area (header): the polygon's section scaled to the circle's.
    const double area_scale = 1.0 / std::sqrt(pinPolygonShare(g.core));
    for (int l = 0; l < n_layers; ++l)
        for (const Eigen::Vector2d& p : section.points)
            mesh.nodes.emplace_back(layer_x[l], area_scale * layer_r[l] * p.x(), area_scale * layer_r[l] * p.y());

    // ζ along +x and the quads anticlockwise about +x: right-handed (hex8.h).
    const std::size_t n_elem = section.quads.size() * std::size_t(n_layers - 1);
    mesh.hexahedra.reserve(n_elem);
    mesh.element_layer.reserve(n_elem);
    mesh.in_neck.reserve(n_elem);
    for (int l = 0; l + 1 < n_layers; ++l) {
        const int lo = l * n_sec, hi = (l + 1) * n_sec;
        for (const auto& q : section.quads) {
            mesh.hexahedra.push_back(
                {lo + q[0], lo + q[1], lo + q[2], lo + q[3], hi + q[0], hi + q[1], hi + q[2], hi + q[3]});
            mesh.element_layer.push_back(l);
            mesh.in_neck.push_back(layer_in_neck[l]);
        }
    }

    const int last = (n_layers - 1) * n_sec;
    for (int p = 0; p < n_sec; ++p) {
        mesh.deck_end.push_back(p);
        mesh.fitting_end.push_back(last + p);
    }
    if (g.quarter) {
        for (int l = 0; l < n_layers; ++l)
            for (int p = 0; p < n_sec; ++p) {
                if (section.points[p].x() == 0.0) mesh.symmetry_y.push_back(l * n_sec + p);
                if (section.points[p].y() == 0.0) mesh.symmetry_z.push_back(l * n_sec + p);
            }
    }
    return mesh;
}

}  // namespace catapult::fe
