#include "subsystems/fe/tyre_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace catapult::fe {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

[[noreturn]] void fail(const char* attribute, const std::string& what) {
    throw std::invalid_argument(std::string("tyre attribute '") + attribute + "': " + what);
}

// ∫ρ² dz along the arc from −φ_b to φ_b (header comment).
double arcIntegral(const SectionArc& a) {
    const double s = std::sin(a.bead_angle), c = std::cos(a.bead_angle);
    return a.axial *
           (2.0 * a.centre * a.centre * s + 2.0 * a.centre * a.radial * (a.bead_angle + s * c) +
            2.0 * a.radial * a.radial * (s - s * s * s / 3.0));
}

// The arc through the crown ρ = crown, with axial semi-axis C, that meets the
// rim seat ρ = r_rim at z = ±z_bead.
SectionArc arcThrough(double crown, double C, double z_bead, double r_rim) {
    SectionArc a;
    const double q = z_bead / C;
    const double s = std::sqrt(1.0 - q * q);
    a.axial = C;
    a.radial = (crown - r_rim) / (1.0 + s);
    a.centre = crown - a.radial;
    a.bead_angle = std::atan2(q, -s);
    return a;
}

// Signs of the local coordinates (ξ, η, ζ) at the 8 corners.
constexpr int kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// Smallest det(∂x/∂ξ) over the 8 corners of a trilinear hexahedron.
double minCornerJacobian(const std::vector<Eigen::Vector3d>& x, const std::array<int, 8>& h) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const auto& at : kCorner) {
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        for (int a = 0; a < 8; ++a) {
            const double f[3] = {1.0 + kCorner[a][0] * at[0], 1.0 + kCorner[a][1] * at[1],
                                 1.0 + kCorner[a][2] * at[2]};
            J.col(0) += x[h[a]] * (kCorner[a][0] * f[1] * f[2] / 8.0);
            J.col(1) += x[h[a]] * (kCorner[a][1] * f[0] * f[2] / 8.0);
            J.col(2) += x[h[a]] * (kCorner[a][2] * f[0] * f[1] / 8.0);
        }
        smallest = std::min(smallest, J.determinant());
    }
    return smallest;
}

// 6x⁵ − 15x⁴ + 10x³ on [0, 1], clamped: C² at both ends, so the node
// spacing along the contours stays smooth and the chord errors second order.
double smootherstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}

// The point of the inner arc paired with the outer point at angle φ: where
// the line from the outer point along d meets the inner arc first, d being
// the inward normal of the outer arc over crown and shoulders (|φ| ≤ π/2),
// turned smoothly toward the axial direction −sgn(φ)·e_z between the widest
// point and the bead, where it runs along the bead face on the rim seat.
Eigen::Vector2d innerPartner(const TyreSection& s, double phi) {
    const SectionArc& o = s.outer;
    const SectionArc& in = s.inner;
    const Eigen::Vector2d p = o.point(phi);
    const Eigen::Vector2d normal =
        -Eigen::Vector2d(std::cos(phi) / o.radial, std::sin(phi) / o.axial).normalized();
    const double w = smootherstep((std::abs(phi) - 0.5 * kPi) / (o.bead_angle - 0.5 * kPi));
    const Eigen::Vector2d axial(0.0, phi > 0.0 ? -1.0 : 1.0);
    const Eigen::Vector2d d = ((1.0 - w) * normal + w * axial).normalized();
    // ((p_ρ + t·d_ρ − ρ_i)/A_i)² + ((p_z + t·d_z)/C_i)² = 1, smaller root.
    const double x0 = (p.x() - in.centre) / in.radial, y0 = p.y() / in.axial;
    const double dx = d.x() / in.radial, dy = d.y() / in.axial;
    const double qa = dx * dx + dy * dy, qb = 2.0 * (x0 * dx + y0 * dy),
                 qc = x0 * x0 + y0 * y0 - 1.0;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (!(disc >= 0.0))
        throw std::invalid_argument(
            "tyre attributes 'tread_thickness' / 'carcass_thickness': the inner contour does not "
            "lie under the outer one; use thinner rubber or a larger section");
    const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
    return p + t * d;
}

}  // namespace

Eigen::Vector2d SectionArc::point(double phi) const {
    return {centre + radial * std::cos(phi), axial * std::sin(phi)};
}

double rimWidth(const TyreGeometry& g) {
    return g.rim_width == 0.0 ? kDefaultRimWidthRatio * g.section_width : g.rim_width;
}

double beadThickness(const TyreGeometry& g) {
    return g.bead_thickness == 0.0 ? g.carcass_thickness : g.bead_thickness;
}

