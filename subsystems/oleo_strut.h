#pragma once
/// Oleo-pneumatic shock strut: air spring (Eq. 20), orifice damping (Eq. 21),
/// bearing friction and end stops. Stroke s is compression from fully extended
/// (m, positive compressed); stroke rate ṡ (m/s, positive compressing). The
/// strut force F (N) is positive when it pushes the piston out (resists
/// compression). SI units throughout.
///
/// Air spring (Eq. 20, read as a two-stage strut with a floating separator):
///   s ≤ S_H0:  p = p0·(V0/(V0 − A·s))^γ                (Eq. 20, first branch)
///   S_H0 is where p reaches the high-chamber precharge p0_high:
///              S_H0 = V0·(1 − (p0/p0_high)^(1/γ))/A
///   s > S_H0:  both chambers compress at a common pressure,
///              p = p0_high·(V_s/(V_s − A·(s − S_H0)))^γ,  V_s = V_L(S_H0) + V0_high,
///              V_L(S_H0) = V0 − A·S_H0.
///   F_a = A·(p − p_atm).
/// The printed second branch of Eq. 20 adds a separate high-chamber term and
/// keeps compressing the low chamber alone, which jumps at S_H0 and locks the
/// strut where A·s = V0 (0.27 m for the default nose strut, short of its
/// 0.45 m stroke); the common-pressure reading is continuous and is what a
/// two-stage strut with a separator piston does.
/// Orifice damping (Eq. 21), opposing ṡ:
///   F_h = sgn(ṡ)·ṡ²·[ρ·A_h³/(2·C_d²·A_d²) + ρ·A_hl³/(2·C_dl²·A_dl²)]
///   with the compression (ṡ ≥ 0) or extension (ṡ < 0) coefficients; a return
///   term whose A_hl or A_dl is zero is absent (check valve wide open).
/// Bearing friction: F_f = μ·|side load|·ṡ/√(ṡ² + v_f²).
/// End stops: top-out (s < 0) and bottom-out (s > stroke) penalty springs
///   k·penetration + c·penetration rate, one-sided (they push, never pull).

namespace catapult {

struct OleoStrutParams {
    // Air spring, low-pressure (or only) chamber: F_a = A_a·(p − p_atm).
    double piston_area = 0.0113;      ///< A_a, m²
    double stroke = 0.45;             ///< usable stroke, m
    double p0 = 0.9e6;                ///< absolute pressure fully extended, Pa
    double V0 = 3.0e-3;               ///< gas volume fully extended, m³
    // Second stage (two-stage strut); V0_high = 0 means single stage.
    double p0_high = 0.0;             ///< high-pressure chamber precharge, Pa
    double V0_high = 0.0;             ///< high-pressure chamber volume, m³
    double gamma = 1.1;               ///< polytropic exponent
    double p_atm = 101325.0;          ///< atmospheric pressure, Pa
    // Orifice damping, Eq. 21: compression (ṡ ≥ 0) and extension (ṡ < 0).
    double oil_density = 850.0;       ///< ρ_h, kg/m³
    double hydraulic_area = 0.0113;   ///< A_h, area pumping oil through the main orifice, m²
    double orifice_area = 3.0e-4;     ///< A_d, main orifice, m²
    double Cd_compression = 0.8;      ///< C_d⁺
    double Cd_extension = 0.8;        ///< C_d⁻ (main orifice in extension)
    double return_hydraulic_area = 0.0;   ///< A_hl, area pumping oil through the return holes, m²
    double return_area_compression = 0.0; ///< A_dl⁺ (check valve open area in compression), m²
    double return_area_extension = 1.2e-4; ///< A_dl⁻, m²
    double Cd_return_compression = 0.7;   ///< C_dl⁺
    double Cd_return_extension = 0.7;     ///< C_dl⁻
    // Bearing friction μ·|side load|, regularised over a stroke-rate band.
    double friction_coefficient = 0.1;
    double friction_velocity = 0.01;  ///< m/s over which friction reaches full value
    // End stops: stiff penalty springs with damping past s < 0 and s > stroke.
    double stop_stiffness = 5.0e7;    ///< N/m
    double stop_damping = 1.0e5;      ///< N·s/m (about half critical for 100–200 kg on the stop)
};

/// The forces making up the strut load at one instant, and its power split.
struct OleoStrutForces {
    double air = 0;       ///< air spring, N
    double damping = 0;   ///< orifice damping, N
    double friction = 0;  ///< bearing friction, N
    double stop = 0;      ///< end stops (elastic + damping), N
    double stop_damping = 0; ///< damping part of the stop force, N
    double total() const { return air + damping + friction + stop; }
};

class OleoStrut final {
public:
    explicit OleoStrut(const OleoStrutParams& p);

    /// Air spring force F_a(s), Eq. 20 as read in the comment of the .cpp (N).
    double airForce(double s) const;
    /// Gas pressure (absolute, Pa) acting on the piston at stroke s.
    double gasPressure(double s) const;
    /// Stroke at which the high-pressure chamber starts to compress (S_H0), m;
    /// +∞ for a single-stage strut.
    double secondStageStroke() const { return s_h0_; }
    /// Energy stored in the gas relative to full extension, ∫₀ˢ F_a ds (J).
    double airEnergy(double s) const;

    /// Orifice damping force, Eq. 21 (N); opposes the stroke rate.
    double dampingForce(double s_dot) const;

    /// All forces on the piston; side_load is the magnitude of the load
    /// normal to the strut axis at the bearings (N).
    OleoStrutForces forces(double s, double s_dot, double side_load) const;
    /// Elastic energy in the end stops at s (J).
    double stopEnergy(double s) const;

    const OleoStrutParams& params() const { return p_; }

private:
    OleoStrutParams p_;
    double s_h0_;      // S_H0
    double V_l_h0_;    // low-chamber volume at S_H0
};

}  // namespace catapult
