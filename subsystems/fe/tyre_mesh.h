#pragma once
/// Hexahedral mesh of an aircraft bias tyre, generated from its dimensions.
///
/// Frame and units: the wheel frame W, SI (m). The axle is +z, the origin is
/// the wheel centre and z = 0 the tyre's mid-plane; the caller rotates the
/// mesh into place. A point of the section (meridian half-plane) is (ρ, z),
/// ρ the distance from the axle; around the axle it is placed at angle θ as
/// p = (ρ·cos θ, ρ·sin θ, z).
///
/// Cross-section: the outer and the inner contour of the rubber are two
/// elliptical arcs centred on the mid-plane, each running from one bead over
/// the crown to the other bead; the bead faces sit on the rim seat ρ = r_rim.
///
///      ρ
///      ↑                  crown: ρ = R (outer), R − t_t (inner)
///      │           ___----‾‾‾‾‾‾‾‾‾‾‾‾----___
///      │       _-‾‾     __---‾‾‾‾‾‾---__     ‾‾-_
///      │     /      _-‾                  ‾-_      \   ← shoulders
///      │    |      /       gas cavity       \      |   ← widest point: z = ±W/2
///      │    |     |                          |     |     (outer), ±(W/2 − t_c) (inner)
///      │     \     \                        /     /
///      │      ‾-_   ‾-_                  _-‾   _-‾     sidewalls, about t_c thick
///      │ r_rim   ‾‾‾‾‾‾‾==================‾‾‾‾‾‾‾      beads on the rim seat ρ = r_rim,
///      │       −b/2   −z_b              z_b   b/2      rim closure (===) between ±z_b
///      └───────────────────────┼──────────────────────→ z (axle)
///                              0            z_b = b/2 − t_c
///
///   outer arc:  ρ = ρ_o + A_o·cos φ,  z = (W/2)·sin φ,          |φ| ≤ φ_o
///   inner arc:  ρ = ρ_i + A_i·cos φ,  z = (W/2 − t_c)·sin φ,    |φ| ≤ φ_i
/// Each arc is fixed by its crown (φ = 0: ρ = R, resp. R − t_t), its widest
/// half-width (W/2, resp. W/2 − t_c) and its bead point (r_rim, ±b/2), resp.
/// (r_rim, ±z_b):
///   s_o = √(1 − (b/W)²),              A_o = (R − r_rim)/(1 + s_o),        ρ_o = R − A_o
///   s_i = √(1 − (z_b/(W/2 − t_c))²),  A_i = (R − t_t − r_rim)/(1 + s_i),  ρ_i = R − t_t − A_i
///   φ_o = atan2(b/W, −s_o),  φ_i = atan2(z_b/(W/2 − t_c), −s_i)       (both in (π/2, π))
/// So the outer dimensions are exactly those of the model file (outer radius
/// R, section width W, rim radius r_rim); the rubber is t_t thick at the crown,
/// thins smoothly over the shoulders to about t_c at the widest point, and is
/// t_c thick (axially) at the beads. Ellipses rather than a circle because the
/// two default tyres have section height over width (R − r_rim)/W of 0.90
/// (nose, 22×6.6-10) and 0.67 (main, 30×11.5-14.5): one shape fits both.
///
/// Analytic volumes (Pappus–Green: V = 2π∬ρ dA = π∮ρ² dz, anticlockwise in
/// the (ρ, z) plane), with, for an arc of centre ρ_c, semi-axes A (ρ), C (z)
/// and bead angle φ_b,
///   I = ∫ρ² dz = C·[2ρ_c²·sin φ_b + 2ρ_c·A·(φ_b + sin φ_b·cos φ_b)
///                  + 2A²·(sin φ_b − sin³φ_b/3)]:
///   gas cavity (inner arc closed by the rim seat): V_gas = π·(I_i − 2·r_rim²·z_b)
///   rubber (outer arc closed by the rim, minus the cavity):
///                                     V_rubber = π·(I_o − r_rim²·b) − V_gas
///
/// Mesh: N_θ stations around, θ_k = 2πk/N_θ. N_s elements along the section:
/// outer node i at φ = u_i·φ_o, u_i = (2i − N_s)/N_s; its inner partner is
/// where the line from it along d meets the inner arc, d being the inward
/// normal of the outer arc over crown and shoulders (|φ| ≤ π/2) and turning
/// smoothly (smootherstep, 6x⁵ − 15x⁴ + 10x³, in |φ| from π/2 to φ_o) to the
/// axial direction ∓e_z at the beads, whose faces lie on the rim seat. So the
/// lines through the thickness are nearly normal to the rubber: for the two
/// default tyres the worst scaled corner Jacobian (det J over the product of
/// the edge lengths) is 0.79 and 0.69, at the bead, where the sidewall leaves
/// the rim seat at 40–50°, against 0.53 and 0.42 when both arcs are split at
/// equal fractions of their bead angles. N_t layers through the thickness: node j at the
/// fraction j/N_t of the straight segment from the inner to the outer node.
/// Every node lies on the analytic contours, so the mesh volume is
/// independent of N_t and converges to V_rubber at second order in 1/N_θ
/// and 1/N_s (inscribed chords).
///
/// Numbering (the conventions of the FE engine):
///   node(k, i, j) = (k·(N_s + 1) + i)·(N_t + 1) + j,  k around, i across, j through
///   hexahedron (k, i, l) = (k·N_s + i)·N_t + l, local ξ along θ, η along the
///   section (from the −z bead to the +z bead), ζ outward through the
///   thickness; corners 0–3 at ζ = −1 and 4–7 at ζ = +1, anticlockwise about
///   +ζ: (k,i), (k+1,i), (k+1,i+1), (k,i+1). (e_θ, e_η, e_ζ) is right-handed,
///   so every corner Jacobian is positive (checked when generating).
///   Inner quad k·N_s + i is the ζ = −1 face of hexahedron (k, i, 0), its
///   normal pointing out of the gas into the rubber; outer quad k·N_s + i is
///   the ζ = +1 face of hexahedron (k, i, N_t − 1), pointing away from the
///   rubber; rim quad k joins the two inner bead nodes of stations k and k+1,
///   pointing toward the axle (out of the gas). Inner and rim quads together
///   are a closed surface with outward (out of the gas) normals.
///   The rim closure uses the bead nodes only: the rim seat between the beads
///   is a flat strip in z, so intermediate nodes would not change the enclosed
///   volume, and they would be massless nodes that belong to no hexahedron.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace catapult::fe {

