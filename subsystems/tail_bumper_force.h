#pragma once
/// Simbody adapter for the tail bumper (TailBumper): a point of the fuselage
/// against the deck surface (bow rounding included). The normal force acts
/// along ∇(z − z_d(x)), so that its power is N·ṗ.
/// z block: [D], the energy the bumper dissipated, J.
#include <Simbody.h>

#include "subsystems/deck_surface.h"
#include "subsystems/tail_bumper.h"
#include "subsystems/z_block.h"

namespace catapult {

struct TailBumperReport {
    double clearance = 0;          ///< gap to the deck, m (negative: pressed in)
    TailBumperContact contact;
    double dissipated = 0;         ///< J
};

class TailBumperForce final : public SimTK::Force::Custom::Implementation {
public:
    TailBumperForce(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& fuselage,
                    const TailBumperParams& p, DeckSurface deck);

    TailBumperReport report(const SimTK::State& s) const;
    /// Clearance only (Position stage; the strike witness).
    double clearance(const SimTK::State& s) const;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody fuselage_;
    SimTK::Vec3 point_B_;
    TailBumper law_;
    DeckSurface deck_;
    ZBlock z_;
};

}  // namespace catapult
