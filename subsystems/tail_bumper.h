#pragma once
/// Tail bumper: the lowest point of the aft fuselage against the deck, a
/// stiff penalty contact that is idle unless the aircraft over-rotates on
/// its main gear (a tail strike).
///
///   gap g = z_point − z_deck(x) (clearance, m); penetration p = −g;
///   normal:   N = max(0, k·p + c·ṗ) while p > 0, else 0 (never pulls);
///   friction: F_t = −μ·N·v/√(v² + v₀²) against the sliding speed v along the deck;
///   stored:   ½·k·p²;  dissipated power: (N − k·p)·ṗ − F_t·v ≥ 0.
/// SI units.

namespace catapult {

struct TailBumperParams {
    bool present = false;          ///< false: no bumper in the model
    double x = -5.5, y = 0.0, z = -0.6;  ///< contact point, body axes from the CG, m
    double stiffness = 5.0e6;      ///< k, N/m
    double damping = 5.0e4;        ///< c, N·s/m
    double friction = 0.4;         ///< μ, bumper shoe on the deck
    double friction_velocity = 0.1;///< v₀, m/s over which friction develops
};

struct TailBumperContact {
    double penetration = 0;        ///< p, m (≥ 0)
    double normal = 0;             ///< N, N
    double friction = 0;           ///< F_t along the deck, N
    double stored_energy = 0;      ///< ½·k·p², J
    double dissipation_rate = 0;   ///< W
};

class TailBumper final {
public:
    explicit TailBumper(const TailBumperParams& p) : p_(p) {}
    /// Contact for clearance g (m), its rate ġ (m/s) and sliding speed v (m/s).
    TailBumperContact contact(double gap, double gap_rate, double slide_speed) const;
    const TailBumperParams& params() const { return p_; }

private:
    TailBumperParams p_;
};

}  // namespace catapult
