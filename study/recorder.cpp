#include "study/recorder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace catapult {

using namespace SimTK;

namespace {

const double kDeg = 180.0 / SimTK::Pi;

const std::vector<std::string> kColumns = {
    "t_s", "x_m", "h_m", "vx_mps", "vz_mps", "ax_mps2", "pitch_deg", "pitch_rate_dps",
    "nlg_force_N", "mlg_force_N", "nlg_stroke_m", "mlg_stroke_m", "holdback_force_N",
    "launch_bar_force_N", "catapult_force_N", "airspeed_mps", "alpha_deg",
    // beyond the contract
    "az_mps2", "mlg_left_force_N", "mlg_right_force_N", "mlg_left_stroke_m", "mlg_right_stroke_m",
    "nlg_strut_force_N", "nlg_tyre_deflection_m", "mlg_tyre_deflection_m", "launch_bar_angle_deg",
    "holdback_strain", "shuttle_x_m", "shuttle_v_mps", "brake_force_N", "motor_voltage_V",
    "motor_current_A", "lift_N", "drag_N", "thrust_N", "energy_balance_J"};

// The component a mobilized body belongs to, for messages.
std::string componentName(const LaunchModel& m, MobilizedBodyIndex i) {
    if (i == m.fuselage.getMobilizedBodyIndex()) return "fuselage";
    if (i == m.shuttle.getMobilizedBodyIndex()) return "shuttle";
    if (i == m.launch_bar.getMobilizedBodyIndex()) return "launch bar";
    if (i == m.bar_tip.getMobilizedBodyIndex()) return "launch bar tip";
    for (std::size_t g = 0; g < m.pistons.size(); ++g) {
        if (i == m.pistons[g].getMobilizedBodyIndex()) return "gear " + m.spec.gears[g].name + " strut";
        for (const auto& w : m.wheels[g])
            if (i == w.getMobilizedBodyIndex()) return "gear " + m.spec.gears[g].name + " wheel";
    }
    return fmt::format("body {}", int(i));
}

bool allFinite(const Vector& v) {
    const int n = v.size();
    if (v.hasContiguousData()) {  // the state's y is: no per-element look-up
        const double* p = v.getContiguousScalarData();
        return std::all_of(p, p + n, [](double x) { return std::isfinite(x); });
    }
    for (int k = 0; k < n; ++k)
        if (!std::isfinite(v[k])) return false;
    return true;
}

// The first component with a non-finite coordinate, speed or force state, if
// any. The state's y is scanned first: looking at every body's q and u
// through its mobilized body was 2.5 % of the run's time (perf), and the
// bodies are only looked at to name the one that went bad.
std::string nonFinite(const LaunchModel& m, const State& s) {
    if (allFinite(s.getY())) return {};
    for (MobilizedBodyIndex i(1); i < m.matter.getNumBodies(); ++i) {
        const MobilizedBody& b = m.matter.getMobilizedBody(i);
        for (int k = 0; k < b.getNumQ(s); ++k)
            if (!std::isfinite(b.getOneQ(s, k))) return componentName(m, i);
        for (int k = 0; k < b.getNumU(s); ++k)
            if (!std::isfinite(b.getOneU(s, k))) return componentName(m, i);
    }
    for (int k = 0; k < s.getNZ(); ++k)
        if (!std::isfinite(s.getZ()[k])) return fmt::format("force element state {}", k);
    return {};
}

}  // namespace

void WindowPeak::add(double t, double value) {
    if (std::isnan(first_)) first_ = t;
    rows_.emplace_back(t, value);
    sum_ += value;
    // The rows in (t - window, t]; a tolerance of 1e-9 of the window keeps a
    // row exactly a window back out despite round-off in the output times.
    const double eps = 1e-9 * window;
    while (rows_.front().first <= t - window + eps) {
        sum_ -= rows_.front().second;
        rows_.pop_front();
    }
    if (t - first_ >= window - eps) peak = std::max(peak, sum_ / double(rows_.size()));
}

void Peaks::addRow(double t, const Snapshot& r) {
    nlg_force_10ms.add(t, r.gears[0].normal);
    mlg_force_10ms.add(t, r.gears[1].normal + r.gears[2].normal);
    if (t > last_row_time) {
        const double dt = t - last_row_time;
        if (r.catapult.motor.power_limited) power_limited_time += dt;
        if (r.catapult.motor.voltage_limited) voltage_limited_time += dt;
    }
    last_row_time = t;
}

void Peaks::add(const Snapshot& r) {
    tail_clearance = std::min(tail_clearance, r.tail.clearance);
    tail_force = std::max(tail_force, r.tail.contact.normal);
    const GearReport &n = r.gears[0], &l = r.gears[1], &rr = r.gears[2];
    nlg_force = std::max(nlg_force, n.normal);
    mlg_force = std::max(mlg_force, l.normal + rr.normal);
    nlg_stroke = std::max(nlg_stroke, n.stroke);
    mlg_stroke = std::max(mlg_stroke, 0.5 * (l.stroke + rr.stroke));
    holdback_force = std::max(holdback_force, r.holdback.element.force);
    nlg_deflection_ratio = std::max(nlg_deflection_ratio, n.max_deflection / section[0]);
    mlg_deflection_ratio =
        std::max({mlg_deflection_ratio, l.max_deflection / section[1], rr.max_deflection / section[2]});
}

