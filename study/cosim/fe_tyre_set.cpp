#include "study/cosim/fe_tyre_set.h"

#include <cmath>

#include <fmt/format.h>

#include "model/fe_tyres.h"
#include "study/cosim/worker_pool.h"
#include "study/wall_clock.h"

namespace catapult::cosim {

using SimTK::State;
using SimTK::Vec3;

namespace {

// In the air a tyre is carried rigidly by its wheel (FeTyre::freeze) once
// none of its nodes has touched the deck for kAirborneBeforeCarry and its
// tread is kCarryClearance clear of the deck, at an instant when it spins
// with its rim (its torsional swing against the rim, set going when the
// tread lets go of the deck, passes through zero): frozen then, the tyre's
// spin stays its own and its rim's. It is integrated again as soon as it
// comes within kThawClearance (at 5 m/s of descent still 30 coupling steps
// away). After lift-off this saves the integration of tyres whose loads are
// their weight and inertia.
constexpr double kAirborneBeforeCarry = 0.02;  // s
constexpr double kCarryClearance = 0.03;       // m
constexpr double kThawClearance = 0.015;       // m
// The tyres stiffen under load: their stable step is estimated again every
// kRestepInterval of simulated time (warm-started power iteration, about 2 %
// of the work).
constexpr double kRestepInterval = 5e-3;  // s

// What a gear holds for one wheel: the tyre's mean wrench over the step and
// its contact with the deck.
HeldTyreLoad heldLoad(const fe::Wrench& W, const fe::FeTyreStatus& status) {
    HeldTyreLoad held;
    held.force = Vec3(W.force.x(), W.force.y(), W.force.z());
    held.moment = Vec3(W.moment.x(), W.moment.y(), W.moment.z());
    held.deck_load = status.deck_load;
    held.nodes_in_contact = status.nodes_in_contact;
    return held;
}

// Whether two wheel motions are mirror images through the plane y = 0 of G,
// to 1e-9 (m, m/s, rad/s and in the rotation matrix): far above the
// round-off of a symmetric run (its lateral motion stays near 1e-15 m),
// far below anything that loads a tyre.
bool mirrorImages(const fe::RigidMotion& a, const fe::RigidMotion& b) {
    const fe::RigidMotion m = fe::FeTyre::mirrored(a);
    constexpr double tol = 1e-9;
    return (m.p - b.p).norm() < tol && (m.v - b.v).norm() < tol && (m.w - b.w).norm() < tol &&
           (m.R - b.R).norm() < tol;
}

}  // namespace

FeTyreSet::FeTyreSet(const ModelSpec& spec, const LaunchModel& m, State& s,
                     const std::vector<const fe::FeTyre*>& inflated, bool mirror)
    : gear_contact_(spec.gears.size(), 1), contact_(spec.gears.size(), 0), bottomed_time_(spec.gears.size(), 0.0),
      gear_bottomed_(spec.gears.size(), 0) {
    m.system.realize(s, SimTK::Stage::Velocity);
    std::vector<std::string> keys;
    for (std::size_t g = 0; g < spec.gears.size(); ++g) keys.push_back(feTyreKey(feTyreParams(spec, g)));
    std::vector<std::size_t> twin_of;  // per wheel: the first wheel like it
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        for (int i = 0; i < spec.gears[g].wheels; ++i) {
            Wheel w{g, i, *inflated[g], wheelMotion(m, s, g, i), {}, {}};
            w.name = fmt::format("{} tyre {}", spec.gears[g].name, i + 1);
            w.part = fmt::format("{}_{}", spec.gears[g].name, i + 1);
            std::size_t twin = w_.size();
            for (std::size_t k = 0; k < w_.size() && twin == w_.size(); ++k) {
                const Wheel& o = w_[k];
                if (keys[o.gear] == keys[g] && std::abs(o.m0.p.z() - w.m0.p.z()) < 1e-9 &&
                    (o.m0.R - w.m0.R).norm() < 1e-9)
                    twin = twin_of[k];
            }
            twin_of.push_back(twin);
            w_.push_back(std::move(w));
        }
    }
    std::vector<std::size_t> distinct;
    for (std::size_t k = 0; k < w_.size(); ++k)
        if (twin_of[k] == k) distinct.push_back(k);
    WorkerPool(2).run(distinct.size(), [&](std::size_t j) {
        Wheel& w = w_[distinct[j]];
        fe::RigidMotion clear = w.m0;
        clear.p.z() = w.tyre.inflatedRadius() + 5e-3;
        w.tyre.moveRigidly(clear);
        w.tyre.pressTo(w.m0.p.z());
    });
    std::vector<fe::Wrench> at_rest(w_.size());
    for (std::size_t k = 0; k < w_.size(); ++k) {
        Wheel& w = w_[k];
        if (twin_of[k] != k) w.tyre = w_[twin_of[k]].tyre;
        w.tyre.moveRigidly(w.m0);
        w.tyre.updateStableStep();  // loaded, it is stiffer than in the air
        w.tyre.setTime(0.0);
        at_rest[k] = w.tyre.advance(w.tyre.step(), w.m0, w.m0);
        w.held = heldLoad(at_rest[k], w.tyre.status());
    }
    if (mirror) pairMirrorImages(keys, at_rest);
}