/// Tyre dimensions and mesh density. Names follow the proposed XML attributes
/// of <tyre>; all lengths in m. Defaults: the nose tyre 22×6.6-10 of
/// reference/parameters.md (size S), thicknesses A.
struct TyreGeometry {
    /// R, unloaded outer radius at the crown; > 0.
    double outer_radius = 0.279;
    /// r_rim, bead seat radius (half the rim diameter, 10 in); in (0, R − t_t).
    double rim_radius = 0.127;
    /// W, section width, the widest axial extent of the tyre; > 0.
    double section_width = 0.168;
    /// b, width between the rim flanges (the outer faces of the beads); in
    /// (2·t_c, W); 0 selects kDefaultRimWidthRatio·W.
    double rim_width = 0.0;
    /// t_t, rubber thickness at the crown (tread and the carcass under it);
    /// in (0, R − r_rim). A: about twice the sidewall.
    double tread_thickness = 0.020;
    /// t_c, carcass (sidewall) thickness at the widest point, and the axial
    /// thickness of each bead; in (0, b/2). A: 10 mm for a 22×6.6-10.
    double carcass_thickness = 0.010;
    /// t_b, axial thickness of each bead on the rim seat (the bead bundle and
    /// the lower sidewall over it, thicker than the sidewall in a real tyre);
    /// the inner contour runs from the widest point down to z_b = b/2 − t_b.
    /// In [t_c, b/2); 0 selects t_c.
    double bead_thickness = 0.0;
    /// N_θ, elements around the circumference; ≥ 3.
    int elements_around = 48;
    /// N_s, elements along the section contour from bead to bead; ≥ 2.
    int elements_across = 16;
    /// N_t, elements through the rubber thickness; ≥ 1.
    int elements_through = 1;
};

/// Rim width over section width when rim_width is 0. Assumed (A), not taken
/// from a rim table: aircraft tyres sit on rims a little narrower than their
/// section, typically two thirds to three quarters of it; give rim_width
/// explicitly when the tyre's rim is known.
constexpr double kDefaultRimWidthRatio = 0.7;

