#include "model/describe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "model/schema.h"
#include "model/units.h"

namespace catapult {
namespace {

// `si` in the display unit of `element`'s attribute, e.g. "0.0003 m^2".
std::string v(std::string_view element, std::string_view attribute, double si) {
    const schema::Attribute* a = schema::find(element)->attribute(attribute);
    return a->kind == schema::Kind::Integer ? units::formatNumber(si) : units::format(si, a->unit);
}

// "name value unit" for a row of the description.
std::string kv(std::string_view element, std::string_view attribute, double si) {
    return std::string(attribute) + " " + v(element, attribute, si);
}

void line(std::string& out, std::string_view head, const std::string& text) {
    out += fmt::format("  {:<17} {}\n", head, text);
}

}  // namespace

std::string describeModel(const ModelSpec& m) {
    std::string out = "model " + m.source + "\n";
    const AircraftSpec& a = m.aircraft;
    const AeroTable& t = a.aero.table;
    line(out, "aircraft",
         fmt::format("{}, {}; wing {}, {}, {}", kv("aircraft", "mass", a.mass), kv("aircraft", "Iyy", a.Iyy),
                     kv("aero", "area", a.aero.area), kv("aero", "chord", a.aero.chord),
                     kv("aero", "elevator", a.aero.elevator)));
    if (!t.alpha.empty()) {
        line(out, "",
             fmt::format("aero table: {} rows, alpha {} to {}, CL max {}", t.alpha.size(),
                         v("point", "alpha", t.alpha.front()), v("point", "alpha", t.alpha.back()),
                         units::formatNumber(*std::max_element(t.CL.begin(), t.CL.end()))));
    }
    line(out, "engine", fmt::format("{}, {}", kv("engine", "thrust", a.engine.static_thrust),
                                    kv("engine", "lapse", a.engine.lapse)));

    // Static weight split between the nose gear and the mains from the moment
    // balance about the CG (wheelbase along body x).
    double x_main = 0;
    int mains = 0;
    for (const GearSpec& g : m.gears)
        if (g.name != "nose") x_main += g.x, ++mains;
    const GearSpec* nose = nullptr;
    for (const GearSpec& g : m.gears)
        if (g.name == "nose") nose = &g;
    if (nose && mains > 0) {
        x_main /= mains;
        const double share = -x_main / (nose->x - x_main);
        line(out, "weight split",
             fmt::format("nose gear {:.1f} % ({}), main gears {:.1f} %", 100 * share,
                         units::format(share * a.mass * m.deck.gravity, "kN", 4), 100 * (1 - share)));
    }
    for (const GearSpec& g : m.gears) {
        const OleoStrutParams& o = g.oleo;
        const AnalyticTyreParams& y = g.tyre;
        line(out, "gear " + g.name,
             fmt::format("{}, {}, {}, {}; {} wheel{}{}; {}", kv("gear", "x", g.x), kv("gear", "y", g.y),
                         kv("gear", "z", g.z), kv("gear", "length", g.length), g.wheels, g.wheels > 1 ? "s" : "",
                         g.wheels > 1 ? " " + v("gear", "wheel_spacing", g.wheel_spacing) + " apart" : "",
                         kv("gear", "unsprung_mass", g.unsprung_mass)));
        const std::string stage =
            o.V0_high > 0 ? fmt::format(", second stage {} {}", kv("oleo", "p0_high", o.p0_high), kv("oleo", "V0_high", o.V0_high))
                          : std::string(", single stage");
        line(out, "  oleo",
             fmt::format("{}, {}, {}, {}{}, {}", kv("oleo", "stroke", o.stroke), kv("oleo", "piston_area", o.piston_area),
                         kv("oleo", "p0", o.p0), kv("oleo", "V0", o.V0), stage, kv("oleo", "gamma", o.gamma)));
        line(out, "",
             fmt::format("{} (Cd {}), {}", kv("oleo", "orifice_area", o.orifice_area),
                         units::formatNumber(o.Cd_compression), kv("oleo", "return_area_extension", o.return_area_extension)));
        line(out, "  tyre",
             fmt::format("{}, {}, {}, {}, {}", kv("tyre", "outer_radius", y.outer_radius), kv("tyre", "rim_radius", y.rim_radius),
                         kv("tyre", "pressure", y.pressure), kv("tyre", "stiffness", y.stiffness), kv("tyre", "mass", y.mass)));
    }
    const LaunchBarSpec& b = m.launch_bar;
    line(out, "launch bar", fmt::format("{}, {}, {}", kv("launch_bar", "angle", b.angle),
                                        kv("launch_bar", "length", b.length), kv("launch_bar", "mass", b.mass)));
    const HoldbackSpec& h = m.holdback;
    const ReleaseElementParams& r = h.element;
    line(out, "holdback", fmt::format("{}, {}", kv("holdback", "length", h.length),
                                      kv("holdback", "bar_stiffness", r.bar_stiffness)));
    line(out, "release",
         fmt::format("neck_diameter {} (area {}), {}, {}, {}, {}, {}",
                     v("release_element", "neck_diameter", std::sqrt(4 * r.neck_area / 3.14159265358979323846)),
                     units::format(r.neck_area, "mm^2", 4), kv("release_element", "neck_length", r.neck_length),
                     kv("release_element", "E", r.E), kv("release_element", "yield", r.yield),
                     kv("release_element", "ultimate", r.ultimate),
                     kv("release_element", "fracture_strain", r.fracture_strain)));
    const double holding = a.engine.static_thrust + m.catapult.profile.take_tension;
    const std::string hold = fmt::format("holding load about {} (engine thrust + take-tension)", units::format(holding, "kN", 4));
    if (r.pull_elongation.empty()) {
        // On monotonic loading the bilinear law breaks at σ(ε_m)·A_n: with
        // linear hardening σ = (σ_y + H·ε_m)/(1 + H/E), capped at σ_u.
        line(out, "",
             fmt::format("fracture load about {} (stress at the fracture strain, capped at ultimate, times the neck "
                         "area); {}",
                         units::format(ReleaseElement(r).fractureForce(), "kN", 4), hold));
    } else {
        const std::string rows = fmt::format("{} pull rows to {}, {} fracture row{} at fracture_strain {} to {}",
                                             r.pull_elongation.size(), units::format(r.pull_elongation.back(), "mm", 4),
                                             r.fracture_strain_row.size(), r.fracture_strain_row.size() > 1 ? "s" : "",
                                             units::formatNumber(r.fracture_strain_row.front()),
                                             units::formatNumber(r.fracture_strain_row.back()));
        line(out, "", "calibrated from the FE pin: " + rows +
                          (h.pin_calibration.empty() ? std::string(", no pin_calibration") : ", pin " + h.pin_calibration));
        try {
            const ReleaseElement e(r);
            line(out, "",
                 fmt::format("peak load {}, fracture load {} at the pin's elongation {} (holdback {}); {}",
                             units::format(e.peakForce(), "kN", 4), units::format(e.fractureForce(), "kN", 4),
                             units::format(e.fracturePinElongation(), "mm", 4),
                             units::format(e.fractureElongation(), "mm", 4), hold));
        } catch (const std::invalid_argument& x) {
            line(out, "", std::string(x.what()) + " (a run calibrates from the FE pin in process); " + hold);
        }
    }
    const CatapultSpec& c = m.catapult;
    line(out, "catapult",
         fmt::format("{} of {}, {}, {}", kv("catapult", "power_stroke", c.power_stroke),
                     kv("catapult", "track_length", c.track_length), kv("catapult", "end_speed", c.end_speed),
                     kv("catapult", "shuttle_mass", c.shuttle_mass)));
    line(out, "",
         fmt::format("motor {} blocks x {} phases, {}, {}, {}", c.motor.blocks, c.motor.phases,
                     kv("motor", "pole_pitch", c.motor.pole_pitch), kv("motor", "voltage_limit", c.motor.voltage_limit),
                     kv("motor", "power_limit", c.motor.power_limit)));
    line(out, "",
         fmt::format("profile {}, {}, {}, hold_force {}", kv("profile", "take_tension", c.profile.take_tension),
                     kv("profile", "fire_time", c.profile.fire_time), kv("profile", "rise_time", c.profile.rise_time),
                     c.profile.hold_force > 0 ? v("profile", "hold_force", c.profile.hold_force)
                                              : std::string("derived from end_speed")));
    line(out, "deck", fmt::format("{}, {}", kv("deck", "wind_over_deck", m.deck.wind_over_deck), kv("deck", "bow_x", m.deck.bow_x)));
    const SimulationSpec& s = m.simulation;
    line(out, "simulation",
         fmt::format("{}, {}, {}, {}, fidelity {}", kv("simulation", "t_end", s.t_end),
                     kv("simulation", "output_interval", s.output_interval), kv("simulation", "accuracy", s.accuracy),
                     kv("simulation", "max_step", s.max_step), s.fidelity == Fidelity::Full ? "full" : "reduced"));
    return out;
}

std::string describeSchema() {
    std::string out;
    for (const schema::Element* e : schema::elements()) {
        out += fmt::format("<{}>{}: {}\n  {:<24} {:<20} {:<28} {}\n", e->name, e->keyed ? " (one per name)" : e->repeated ? " (repeated)" : "",
                           e->meaning, "attribute", "default", "allowed", "meaning");
        for (const schema::Attribute& a : e->attributes) {
            out += fmt::format("  {:<24} {:<20} {:<28} {}\n", a.name, a.defaultText(), a.allowed(), a.meaning);
        }
        if (!e->children.empty()) {
            std::string kids;
            for (const std::string& c : e->children) kids += " <" + c + ">";
            out += "  children:" + kids + "\n";
        }
    }
    return out;
}

}  // namespace catapult
