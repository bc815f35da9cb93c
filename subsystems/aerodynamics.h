#pragma once
#include <vector>
/// Aerodynamic loads and engine thrust on the airframe (Eq. 18).
///
/// Air-relative velocity of the CG in body axes (x fwd, y port, z up):
/// (u, v, w); airspeed V = |(u, v, w)|, angle of attack α = atan2(−w, u).
///   q = ½ρV²
///   lift L = q·S·(C_L(α) + C_Lδe·δe),  drag D = q·S·C_D(α)  (wind axes)
///   pitch moment M = q·S·c·(C_m(α) + C_mq·q̂ + C_mδe·δe),  q̂ = q_B·c/(2V)
/// Eq. 18 writes the same loads in body axes: X = −D·cosα + L·sinα,
/// Z = L·cosα + D·sinα (the paper's Y is our z). Coefficients are tabulated
/// against α and interpolated linearly (held constant outside the table).
/// Thrust: F_T = T₀·(1 − lapse·V), along a line tilted α_T nose-up from
/// body x through the point (x_T, z_T); its pitch moment is
/// M_T = x_T·F_z − z_T·F_x.
/// Pitching moments here are positive nose up (the aerodynamic convention);
/// with body y to port that is a negative moment about body y, which the
/// Simbody adapter applies. SI units, angles in rad.

namespace catapult {

struct AeroTable {
    std::vector<double> alpha;   ///< rad, strictly increasing
    std::vector<double> CL, CD, Cm;
};

struct AeroParams {
    double area = 90.0;          ///< S_ref, m²
    double chord = 5.3;          ///< c, m
    double span = 18.9;          ///< b, m
    double air_density = 1.225;  ///< ρ, kg/m³
    AeroTable table;
    double CLde = 0.5;           ///< per rad
    double Cmde = -0.4;          ///< per rad
    double Cmq = -2.0;           ///< per rad (q̂ = q·c/2V)
    double elevator = 0.0;       ///< preset elevator δe, rad (negative: trailing edge up, nose up)
    /// Body x of the point the coefficients' moments are about, from the CG,
    /// m (the reference point when the CG is shifted: aircraft@cg_x); the
    /// loads act there, their moment about the CG includes the lever.
    double ref_x = 0.0;
};

struct EngineParams {
    double static_thrust = 71.2e3;   ///< T₀, N
    double lapse = 1.0e-3;           ///< fractional loss per m/s of airspeed, s/m
    double thrust_angle = 0.0;       ///< α_T, rad, nose-up tilt of the thrust line
    double x = -5.0;                 ///< thrust point, body x, m
    double z = 0.0;                  ///< thrust point, body z, m
};

/// Loads in body axes about the CG.
struct AeroLoads {
    double X = 0, Y = 0, Z = 0;   ///< force, N
    double L = 0, M = 0, N = 0;   ///< roll, pitch (nose up +), yaw moments, N·m
    double airspeed = 0, alpha = 0, dynamic_pressure = 0;
    double lift = 0, drag = 0;
};

class Aerodynamics final {
public:
    explicit Aerodynamics(const AeroParams& p) : p_(p) {}

    double CL(double alpha) const;
    double CD(double alpha) const;
    double Cm(double alpha) const;

    /// Loads for air-relative CG velocity (u, v, w) and body pitch rate q (rad/s).
    AeroLoads loads(double u, double v, double w, double q) const;

    const AeroParams& params() const { return p_; }

private:
    AeroParams p_;
};

/// Engine thrust force (body x, z) and pitch moment about the CG (nose up +)
/// at airspeed V.
struct ThrustLoads { double Fx = 0, Fz = 0, M = 0, thrust = 0; };
ThrustLoads engineThrust(const EngineParams& p, double airspeed);

/// Linear interpolation in (x, y), clamped to the end values.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace catapult