void Peaks::merge(const Peaks& o) {
    tail_clearance = std::min(tail_clearance, o.tail_clearance);
    tail_force = std::max(tail_force, o.tail_force);
    nlg_force = std::max(nlg_force, o.nlg_force);
    mlg_force = std::max(mlg_force, o.mlg_force);
    nlg_stroke = std::max(nlg_stroke, o.nlg_stroke);
    mlg_stroke = std::max(mlg_stroke, o.mlg_stroke);
    holdback_force = std::max(holdback_force, o.holdback_force);
    nlg_deflection_ratio = std::max(nlg_deflection_ratio, o.nlg_deflection_ratio);
    mlg_deflection_ratio = std::max(mlg_deflection_ratio, o.mlg_deflection_ratio);
    nlg_force_10ms = o.nlg_force_10ms;
    mlg_force_10ms = o.mlg_force_10ms;
    power_limited_time = o.power_limited_time;
    voltage_limited_time = o.voltage_limited_time;
    last_row_time = o.last_row_time;
}

Recorder::Recorder(const LaunchModel& m, const EnergyAudit& audit, double x0, double shuttle_start,
                   std::size_t rows)
    : m_(m), audit_(audit), x0_(x0), shuttle_start_(shuttle_start) {
    series_.columns = kColumns;
    if (m.tail_bumper) {
        series_.columns.push_back("tail_clearance_m");
        series_.columns.push_back("tail_bumper_force_N");
    }
    series_.rows.reserve(rows);
    for (const GearForce* g : m.gears) peaks_.section.push_back(g->sectionHeight());
}

void Recorder::checkTyres(const Snapshot& r, double t) const {
    for (std::size_t g = 0; g < r.gears.size(); ++g) {
        if (const auto rim = m_.gears[g]->tyreOnRim(r.gears[g]))
            throw RunError(fmt::format("gear {} tyre {}: pressed down to its rim (deflection {:.4f} m, "
                                       "limit outer_radius - rim_radius = {:.4f} m) at t = {:.4f} s",
                                       m_.spec.gears[g].name, rim->wheel + 1, rim->deflection, rim->limit, t));
    }
}

void Recorder::record(const State& st) {
    m_.system.realize(st, Stage::Acceleration);
    const Transform& X = m_.fuselage.getBodyTransform(st);
    const Vec3 v = m_.fuselage.getBodyOriginVelocity(st);
    const Vec3 a = m_.fuselage.getBodyOriginAcceleration(st);
    const Vec3 w = m_.fuselage.getBodyAngularVelocity(st);
    const Snapshot snap = snapshot(m_, st);
    checkTyres(snap, st.getTime());
    const GearReport &n = snap.gears[0], &l = snap.gears[1], &r = snap.gears[2];
    const HoldbackReport& h = snap.holdback;
    const CatapultReport& c = snap.catapult;
    const AirframeReport& af = snap.airframe;
    peaks_.add(snap);
    peaks_.addRow(st.getTime(), snap);
    const double e_bal = audit_.drift(st, snap);
    // The row is built in its final size: built from the list and then
    // grown by the tail bumper's two columns it was reallocated and copied,
    // 2.5 % of the run's time (perf).
    std::vector<double>& row = series_.rows.emplace_back();
    row.reserve(series_.columns.size());
    row = {
        st.getTime(), X.p()[0] - x0_, X.p()[2], v[0], v[2], a[0], pitchAngle(X.R()) * kDeg,
        -dot(w, Vec3(X.R().y())) * kDeg, n.normal, l.normal + r.normal, n.stroke,
        0.5 * (l.stroke + r.stroke), h.element.force, m_.launchBarForce(st), c.motor.force,
        af.aero.airspeed, af.aero.alpha * kDeg, a[2], l.normal, r.normal, l.stroke, r.stroke,
        n.strut.total(), std::max(0.0, n.max_deflection), std::max(0.0, 0.5 * (l.max_deflection + r.max_deflection)),
        m_.launchBarAngle(st) * kDeg, h.element.strain, c.travel - shuttle_start_, c.speed,
        c.brake, c.motor.voltage, c.motor.current, af.aero.lift, af.aero.drag, af.thrust.thrust, e_bal};
    if (m_.tail_bumper) {
        row.push_back(snap.tail.clearance);
        row.push_back(snap.tail.contact.normal);
    }
}

void Recorder::absorbRows(Recorder& rows) {
    if (!series_.rows.empty()) throw std::logic_error("Recorder::absorbRows: this recorder has rows of its own");
    series_ = std::move(rows.series_);
    peaks_.merge(rows.peaks_);
}

void Recorder::step(const State& st) {
    const Snapshot snap = snapshot(m_, st);
    checkTyres(snap, st.getTime());
    peaks_.add(snap);
}

void Recorder::check(const State& st) const {
    const std::string bad = nonFinite(m_, st);
    if (!bad.empty())
        throw RunError(fmt::format("{}: the state became NaN at t = {:.4f} s (divergence)", bad, st.getTime()));
    m_.system.realize(st, Stage::Velocity);
    const double h = m_.fuselage.getBodyOriginLocation(st)[2];
    if (std::abs(h) > 1e3 || m_.fuselage.getBodyOriginVelocity(st).norm() > 1e3)
        throw RunError(fmt::format("fuselage: diverged (height {:.3g} m) at t = {:.4f} s", h, st.getTime()));
}

}  // namespace catapult
