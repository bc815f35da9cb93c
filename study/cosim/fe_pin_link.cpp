#include "study/cosim/fe_pin_link.h"

#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "study/run_error.h"
#include "study/wall_clock.h"

namespace catapult::cosim {

using SimTK::State;
using SimTK::Vec3;

FePinLink::FePinLink(const fe::FePinParams& p, const LaunchModel& m, State& s, EventSink& events)
    : m_(m), pin_(p) {
    const auto p0 = WallClock::now();
    m.system.realize(s, SimTK::Stage::Velocity);
    const HoldbackReport h0 = m.holdback->report(s);
    d0_model_ = h0.elongation;
    try {
        d0_ = pin_.preload(h0.element.force);
    } catch (const std::runtime_error& e) {
        throw RunError(fmt::format("{} at the hook-up (t = 0)", e.what()));
    }
    pin_.setTime(0.0);
    m.holdback->setHeldLoad(s, {true, pin_.status().force, pin_.status().max_equivalent_strain});
    events.note(0.0, fmt::format("release element (FE pin): {} elements, step {:.3g} us (unscaled {:.3g} us), "
                                 "mass {:.3f} kg with {:.1f} kg added by mass scaling, preloaded to {:.1f} kN",
                                 pin_.block().elementCount(), 1e6 * pin_.step(), 1e6 * pin_.unscaledStep(),
                                 pin_.physicalMass(), pin_.addedMassTensioning(), h0.element.force / 1e3));
    setup_wall_ = secondsSince(p0);
}

// While it holds, the pin's mode under the bar is stiff: one coupling step.
int FePinLink::macroStepLimit() const { return holds() ? 1 : kUnlimited; }

void FePinLink::prepare(const State& s, double H, EventSink&) {
    live_ = holds();
    H_ = H;
    if (!live_) return;
    // The fitting aims at its elongation now extrapolated by H.
    const HoldbackReport h = m_.holdback->report(s);
    target_ = h.elongation - d0_model_ + d0_ + H * h.elongation_rate;
}

void FePinLink::run(std::size_t) {
    const auto p0 = WallClock::now();
    force_ = pin_.advance(H_, target_);
    wall_ += secondsSince(p0);
}

void FePinLink::hold(State& s, double, EventSink& events) {
    const fe::FePinStatus& ps = pin_.status();
    if (!live_) {
        m_.holdback->setHeldLoad(s, {true, 0.0, ps.max_equivalent_strain});
        return;
    }
    m_.holdback->setHeldLoad(s, {true, force_, ps.max_equivalent_strain});
    if (ps.first_failure_time >= 0 && !release_noted_) {
        release_noted_ = true;
        fracture_force_ = force_;
        events.released(ps.first_failure_time);
        events.note(ps.first_failure_time,
                    fmt::format("release element (FE pin): first element failed (regularised equivalent "
                                "strain {:.3f} >= fracture strain), holding {:.1f} kN",
                                ps.max_equivalent_strain, force_ / 1e3));
    }
    if (pin_.separated() && !separation_noted_) {
        separation_noted_ = true;
        events.note(ps.separation_time, fmt::format("release element (FE pin): broken through ({} elements failed); "
                                                    "the bar lets go over the next {} steps",
                                                    ps.failed_elements, pin_.params().removal_steps));
    }
}

// The pin laid along the holdback line from the deck anchor (its own x),
// with each element's state.
void FePinLink::vtkParts(const State& s, std::vector<fe::VtkPart>& parts) {
    const int ne = pin_.block().elementCount();
    if (grid_.hexahedra.empty()) {
        grid_.hexahedra = pin_.mesh().hexahedra;
        grid_.cell_scalars = {{"plastic_strain", std::vector<double>(ne)},
                              {"equivalent_strain", std::vector<double>(ne)},
                              {"survival", std::vector<double>(ne)}};
    }
    const HoldbackReport h = m_.holdback->report(s);
    const Vec3 anchor = m_.holdback->geometry(s).anchor_G;
    const Vec3 axis = (h.fitting_G - anchor).normalize();
    const Eigen::Vector3d ex(axis[0], axis[1], axis[2]);
    Eigen::Vector3d ey = Eigen::Vector3d::UnitY() - ex.y() * ex;
    ey.normalize();
    const Eigen::Vector3d ez = ex.cross(ey), o(anchor[0], anchor[1], anchor[2]);
    grid_.points.clear();
    for (const Eigen::Vector3d& p : pin_.positions()) grid_.points.push_back(o + p.x() * ex + p.y() * ey + p.z() * ez);
    for (int e = 0; e < ne; ++e) {
        grid_.cell_scalars[0].values[e] = pin_.block().plasticStrain(e);
        grid_.cell_scalars[1].values[e] = pin_.drivingStrain(e);
        grid_.cell_scalars[2].values[e] = pin_.survival(e);
    }
    parts.push_back({"release_element", &grid_});
}

}  // namespace catapult::cosim