// A wheel whose motion is the image of an earlier one's with the same,
// mirror-symmetric tyre becomes that tyre's image.
void FeTyreSet::pairMirrorImages(const std::vector<std::string>& keys, const std::vector<fe::Wrench>& at_rest) {
    for (std::size_t j = 0; j < w_.size(); ++j) {
        for (std::size_t k = 0; k < j; ++k) {
            bool taken = w_[k].image_of >= 0;
            for (const Wheel& o : w_) taken = taken || o.image_of == static_cast<int>(k);
            if (taken || keys[w_[k].gear] != keys[w_[j].gear] || !w_[k].tyre.mirrorSymmetric() ||
                !mirrorImages(w_[k].m0, w_[j].m0))
                continue;
            w_[j].tyre.mirrorFrom(w_[k].tyre);
            w_[j].image_of = static_cast<int>(k);
            w_[j].held = heldLoad(fe::FeTyre::mirrored(at_rest[k]), w_[k].tyre.status());
            break;
        }
    }
}

double FeTyreSet::deckLoadAtRest(std::size_t gear) const {
    double F = 0;
    for (const Wheel& w : w_)
        if (w.gear == gear) F += w.held.deck_load;
    return F;
}

std::vector<std::string> FeTyreSet::pairingNotes() const {
    std::vector<std::string> notes;
    for (const Wheel& w : w_)
        if (w.image_of >= 0)
            notes.push_back(fmt::format("{} is the mirror image of {} while their wheels' motions are images "
                                        "(integrated once)",
                                        w.name, w_[w.image_of].name));
    return notes;
}

void FeTyreSet::attach(const LaunchModel& m, State& s) {
    m_ = &m;
    m.system.realize(s, SimTK::Stage::Velocity);
    for (Wheel& w : w_) {
        w.m0 = wheelMotion(m, s, w.gear, w.wheel);  // the same pose: the state was copied
        m.gears[w.gear]->setHeldLoad(s, w.wheel, w.held);
    }
}

double FeTyreSet::step() const { return w_.empty() ? 0.0 : w_.front().tyre.step(); }

double FeTyreSet::step(std::size_t gear) const {
    for (const Wheel& w : w_)
        if (w.gear == gear) return w.tyre.step();
    return 0.0;
}

double FeTyreSet::beadStep(std::size_t gear) const {
    for (const Wheel& w : w_)
        if (w.gear == gear) return w.tyre.beadStep();
    return 0.0;
}

bool FeTyreSet::canBottom() const {
    for (const Wheel& w : w_)
        if (w.tyre.params().flange_height > 0) return true;
    return false;
}

