#pragma once
/// Lumped holdback release element: a 1-D elastic–plastic bar (the necked
/// breaking pin) in series with the elastic holdback bar and fittings.
///
///   neck: σ = E·(ε − ε_p) while |σ| < σ_y + H·ε_p (linear isotropic hardening,
///         capped at the ultimate strength σ_u); engineering strain ε = ΔL_n/L_n.
///   series: d = L_n·ε + F/k_bar, with d the holdback elongation from hook-up.
///   fracture: once ε reaches ε_m (for a uniaxial bar Eq. 26 gives ε_eq = |ε|)
///         the element's resistance is removed linearly over removal_time,
///         F = (1 − D)·F_intact, D = (t − t_f)/t_removal.
/// Tension only: a slack holdback carries nothing. SI units.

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
    double bar_stiffness = 1.0e8;    ///< k_bar, holdback bar and fittings, N/m
    double removal_time = 1.0e-3;    ///< time over which the failed element's resistance goes, s
};

/// History of the element (committed at the end of each accepted step).
struct ReleaseElementHistory {
    double plastic_strain = 0;       ///< ε_p
    double max_strain = 0;           ///< largest ε reached
    double failure_time = -1;        ///< t_f, < 0 while intact
};

struct ReleaseElementState {
    double force = 0;                ///< axial force, tension positive, N
    double strain = 0;               ///< neck strain ε
    double plastic_strain = 0;       ///< ε_p after this evaluation (trial)
    double damage = 0;               ///< D in [0, 1]
    double elastic_energy = 0;       ///< energy stored in neck and bar, J
};

class ReleaseElement final {
public:
    explicit ReleaseElement(const ReleaseElementParams& p) : p_(p) {}

    /// State for elongation d (m) at time t given the committed history.
    ReleaseElementState evaluate(double d, double t, const ReleaseElementHistory& h) const;
    /// Neck stress for strain ε on the monotonic loading curve (no history), Pa.
    double monotonicStress(double strain) const;
    /// Axial force at fracture on monotonic loading: σ(ε_m)·A_n, N.
    double fractureForce() const { return monotonicStress(p_.fracture_strain) * p_.neck_area; }
    /// Holdback elongation at which the neck reaches ε_m on monotonic loading, m.
    double fractureElongation() const;
    /// History after an accepted step that ended in state s at time t: the
    /// plastic strain and largest strain are kept, and failure_time is set to
    /// t at the first commit whose strain has reached ε_m (the launch driver
    /// ends a step exactly there with a witness function on ε − ε_m).
    ReleaseElementHistory commit(const ReleaseElementHistory& h, const ReleaseElementState& s,
                                 double t) const;

    const ReleaseElementParams& params() const { return p_; }

private:
    ReleaseElementParams p_;
};

}  // namespace catapult