void validateTyreGeometry(const TyreGeometry& g) {
    const double R = g.outer_radius, r = g.rim_radius, W = g.section_width;
    const double tt = g.tread_thickness, tc = g.carcass_thickness;
    // Written as !(ok) so that NaN fails every rule.
    if (!(R > 0.0)) fail("outer_radius", num(R) + " m is not > 0");
    if (!std::isfinite(R)) fail("outer_radius", num(R) + " m is not finite");
    if (!(r > 0.0)) fail("rim_radius", num(r) + " m is not > 0");
    if (!(r < R)) fail("rim_radius", num(r) + " m is not < outer_radius (" + num(R) + " m)");
    if (!(W > 0.0)) fail("section_width", num(W) + " m is not > 0");
    if (!std::isfinite(W)) fail("section_width", num(W) + " m is not finite");
    if (!(g.rim_width >= 0.0))
        fail("rim_width", num(g.rim_width) + " m is not >= 0 (0 selects " +
                              num(kDefaultRimWidthRatio) + "*section_width)");
    const double b = rimWidth(g);
    if (!(b < W))
        fail("rim_width", num(b) + " m is not < section_width (" + num(W) +
                              " m): the tyre must be wider than its rim");
    if (!(tt > 0.0)) fail("tread_thickness", num(tt) + " m is not > 0");
    if (!(tt < R - r))
        fail("tread_thickness", num(tt) + " m is not < outer_radius - rim_radius (" + num(R - r) +
                                    " m): the gas needs room between rim and crown");
    if (!(tc > 0.0)) fail("carcass_thickness", num(tc) + " m is not > 0");
    if (!(tc < 0.5 * b))
        fail("carcass_thickness", num(tc) + " m is not < rim_width/2 (" + num(0.5 * b) +
                                      " m): the gas must reach the rim between the beads");
    if (!(g.bead_thickness == 0.0 || (g.bead_thickness >= tc && g.bead_thickness < 0.5 * b)))
        fail("bead_thickness", num(g.bead_thickness) + " m is not 0 or in [carcass_thickness (" +
                                   num(tc) + " m), rim_width/2 (" + num(0.5 * b) + " m))");
    if (g.elements_around < 3)
        fail("elements_around", std::to_string(g.elements_around) + " is not >= 3 (a closed ring)");
    if (g.elements_across < 2)
        fail("elements_across",
             std::to_string(g.elements_across) + " is not >= 2 (a section enclosing gas)");
    if (g.elements_through < 1)
        fail("elements_through", std::to_string(g.elements_through) + " is not >= 1");
    // Node indices are int: keep N_θ·(N_s + 1)·(N_t + 1) well inside its range.
    const double nodes =
        double(g.elements_around) * (g.elements_across + 1.0) * (g.elements_through + 1.0);
    if (nodes > 1.0e8)
        fail("elements_around", "the mesh would have " + num(nodes) +
                                    " nodes; elements_around*(elements_across+1)*"
                                    "(elements_through+1) must be <= 1e8");
}

TyreSection tyreSection(const TyreGeometry& g) {
    validateTyreGeometry(g);
    TyreSection s;
    const double R = g.outer_radius, r = g.rim_radius, W = g.section_width;
    const double tc = g.carcass_thickness;
    s.rim_width = rimWidth(g);
    s.inner_bead_z = 0.5 * s.rim_width - beadThickness(g);
    s.outer = arcThrough(R, 0.5 * W, 0.5 * s.rim_width, r);
    s.inner = arcThrough(R - g.tread_thickness, 0.5 * W - tc, s.inner_bead_z, r);
    s.cavity_volume = kPi * (arcIntegral(s.inner) - 2.0 * r * r * s.inner_bead_z);
    s.rubber_volume = kPi * (arcIntegral(s.outer) - r * r * s.rim_width) - s.cavity_volume;
    return s;
}

int TyreMesh::node(int k, int i, int j) const {
    const int kk = ((k % around) + around) % around;
    return (kk * (across + 1) + i) * (through + 1) + j;
}

