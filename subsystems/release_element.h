#pragma once
/// Lumped holdback release element: the breaking pin in series with the
/// elastic holdback bar and fittings, d = u + F/k_bar (d the holdback's
/// elongation from hook-up, u the pin's own, k_bar the bar's stiffness).
/// Tension only: a slack holdback carries nothing. SI units. Two laws:
///
/// Bilinear (no rows): the pin is a 1-D elastic–plastic bar, the neck,
///   σ = E·(ε − ε_p) while |σ| < σ_y + H·ε_p (linear isotropic hardening,
///   capped at the ultimate strength σ_u); engineering strain ε = u/L_n,
///   F = σ·A_n. It fractures once ε reaches ε_m (for a uniaxial bar Eq. 26
///   gives ε_eq = |ε|).
///
/// Calibrated (pull and fracture rows, written from the FE pin's slow pull,
/// model/fe_pin.h): the pin's pull is its measured backbone F_b(u), linear
///   between the rows (u_i, F_i), u_0 = 0, F_0 = 0; beyond the last row the
///   last segment goes on (F ≥ 0). Loading past the largest elongation
///   reached, u_max, follows the backbone; below it the pin is elastic with
///   the backbone's initial slope k_0 = F_1/u_1 from (u_max, F_b(u_max)):
///   F = k_0·(u − u_p), u_p = u_max − F_b(u_max)/k_0 its permanent set (if a
///   backbone above its initial slope makes u_p < 0: u_p = 0 and the secant
///   F_b(u_max)/u_max). The series law d = u + F(u)/k_bar is solved exactly
///   on these straight pieces; its solution is unique because every segment
///   slope is > −k_bar (checked: a falling part steeper than the bar would
///   snap the holdback through). It fractures when u reaches
///   u_f(ε_m), linear in the fracture rows (ε_m,j, u_f,j) (one row: that ε_m
///   only); an ε_m outside them is refused (recalibrate: calibratedReleaseElement).
///   ε = u/L_n is reported as the strain (the holdback_strain column).
///
/// Fracture (both): the element's resistance is removed linearly over
///   removal_time, F = (1 − D)·F_intact, D = (t − t_f)/t_removal; the
///   fracture margin (ε − ε_m, or (u − u_f)/u_f·ε_m) is < 0 while intact and
///   0 at fracture, the launch driver's witness.
#include <vector>

namespace catapult {

struct ReleaseElementParams {
    double neck_area = 3.14159e-4;   ///< A_n, m²
    double neck_length = 0.025;      ///< L_n, m
    double E = 205e9;                ///< Young's modulus, Pa
    double nu = 0.29;                ///< Poisson's ratio (enters Eq. 26 in FE)
    double density = 7850;           ///< kg/m³
    double yield = 450e6;            ///< σ_y, Pa
    double ultimate = 585e6;         ///< σ_u, Pa (stress cap)
    double hardening = 450e6;        ///< H, plastic hardening modulus dσ/dε_p, Pa
    double fracture_strain = 0.30;   ///< ε_m
    // The FE pin's material beyond this element's law (fe::ElastoPlasticParams):
    double uniform_strain = 0.12;    ///< ε_u, plastic log strain at the tensile test's largest load
    double damage_onset = 0.20;      ///< ε_d of the damage law
    double damage_at_fracture = 0.20;  ///< D_m, damage at ε_m
    double bar_stiffness = 1.0e8;    ///< k_bar, holdback bar and fittings, N/m
    double removal_time = 1.0e-3;    ///< time over which the failed element's resistance goes, s
    // Calibrated mode (both pairs present; empty: the bilinear law):
    /// The backbone of the pin alone: its elongation u (m, from 0, strictly
    /// increasing) and pull F (N, ≥ 0, 0 at u = 0) on monotonic loading.
    std::vector<double> pull_elongation, pull_force;
    /// The pin's elongation at fracture u_f (m, increasing) for fracture
    /// strains ε_m (strictly increasing); at least one row.
    std::vector<double> fracture_strain_row, fracture_elongation_row;
};

/// History of the element (committed at the end of each accepted step).
struct ReleaseElementHistory {
    double plastic_strain = 0;       ///< ε_p (calibrated: u_p/L_n)
    double max_strain = 0;           ///< largest ε reached
    double max_elongation = 0;       ///< u_max, the pin's largest elongation reached, m
    double failure_time = -1;        ///< t_f, < 0 while intact
};

struct ReleaseElementState {
    double force = 0;                ///< axial force, tension positive, N
    double strain = 0;               ///< neck strain ε (calibrated: u/L_n)
    double elongation = 0;           ///< u, the pin's own elongation (L_n·ε), m
    double plastic_strain = 0;       ///< ε_p after this evaluation (trial; calibrated: u_p/L_n)
    double damage = 0;               ///< D in [0, 1]
    double elastic_energy = 0;       ///< energy stored in neck and bar, J
    /// < 0 intact, 0 at fracture: ε − ε_m (bilinear), (u − u_f)/u_f·ε_m
    /// (calibrated), the FE pin's largest equivalent strain − ε_m (held load).
    double fracture_margin = -1;
};

class ReleaseElement final {
public:
    /// Throws std::invalid_argument naming what is wrong with the rows
    /// (sizes, order, signs, a falling part steeper than −k_bar, an ε_m
    /// outside the fracture rows).
    explicit ReleaseElement(const ReleaseElementParams& p);

    /// true: the rows' law (calibrated from the FE pin); false: bilinear.
    bool calibrated() const { return !p_.pull_elongation.empty(); }

    /// State for elongation d (m) at time t given the committed history.
    ReleaseElementState evaluate(double d, double t, const ReleaseElementHistory& h) const;
    /// Neck stress for strain ε on the monotonic loading curve (no history),
    /// Pa (calibrated: F_b(ε·L_n)/A_n).
    double monotonicStress(double strain) const;
    /// The pin's pull at its own elongation u on monotonic loading, N.
    double backboneForce(double u) const;
    /// The pin's own elongation at fracture on monotonic loading, m:
    /// ε_m·L_n (bilinear) or u_f(ε_m) (calibrated).
    double fracturePinElongation() const;
    /// Axial force at fracture on monotonic loading, N: σ(ε_m)·A_n, or F_b(u_f).
    double fractureForce() const;
    /// The largest force on monotonic loading up to fracture, N (the
    /// bilinear law's is its fracture force; a backbone's may peak before).
    double peakForce() const;
    /// Holdback elongation at which the pin fractures on monotonic loading, m.
    double fractureElongation() const { return fracturePinElongation() + fractureForce() / p_.bar_stiffness; }
    /// Holdback elongation at peakForce() on monotonic loading, m (≤
    /// fractureElongation(); up to it the force rises with the elongation).
    double peakElongation() const;
    /// History after an accepted step that ended in state s at time t: the
    /// plastic strain and largest strain and elongation are kept, and
    /// failure_time is set to t at the first commit whose fracture margin has
    /// reached 0 (the launch driver ends a step exactly there with a witness
    /// function on the margin).
    ReleaseElementHistory commit(const ReleaseElementHistory& h, const ReleaseElementState& s,
                                 double t) const;

    const ReleaseElementParams& params() const { return p_; }

private:
    ReleaseElementState evaluateBilinear(double d, const ReleaseElementHistory& h) const;
    ReleaseElementState evaluateCalibrated(double d, const ReleaseElementHistory& h) const;

    ReleaseElementParams p_;
    double u_f_ = 0;  // calibrated: u_f(ε_m)
};

}  // namespace catapult
