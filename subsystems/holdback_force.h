#pragma once
/// Simbody adapter for the holdback with its lumped release element
/// (ReleaseElement): a tension link from a fitting on the nose gear piston to
/// an anchor on the deck. The element's history (plastic strain, failure
/// time) is an auto-update discrete variable committed at every accepted
/// step; the failure time is set by the release witness (launch driver).
/// With the FE pin (full fidelity) the force is the pin's, held over each
/// coupling step (setHeldLoad), and the lumped element is not evaluated.
/// z block: [W_in], the work done on the element by the aircraft, J.
#include <Simbody.h>

#include "subsystems/release_element.h"
#include "subsystems/z_block.h"

namespace catapult {

struct HoldbackGeometry {
    SimTK::Vec3 anchor_G{0};   ///< deck anchor, ground frame, m
    double rest_length = 1.0;  ///< fitting–anchor distance at hook-up, m
    bool attached = true;      ///< false: no holdback (before hook-up)
};

/// Full fidelity: the FE pin's force held through the next coupling step
/// instead of the lumped element's, and what the pin saw.
struct HeldHoldbackLoad {
    bool active = false;   ///< false: the lumped element carries the holdback
    double force = 0;      ///< bar force, tension positive, N
    double strain = 0;     ///< the pin's largest (regularised) equivalent strain
};

struct HoldbackReport {
    ReleaseElementState element;
    double elongation = 0, elongation_rate = 0;
    SimTK::Vec3 force_on_fitting_G{0};  ///< N
    double work_in = 0;                 ///< ∫ F·ḋ dt, J
    SimTK::Vec3 fitting_G{0};
};

class HoldbackForce final : public SimTK::Force::Custom::Implementation {
public:
    HoldbackForce(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& piston,
                  const SimTK::Vec3& fitting_P, const ReleaseElementParams& element);

    HoldbackReport report(const SimTK::State& s) const;
    const ReleaseElement& element() const { return element_; }

    const HoldbackGeometry& geometry(const SimTK::State& s) const;
    void setGeometry(SimTK::State& s, const HoldbackGeometry& g) const;
    const ReleaseElementHistory& history(const SimTK::State& s) const;
    void setHistory(SimTK::State& s, const ReleaseElementHistory& h) const;
    const HeldHoldbackLoad& heldLoad(const SimTK::State& s) const;
    void setHeldLoad(SimTK::State& s, const HeldHoldbackLoad& load) const;
    /// Event handler use: mark the element failed at time t.
    void markFailed(SimTK::State& s, double t) const;
    SimTK::Vec3 fittingLocation(const SimTK::State& s) const {
        return piston_.findStationLocationInGround(s, fitting_P_);
    }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody piston_;
    SimTK::Vec3 fitting_P_;
    ReleaseElement element_;
    ZBlock z_;
    mutable SimTK::DiscreteVariableIndex geometry_ix_, history_ix_, held_ix_;
};

}  // namespace catapult