TyreMesh generateTyreMesh(const TyreGeometry& g) {
    const TyreSection s = tyreSection(g);
    TyreMesh m;
    m.around = g.elements_around;
    m.across = g.elements_across;
    m.through = g.elements_through;
    const int Nk = m.around, Ns = m.across, Nt = m.through;

    // Section points (ρ, z) of every (i, j), shared by all stations.
    std::vector<Eigen::Vector2d> section((Ns + 1) * (Nt + 1));
    for (int i = 0; i <= Ns; ++i) {
        // (2i − N_s)/N_s: exact integer numerator, so i and N_s − i mirror exactly.
        const double u = double(2 * i - Ns) / Ns;
        Eigen::Vector2d out, in;
        if (i == 0 || i == Ns) {
            // Bead faces exactly on the rim seat (cos φ_b carries rounding).
            const double side = i == 0 ? -1.0 : 1.0;
            in = {g.rim_radius, side * s.inner_bead_z};
            out = {g.rim_radius, side * 0.5 * s.rim_width};
        } else {
            out = s.outer.point(u * s.outer.bead_angle);
            in = innerPartner(s, u * s.outer.bead_angle);
        }
        for (int j = 0; j <= Nt; ++j) {
            const double f = double(j) / Nt;
            section[i * (Nt + 1) + j] = (1.0 - f) * in + f * out;
        }
    }

    m.nodes.resize(std::size_t(Nk) * (Ns + 1) * (Nt + 1));
    for (int k = 0; k < Nk; ++k) {
        const double theta = 2.0 * kPi * k / Nk;
        const double c = std::cos(theta), sn = std::sin(theta);
        for (int i = 0; i <= Ns; ++i)
            for (int j = 0; j <= Nt; ++j) {
                const Eigen::Vector2d& p = section[i * (Nt + 1) + j];
                m.nodes[m.node(k, i, j)] = Eigen::Vector3d(p.x() * c, p.x() * sn, p.y());
            }
    }

    // Tread band: outer points at or above the widest point, |φ| ≤ π/2 on the
    // outer arc (the tolerance keeps a node exactly at the widest point in).
    auto inTread = [&](int i) {
        const double u = double(2 * i - Ns) / Ns;
        return std::abs(u) * s.outer.bead_angle <= 0.5 * kPi + 1e-12;
    };

    m.hexahedra.reserve(std::size_t(Nk) * Ns * Nt);
    m.region.reserve(m.hexahedra.capacity());
    for (int k = 0; k < Nk; ++k)
        for (int i = 0; i < Ns; ++i)
            for (int l = 0; l < Nt; ++l) {
                m.hexahedra.push_back({m.node(k, i, l), m.node(k + 1, i, l),
                                       m.node(k + 1, i + 1, l), m.node(k, i + 1, l),
                                       m.node(k, i, l + 1), m.node(k + 1, i, l + 1),
                                       m.node(k + 1, i + 1, l + 1), m.node(k, i + 1, l + 1)});
                m.region.push_back(inTread(i) && inTread(i + 1) ? TyreRegion::Tread
                                                                : TyreRegion::Sidewall);
            }

    m.inner_quads.reserve(std::size_t(Nk) * Ns);
    m.outer_quads.reserve(std::size_t(Nk) * Ns);
    for (int k = 0; k < Nk; ++k)
        for (int i = 0; i < Ns; ++i) {
            m.inner_quads.push_back({m.node(k, i, 0), m.node(k + 1, i, 0), m.node(k + 1, i + 1, 0),
                                     m.node(k, i + 1, 0)});
            m.outer_quads.push_back({m.node(k, i, Nt), m.node(k + 1, i, Nt),
                                     m.node(k + 1, i + 1, Nt), m.node(k, i + 1, Nt)});
        }
    // (k, −z bead) → (k, +z bead) → (k+1, +z bead) → (k+1, −z bead): e_z × e_θ
    // = −e_ρ, toward the axle, and each edge runs opposite to its inner quad's.
    m.rim_quads.reserve(Nk);
    for (int k = 0; k < Nk; ++k)
        m.rim_quads.push_back(
            {m.node(k, 0, 0), m.node(k, Ns, 0), m.node(k + 1, Ns, 0), m.node(k + 1, 0, 0)});

    for (int k = 0; k < Nk; ++k)
        for (int i = 0; i <= Ns; ++i)
            for (int j = 0; j <= Nt; ++j) {
                if (i == 0 || i == Ns) m.rim_nodes.push_back(m.node(k, i, j));
                if (j == Nt && inTread(i)) m.tread_nodes.push_back(m.node(k, i, j));
                if (j == Nt && i > 0 && i < Ns) m.deck_nodes.push_back(m.node(k, i, j));
            }

    for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
        const double detJ = minCornerJacobian(m.nodes, m.hexahedra[e]);
        if (!(detJ > 0.0)) {
            const int i = int(e / Nt) % Ns;
            throw std::invalid_argument(
                "tyre attributes 'tread_thickness' / 'carcass_thickness': the section is too "
                "thick for its size, element " +
                std::to_string(e) + " (section element " + std::to_string(i) + " of " +
                std::to_string(Ns) + ") inverts (corner Jacobian " + num(detJ) +
                " m^3); use thinner rubber or a larger section");
        }
    }
    return m;
}

}  // namespace catapult::fe