int FeTyreSet::macroStepLimit() const {
    // With every tyre carried rigidly (in the air) nothing stiff couples the
    // tyres to the aircraft.
    for (const Wheel& w : w_)
        if (w.image_of < 0 && !w.tyre.carried()) return 1;
    return kCarriedCouplingSteps;
}

void FeTyreSet::prepare(const State& s, double H, EventSink& events) {
    H_ = H;
    for (Wheel& w : w_) {
        fe::RigidMotion m1 = wheelMotion(*m_, s, w.gear, w.wheel);
        m1.p += H * m1.v;
        const double angle = m1.w.norm() * H;
        if (angle > 0) m1.R = Eigen::AngleAxisd(angle, m1.w.normalized()).toRotationMatrix() * m1.R;
        w.m1 = m1;
    }
    restep_ = s.getTime() >= next_restep_;
    if (restep_) next_restep_ = s.getTime() + kRestepInterval;
    // A mirror pair whose wheels no longer move as images: the image
    // becomes its own tyre, from its partner's state now.
    for (Wheel& w : w_) {
        if (w.image_of < 0 || mirrorImages(w_[w.image_of].m1, w.m1)) continue;
        w.tyre.mirrorFrom(w_[w.image_of].tyre);
        events.note(s.getTime(), fmt::format("{} integrated on its own: its wheel no longer moves as the mirror "
                                             "image of {}'s",
                                             w.name, w_[w.image_of].name));
        w.image_of = -1;
    }
    active_.clear();
    for (std::size_t k = 0; k < w_.size(); ++k)
        if (w_[k].image_of < 0) active_.push_back(k);
}

bool FeTyreSet::heavy(std::size_t j) const { return !w_[active_[j]].tyre.carried(); }

void FeTyreSet::run(std::size_t j) {
    Wheel& w = w_[active_[j]];
    const auto w0 = WallClock::now();
    if (w.tyre.carried()) {
        w.wrench = w.tyre.carry(H_, w.m1);
    } else {
        if (restep_) w.tyre.updateStableStep();
        w.wrench = w.tyre.advance(H_, w.m0, w.m1);
    }
    w.stepping_wall += secondsSince(w0);
}

double FeTyreSet::steppingWallTime(std::size_t gear) const {
    double t = 0;
    for (const Wheel& w : w_)
        if (w.gear == gear) t += w.stepping_wall;
    return t;
}

void FeTyreSet::hold(State& s, double H, EventSink& events) {
    std::fill(contact_.begin(), contact_.end(), 0);
    for (Wheel& w : w_) {
        if (w.image_of >= 0) w.wrench = fe::FeTyre::mirrored(w_[w.image_of].wrench);
        const fe::FeTyre& source = (w.image_of >= 0 ? w_[w.image_of] : w).tyre;
        const HeldTyreLoad held = heldLoad(w.wrench, source.status());
        contact_[w.gear] += held.nodes_in_contact;
        m_->gears[w.gear]->setHeldLoad(s, w.wheel, held);
        w.m0 = w.m1;
    }
    noteBottoming(s.getTime(), H, events);
    carryOrThaw(s.getTime() + H, events);
    noteLiftoff(s.getTime(), events);
}

// A tyre has bottomed when its inside bears on the rim (the tread squeezed
// between the flange tops and the deck): told as it starts and ends, and
// timed per gear.
void FeTyreSet::noteBottoming(double t, double H, EventSink& events) {
    std::vector<char>& gear_bottomed = gear_bottomed_;  // the step's, reused
    std::fill(gear_bottomed.begin(), gear_bottomed.end(), 0);
    for (Wheel& w : w_) {
        const fe::FeTyreStatus& st = (w.image_of >= 0 ? w_[w.image_of] : w).tyre.status();
        const bool now = st.inner_nodes_on_rim > 0;
        if (now && !w.bottomed)
            events.note(t, fmt::format("{} bottomed on its rim ({:.1f} kN on the deck, {:.1f} kN on the rim)", w.name,
                                       st.deck_load / 1e3, st.rim_load / 1e3));
        if (!now && w.bottomed) events.note(t, fmt::format("{} off its rim again", w.name));
        w.bottomed = now;
        if (now) gear_bottomed[w.gear] = 1;
    }
    for (std::size_t g = 0; g < gear_bottomed.size(); ++g)
        if (gear_bottomed[g]) bottomed_time_[g] += H;
}

