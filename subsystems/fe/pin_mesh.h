#pragma once
/// Hexahedral mesh of the holdback's breaking pin, generated from its
/// dimensions.
///
/// Frame and units: the pin frame P, SI (m). The pin's axis is +x, from the
/// deck end (x = 0) to the fitting end (x = L); y and z span the
/// cross-section; the caller places the mesh along the holdback line.
///
/// Profile: an axisymmetric tension bar of radius r(x),
///
///      r_b ________                                        ________
///                  ‾‾-_                                _-‾‾
///      r_n             ‾-____________________________-‾
///         | shank  | transition |      neck      | transition | shank  |
///         0       L_s       L_s + L_t                      L − L_s      L → x
///
///   shank       0 ≤ x ≤ L_s:            r = r_b = D_b/2
///   transition  s = (x − L_s)/L_t:      r = r_n + (r_b − r_n)·(1 + cos πs)/2
///               (r_b at s = 0, r_n at s = 1, zero slope at both ends)
///   neck        length L_n:             r = r_n = D_n/2
///   then the transition mirrored and the second shank: r(x) = r(L − x),
///   L = 2·L_s + 2·L_t + L_n.
/// Volume of the solid of revolution, V = ∫πr² dx: with m = (r_b + r_n)/2 and
/// Δ = r_b − r_n, ∫₀¹r² ds over a transition is m² + Δ²/8 (the cross term
/// of cos πs integrates to zero), so
///   V = π·[2·L_s·r_b² + L_n·r_n² + 2·L_t·(m² + Δ²/8)].
///
/// Cross-section (every node layer, scaled by the layer's r): an O-grid
/// ("butterfly") of the quarter disc y, z ≥ 0 at unit radius,
///
///       z
///       1 ┬‾‾‾-_
///         │ Z    ‾-_
///       a ├───────┐ ‾-_
///         │       │ Y  \    blocks Y and Z: n×m each
///         │ square│     │
///       0 └───────┴─────┴→ y
///         0       a     1
///  * the square [0, a]² with n×n elements (n = core), uniform;
///  * block Y joining the square's edge y = a to the arc 0 ≤ θ ≤ π/4, and its
///    mirror in y = z, block Z, joining z = a to π/4 ≤ θ ≤ π/2; each n×m
///    (m = ring), its node k of line j at the fraction k/m of the straight
///    segment from the square's edge node j to the arc node at θ = (π/4)·j/n.
///    So the quarter arc is split into 2n equal angles; the whole section is
///    then scaled by 1/√c_n (equal area, below).
/// Square size, chosen for element quality: a = n/(m + √2·n) (pinCoreFraction),
/// which makes the square's element edge a/n equal to the ring's radial step
/// along the diagonal, (1 − √2·a)/m, the shortest radial step of the ring;
/// a = 0.481 for the default n = 3, m = 2. Measured on the unit quarter
/// section, n = 3, m = 2 (largest edge ratio of an element; smallest
/// Flanagan–Belytschko length L = (Σₐ|bₐ|²)^(−1/2) of a quad, which sets the
/// explicit time step, over the arc spacing π/(4n)):
///                       a = 0.40   0.481   0.50   0.55   0.60
///     edge ratio          2.25     1.63    1.78   2.35   3.45
///     L_min/arc           0.36     0.433   0.445  0.41   0.34
/// The best a depends on the counts (from 0.30 at n = 2, m = 4 to 0.67 at
/// n = 8, m = 1; no fixed a fits all); over n = 2…8, m = 1…4 the rule's L_min
/// is within 9 % and its edge ratio within 21 % of the best a's, the largest
/// gaps at m = 1. The one inherently skewed corner is the square's corner
/// (a, a), where three elements meet (the O-grid's 135° angles: scaled
/// Jacobian sin 135° = 0.707 whatever a is); the steep middle of the
/// transitions tilts the surface elements further: the smallest corner
/// scaled Jacobian of the default mesh is 0.64 (0.707 in the neck).
/// Full section (quarter = false): the quarter mirrored into the four
/// quadrants, the nodes on y = 0 and z = 0 merged (one node each):
/// (2n + 1)² + 8·n·m nodes, 4·(n² + 2·n·m) elements per layer; quarter:
/// (n + 1)² + m·(2n + 1) nodes, n² + 2·n·m elements per layer.
///
/// Equal-area section. The section through the surface nodes is a polygon
/// (8n sides on the full circle, 2n on the quarter arc) of area πr²·c_n,
/// c_n = (4n/π)·sin(π/(4n)) (0.9886 for n = 3, 0.9936 for n = 4, 0.9971 for
/// n = 6), whatever a and m are. Inscribed in the circle it would make the
/// neck, and so the breaking load σ_u·A, low by 1 − c_n (1.14 % at n = 3, 1.6
/// % at n = 2); so every section node is placed at 1/√c_n of its unit-circle
/// position times r(x): the polygon's area is the circle's, its corners
/// (the surface nodes) 1/√c_n − 1 outside the true surface (0.57 % at n = 3,
/// 0.81 % at n = 2). Along x each element is a frustum of that polygon with
/// straight generators, so V_mesh = Σ_layers π·h·(r₀² + r₀·r₁ + r₁²)/3, which
/// is exact on the shanks and the neck and low only by the transitions'
/// chords (0.07 % at the defaults, second order in their layer spacing).
///
/// Layers along x: along_shank element layers in each shank, along_transition
/// in each transition, along_neck in the neck, uniform within each region;
/// node layer l = 0 … N_L at the deck end … fitting end,
/// N_L = 2·along_shank + 2·along_transition + along_neck.
///
/// Numbering (the conventions of the FE engine, hex8.h):
///   node(l, p) = l·N_sec + p, l the node layer, p the section node;
///   hexahedra layer by layer from the deck end, element e of layer l joining
///   section quad q (anticlockwise about +x in the (y, z) plane, y × z = x) at
///   node layers l (corners 0–3, ζ = −1) and l + 1 (corners 4–7): ξ and η in
///   the section, ζ along +x, right-handed, det(∂X/∂ξ) > 0 at every corner.
///   Quarter section nodes: the square row by row (y fastest), then block Y
///   ring by ring outward (line j fastest), then block Z likewise (without
///   the diagonal, which is block Y's line n). Full section: the quarter's
///   nodes, then the new nodes of the quadrants (−y, +z), (+y, −z),
///   (−y, −z) in the quarter's order; the quads likewise, quadrant by
///   quadrant.
///
/// Rules (validatePinGeometry; std::invalid_argument naming the attribute,
/// its value and what is allowed, e.g. "pin: neck_diameter = 0.04 m is not <
/// bar_diameter (0.032 m)"):
///   all lengths and diameters > 0 and finite; neck_diameter < bar_diameter;
///   core ≥ 2, ring ≥ 1, along_neck ≥ 4, along_transition ≥ 2, along_shank ≥ 1;
///   at most kPinMaxNodes nodes;
///   the neck resolved: its axial element length L_n/along_neck ≤ D_n/2
///   ("raise along_neck"), and its section element size, the arc length of
///   one element at the neck surface π·r_n/(4·core), ≤ D_n/4 ("raise core").
///   The section rule holds for every core ≥ 2 (π·D_n/16 < D_n/4); it is
///   kept so the rule stays stated and checked should the section change.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace catapult::fe {

