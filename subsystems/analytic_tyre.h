#pragma once
#include <vector>
/// Analytic (reduced-fidelity) aircraft tyre on a flat deck.
///
///   radial:  δ = R − h (h: axle height above the deck), δ̇ = −ḣ;
///            N = max(0, F_el(δ) + c·δ̇) while δ > 0, else 0;
///            F_el = k·δ·(1 + δ/δ_s), or, when a load–deflection table is
///            given (calibrated from the FE tyre), linear interpolation in it
///            (extrapolated with the last slope).
///   slip:    transient slip with relaxation length σ (first-order brush):
///            σ·dκ/dt = v_slip − |v_x|·κ,  v_slip = v_x − ω·R_e,  R_e = R − δ/3;
///            F_x = −μ·N·(2/π)·atan(π·C·κ/(2μ))  (slope −C·N at small κ, capped
///            by Coulomb μ·N); at standstill the tyre acts as a spring C·N/σ.
///   lateral: σ·dα/dt = v_y − |v_x|·α,  F_y = −μ·N·(2/π)·atan(π·C_α·α/(2μ)).
///   airborne (δ ≤ 0): no forces; κ and α relax to zero at (|v_x| + 1 m/s)/σ.
///   rolling: resistance moment −f_rr·N·R_e·ω/√(ω² + ω₀²) on the wheel
///            (ω₀·R_e = 0.3 m/s), which the tyre turns into a drag f_rr·N.
///   spin:    moment on the wheel about its axle, positive spinning forward:
///            −F_x·R_e + rolling moment.
/// Forces are on the tyre at the contact point, in deck axes. SI units.

namespace catapult {

struct AnalyticTyreParams {
    double outer_radius = 0.279;        ///< R, m
    double rim_radius = 0.127;          ///< m (deflection limit R − r_rim)
    double section_width = 0.168;       ///< m
    double pressure = 2.4e6;            ///< inflation, Pa (reported; FE tyre uses it)
    double stiffness = 2.5e6;           ///< k, N/m at small deflection
    double stiffening_deflection = 0.05;///< δ_s, m (F_el = kδ(1+δ/δ_s))
    std::vector<double> table_deflection; ///< optional F(δ) table, m
    std::vector<double> table_load;       ///< optional F(δ) table, N
    double load_radius = 0.0;             ///< as read: the table's unloaded radius (0: outer_radius); the reader moves it into outer_radius
    double damping = 3.0e3;             ///< c, N·s/m
    double rolling_resistance = 0.02;   ///< f_rr
    double friction = 0.8;              ///< μ_peak
    double slip_stiffness = 10.0;       ///< C, longitudinal force per unit slip per N of load
    double cornering_stiffness = 8.0;   ///< per rad per N of load
    double relaxation_length = 0.3;     ///< σ, m
    double mass = 15.0;                 ///< wheel + tyre mass, kg
    double spin_inertia = 0.5;          ///< about the axle, kg·m²
};

struct TyreContact {
    double deflection = 0;   ///< δ, m
    double normal = 0;       ///< N ≥ 0, N
    double normal_elastic = 0;
    double fx = 0;           ///< force on the tyre along deck X, N
    double fy = 0;           ///< along deck Y, N
    double spin_torque = 0;  ///< moment on the wheel about its axle (positive spins forward), N·m
    double rolling_radius = 0;
    double kappa_dot = 0;    ///< du/dt of the longitudinal slip state, 1/s
    double alpha_dot = 0;    ///< d/dt of the lateral slip state, 1/s
};

class AnalyticTyre final {
public:
    explicit AnalyticTyre(const AnalyticTyreParams& p);

    /// Elastic radial load at deflection δ (N), 0 for δ ≤ 0.
    double elasticLoad(double deflection) const;
    /// Energy stored at deflection δ, ∫₀^δ F_el dδ (J).
    double elasticEnergy(double deflection) const;

    /// Contact for axle height h and its rate, axle velocity (vx, vy) along
    /// the deck, wheel spin ω (rad/s, positive rolling forward) and the slip
    /// states (κ, α).
    TyreContact contact(double h, double h_dot, double vx, double vy,
                        double omega, double kappa, double alpha) const;

    const AnalyticTyreParams& params() const { return p_; }

private:
    AnalyticTyreParams p_;
};

}  // namespace catapult
