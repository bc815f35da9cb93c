#pragma once
/// A block of continuous state variables (Simbody z) owned by one force
/// element: slip states and running work/dissipation integrals. Simbody's
/// Force::Custom has no state of its own, so each adapter allocates its z
/// block in realizeTopology() and writes the derivatives during calcForce().
#include <Simbody.h>

namespace catapult {

class ZBlock {
public:
    void allocate(SimTK::State& s, SimTK::SubsystemIndex sub, int n) const {
        sub_ = sub;
        first_ = s.allocateZ(sub, SimTK::Vector(n, 0.0));
        n_ = n;
    }
    double value(const SimTK::State& s, int i) const { return s.getZ(sub_)[first_ + i]; }
    double& deriv(const SimTK::State& s, int i) const { return s.updZDot(sub_)[first_ + i]; }
    int size() const { return n_; }

private:
    // Allocated during realizeTopology(), a const call in Simbody's interface.
    mutable SimTK::SubsystemIndex sub_;
    mutable SimTK::ZIndex first_;
    mutable int n_ = 0;
};

}  // namespace catapult