/// Pin dimensions and mesh density; lengths in m. Defaults: a pin of 20 mm
/// neck on a 32 mm bar.
struct PinGeometry {
    /// D_n, diameter of the neck (the uniform-diameter part); > 0, < bar_diameter.
    double neck_diameter = 0.020;
    /// L_n, length of the neck; > 0.
    double neck_length = 0.025;
    /// D_b, diameter of the bar (the shanks); > neck_diameter.
    double bar_diameter = 0.032;
    /// L_t, length of each transition between bar and neck; > 0.
    double transition_length = 0.012;
    /// L_s, length of each shank; > 0.
    double shank_length = 0.016;
    /// n, elements along each edge of the central square of the quarter
    /// section; ≥ 2 (the quarter arc has 2n elements).
    int core = 3;
    /// m, elements radially between the square and the surface; ≥ 1.
    int ring = 2;
    /// Element layers along the neck; ≥ 4 and ≥ 2·L_n/D_n.
    int along_neck = 10;
    /// Element layers along each transition; ≥ 2.
    int along_transition = 4;
    /// Element layers along each shank; ≥ 1.
    int along_shank = 2;
    /// true: only y ≥ 0, z ≥ 0 is meshed (symmetry planes y = 0 and z = 0);
    /// false: the full section.
    bool quarter = true;
};

/// Largest node count makePinMesh accepts (int indices, memory).
constexpr double kPinMaxNodes = 1.0e8;

/// The generated mesh in the pin frame (m); numbering in the header comment.
/// Node sets are ascending.
struct PinMesh {
    std::vector<Eigen::Vector3d> nodes;         ///< reference positions, m
    std::vector<std::array<int, 8>> hexahedra;  ///< hex8.h numbering
    std::vector<int> deck_end;                  ///< nodes on x = 0
    std::vector<int> fitting_end;               ///< nodes on x = total_length
    std::vector<int> symmetry_y;                ///< nodes on y = 0 (empty for the full section)
    std::vector<int> symmetry_z;                ///< nodes on z = 0 (empty for the full section)
    std::vector<int> element_layer;             ///< axial layer of each element, 0 at the deck end
    std::vector<char> in_neck;                  ///< 1 for the elements of the neck (uniform diameter)
    double total_length = 0.0;                  ///< L = 2·L_s + 2·L_t + L_n, m
    double section_fraction = 1.0;              ///< 0.25 (quarter) or 1: the share of the real pin meshed
};

/// a, the side of the quarter section's central square [0, a]² over the local radius:
/// core/(ring + √2·core) (header comment).
double pinCoreFraction(int core, int ring);
/// c_n: the share of the circle's area of the polygon through the section's
/// surface nodes at unit radius (the equal-area section's scale is 1/√c_n).
double pinPolygonShare(int core);

/// Throws std::invalid_argument naming the first offending attribute, its
/// value and what is allowed (rules in the header comment).
void validatePinGeometry(const PinGeometry& g);

/// Builds the mesh of the header comment. Throws std::invalid_argument for
/// an invalid geometry (validatePinGeometry).
PinMesh makePinMesh(const PinGeometry& g);

}  // namespace catapult::fe
