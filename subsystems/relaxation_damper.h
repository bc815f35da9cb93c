#pragma once
/// Mass-proportional damping f = −2ω·M·u on every mobility, used only to
/// settle the aircraft into static equilibrium before t = 0 (dynamic
/// relaxation); switched off for the launch itself.
#include <Simbody.h>

namespace catapult {

class RelaxationDamper final : public SimTK::Force::Custom::Implementation {
public:
    RelaxationDamper(const SimTK::GeneralForceSubsystem& forces,
                     const SimTK::SimbodyMatterSubsystem& matter, double omega)
        : forces_(forces), matter_(matter), omega_(omega) {}

    bool enabled(const SimTK::State& s) const {
        return SimTK::Value<bool>::downcast(
                   s.getDiscreteVariable(forces_.getMySubsystemIndex(), ix_)).get();
    }
    void setEnabled(SimTK::State& s, bool on) const {
        SimTK::Value<bool>::updDowncast(
            s.updDiscreteVariable(forces_.getMySubsystemIndex(), ix_)).upd() = on;
    }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        if (!enabled(s)) return;
        SimTK::Vector Mu;
        matter_.multiplyByM(s, s.getU(), Mu);
        mobilityForces -= 2.0 * omega_ * Mu;
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override {
        ix_ = s.allocateDiscreteVariable(forces_.getMySubsystemIndex(), SimTK::Stage::Dynamics,
                                         new SimTK::Value<bool>(false));
    }

private:
    const SimTK::GeneralForceSubsystem& forces_;
    const SimTK::SimbodyMatterSubsystem& matter_;
    double omega_;
    mutable SimTK::DiscreteVariableIndex ix_;
};

}  // namespace catapult