// Tyres in the air are carried rigidly; near the deck integrated again.
void FeTyreSet::carryOrThaw(double t_end_step, EventSink& events) {
    for (Wheel& w : w_) {
        if (w.image_of >= 0) continue;  // its partner's state is its own
        auto noteImages = [&](const std::string& what) {
            for (const Wheel& o : w_)
                if (o.image_of == &w - w_.data())
                    events.note(t_end_step, fmt::format("{} {} (the mirror image of {})", o.name, what, w.name));
        };
        if (w.tyre.carried()) {
            if (w.tyre.deckClearance() < kThawClearance) {
                w.tyre.thaw();
                w.off_deck_since = t_end_step;
                events.note(t_end_step, fmt::format("{} integrated again ({:.1f} mm above the deck)", w.name,
                                                    1e3 * w.tyre.deckClearance()));
                noteImages("integrated again");
            }
            continue;
        }
        if (w.tyre.status().nodes_in_contact > 0) {
            w.off_deck_since = -1;
            w.spin_lag = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        if (w.off_deck_since < 0) w.off_deck_since = t_end_step;
        const double clearance = w.tyre.deckClearance();
        const double lag = w.tyre.spinLag();
        const bool in_step = lag * w.spin_lag <= 0;  // through zero since the last exchange
        w.spin_lag = lag;
        if (t_end_step - w.off_deck_since >= kAirborneBeforeCarry && clearance > kCarryClearance && in_step) {
            const double vibration = w.tyre.freeze();
            events.note(t_end_step, fmt::format("{} carried rigidly ({:.0f} mm above the deck; its vibration, "
                                                "{:.2f} J, counted as dissipated)",
                                                w.name, 1e3 * clearance, vibration));
            noteImages("carried rigidly");
        }
    }
}

// Lift-off: a gear whose tyres have left the deck, at the coupling step's
// resolution.
void FeTyreSet::noteLiftoff(double t, EventSink& events) {
    bool all_off = true;
    for (std::size_t g = 0; g < contact_.size(); ++g) {
        if (gear_contact_[g] > 0 && contact_[g] == 0) events.gearLiftedOff(g, t);
        gear_contact_[g] = contact_[g];
        all_off = all_off && contact_[g] == 0;
    }
    if (all_off) events.liftedOff(t);
}

double FeTyreSet::bookedEnergy() const {
    double e = 0;
    for (const Wheel& w : w_) {
        const fe::FeTyreEnergies t = (w.image_of >= 0 ? w_[w.image_of] : w).tyre.energies();
        e += t.total() + t.dissipated;
    }
    return e;
}

void FeTyreSet::vtkParts(const State&, std::vector<fe::VtkPart>& parts) {
    if (grids_.empty()) {
        for (const Wheel& w : w_) {
            fe::VtkGrid g;
            g.hexahedra = w.tyre.mesh().hexahedra;
            g.quads = w.tyre.mesh().inner_quads;  // the fabric
            g.point_vectors.push_back({"velocity", {}});
            grids_.push_back(std::move(g));
        }
    }
    for (std::size_t k = 0; k < w_.size(); ++k) {
        Wheel& w = w_[k];
        if (w.image_of >= 0) w.tyre.mirrorFrom(w_[w.image_of].tyre);
        grids_[k].points = w.tyre.positions();
        grids_[k].point_vectors[0].values = w.tyre.velocities();
        parts.push_back({w.part, &grids_[k]});
    }
}

}  // namespace catapult::cosim