/// b: rim_width, or kDefaultRimWidthRatio·section_width when it is 0 (m).
double rimWidth(const TyreGeometry& g);

/// t_b: bead_thickness, or carcass_thickness when it is 0 (m).
double beadThickness(const TyreGeometry& g);

/// Throws std::invalid_argument naming the first offending attribute, its
/// value and what is allowed ("attribute 'rim_radius': 0.3 m is not < ...").
/// Rules: R > 0; 0 < r_rim < R − t_t; W > 0; 0 ≤ rim_width, b < W;
/// 0 < t_t < R − r_rim; 0 < t_c < b/2; N_θ ≥ 3, N_s ≥ 2, N_t ≥ 1.
void validateTyreGeometry(const TyreGeometry& g);

/// One elliptical arc of the section: ρ = centre + radial·cos φ,
/// z = axial·sin φ for |φ| ≤ bead_angle (m, rad).
struct SectionArc {
    double centre = 0;      ///< ρ_c, m
    double radial = 0;      ///< A, semi-axis along ρ, m
    double axial = 0;       ///< C, semi-axis along z, m
    double bead_angle = 0;  ///< φ_b in (π/2, π), rad

    /// (ρ, z) of the arc at angle φ, m.
    Eigen::Vector2d point(double phi) const;
};

/// The cross-section of the header comment and its analytic volumes.
struct TyreSection {
    double rim_width = 0;          ///< b, m
    double inner_bead_z = 0;       ///< z_b = b/2 − t_c, half-width of the rim closure, m
    SectionArc outer;              ///< outer contour (centre ρ_o, A_o, W/2, φ_o)
    SectionArc inner;              ///< inner contour, the gas boundary (ρ_i, A_i, W/2 − t_c, φ_i)
    double rubber_volume = 0;      ///< V_rubber, the section revolved, m³
    double cavity_volume = 0;      ///< V_gas, inside the inner contour and the rim seat, m³
};

/// The section of a valid geometry (validated here).
TyreSection tyreSection(const TyreGeometry& g);

/// Which part of the tyre a hexahedron belongs to.
enum class TyreRegion : unsigned char {
    Sidewall,  ///< from the bead to the widest point of the outer contour
    Tread,     ///< crown and shoulders: outer face at or above the widest point
};

/// The generated mesh, in the wheel frame (m); see the header comment for
/// the numbering and orientation.
struct TyreMesh {
    int around = 0;   ///< N_θ
    int across = 0;   ///< N_s
    int through = 0;  ///< N_t

    std::vector<Eigen::Vector3d> nodes;            ///< reference positions
    std::vector<std::array<int, 8>> hexahedra;     ///< rubber
    std::vector<TyreRegion> region;                ///< per hexahedron
    /// Rubber faces bounding the gas, normal out of the gas (into the rubber);
    /// also the fabric membrane elements on the rubber's inner nodes.
    std::vector<std::array<int, 4>> inner_quads;
    /// Rim seat between the inner bead nodes, normal toward the axle (out of
    /// the gas); with inner_quads a closed, consistently oriented surface.
    std::vector<std::array<int, 4>> rim_quads;
    /// Outer rubber faces, normal pointing away from the rubber.
    std::vector<std::array<int, 4>> outer_quads;
    /// Nodes on the bead faces (ρ = r_rim, all layers): they follow the wheel
    /// rigidly. Ascending.
    std::vector<int> rim_nodes;
    /// Outer-surface nodes of the tread band (crown and shoulders, ρ at or
    /// above the outer contour's widest point): the candidates for deck
    /// contact. Ascending.
    std::vector<int> tread_nodes;
    /// Outer-surface nodes off the bead faces (tread, shoulders and sidewalls):
    /// the candidates for deck contact. A tyre pressed past about two thirds
    /// of its section height folds its sidewalls onto the deck below the
    /// tread band; they bear on it there. Ascending.
    std::vector<int> deck_nodes;

    /// Index of node (k around, i across, j through); k is taken modulo N_θ.
    int node(int k, int i, int j) const;
};

/// Builds the mesh of the header comment. Throws std::invalid_argument for an
/// invalid geometry (validateTyreGeometry) or when the section is so thick for
/// its size that an element would invert (a corner Jacobian ≤ 0).
TyreMesh generateTyreMesh(const TyreGeometry& g);

}  // namespace catapult::fe
