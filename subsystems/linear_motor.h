#pragma once
/// Electromagnetic catapult: a permanent-magnet linear synchronous motor
/// (Eqs. 24–25), its thrust controller and the shuttle brake.
///
///   Eq. 24: F = m·E/(v_s·Z²)·[U·(X·sinθ + R·cosθ) − E·R] per stator block,
///           Z² = R² + X², X = ω·L, ω = 2π·f, m phases.
///   Eq. 25: synchronous speed v_s = 2τf; the EMF E = ω·λ/√2 (RMS), which is
///           Eq. 25's 2√2·f·N_w·K_w·τ·b_e·B̄ with λ = 2·N_w·K_w·τ·b_e·B̄/π.
///   Since E/v_s = π·λ/(√2·τ) is constant, F stays finite at standstill.
/// The supply frequency follows the shuttle (f = v/2τ), so the motor always
/// runs synchronous. The controller delivers the programmed thrust with the
/// phase current in phase with the EMF (thrust per ampere is highest there):
///   I = F_block/(m·E/v_s),  U = |E + (R + jX)·I|,  θ = arg(E + (R + jX)·I).
/// When that U exceeds the voltage limit, U is held at the limit and the load
/// angle advanced to deliver the thrust from Eq. 24,
///   Z·U·sin(θ + ψ) = F_block·Z²/(m·E/v_s) + E·R,  ψ = atan2(R, X),
/// up to the load angle of maximum thrust (sinθ = X/Z), beyond which the
/// thrust is voltage-limited. The power limit caps F·v_s. SI units; U, E, I RMS.

namespace catapult {

struct LinearMotorParams {
    int blocks = 8;                 ///< parallel stator blocks acting on the shuttle
    int phases = 3;                 ///< m
    double pole_pitch = 0.08;       ///< τ, m
    double flux_linkage = 0.20;     ///< λ, peak, Wb
    double resistance = 5e-3;       ///< R per phase, Ω
    double inductance = 20e-6;      ///< L per phase, H
    double voltage_limit = 1520.0;  ///< line-to-line peak, V
    double power_limit = 60e6;      ///< electromagnetic power limit (all blocks), W
};

/// Programmed thrust: take-tension, a linear rise from fire time, hold.
struct ThrustProfileParams {
    double take_tension = 40e3;     ///< shuttle pre-tension, N
    double fire_time = 0.2;         ///< start of the rise after t = 0, s
    double rise_time = 0.2;         ///< s
    double hold_force = 640e3;      ///< N (set by the launch setting)
};

struct ShuttleBrakeParams {
    double force = 1.0e6;           ///< braking force, N
    double velocity = 0.5;          ///< m/s over which it fades to zero at rest
};

struct MotorOperatingPoint {
    double force = 0;        ///< thrust on the shuttle (all blocks), N
    double voltage = 0;      ///< phase voltage commanded (RMS), V
    double emf = 0;          ///< E (RMS), V
    double frequency = 0;    ///< f, Hz
    double current = 0;      ///< phase current (RMS) per block, A
    double power = 0;        ///< electromagnetic power, W
    double copper_loss = 0;  ///< m·I²·R over all blocks, W
    bool voltage_limited = false;
    bool power_limited = false;
};

class LinearMotor final {
public:
    explicit LinearMotor(const LinearMotorParams& p) : p_(p) {}

    /// Eq. 24 for all blocks at shuttle speed v with phase voltage U (RMS) and
    /// load angle θ (rad).
    double thrust(double v, double U, double theta) const;
    /// The load angle of maximum thrust at speed v (sinθ = X/Z).
    double maxThrustAngle(double v) const;
    /// Controller: voltage to deliver F_cmd at speed v, limits applied.
    MotorOperatingPoint control(double v, double F_cmd) const;

    const LinearMotorParams& params() const { return p_; }

private:
    LinearMotorParams p_;
};

/// Programmed thrust at time t (s) since the start of the run.
double programmedThrust(const ThrustProfileParams& p, double t);

/// Brake force on the shuttle at speed v (opposes motion), N.
double shuttleBrakeForce(const ShuttleBrakeParams& p, double v);

}  // namespace catapult
