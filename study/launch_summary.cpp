#include "study/launch_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catapult {

namespace {

void addEvents(Summary& S, const EventLog& log) {
    S["release_time_s"] = log.release;
    S["stroke_end_time_s"] = log.stroke_end;
    S["separation_time_s"] = log.separation;
    S["liftoff_time_s"] = log.liftoff;
    S["nlg_liftoff_time_s"] = log.gear_liftoff[0];
    S["end_speed_mps"] = log.separation ? std::optional<double>(log.end_speed) : std::nullopt;
    S["stroke_length_m"] = log.separation ? std::optional<double>(log.stroke_length) : std::nullopt;
    S["tail_strike_time_s"] = log.tail_strike;
}

void addPeaks(Summary& S, const Peaks& peaks, bool tail_bumper) {
    S["max_nlg_force_N"] = peaks.nlg_force;
    S["max_mlg_force_N"] = peaks.mlg_force;
    S["max_nlg_force_10ms_N"] = peaks.nlg_force_10ms.peak;
    S["max_mlg_force_10ms_N"] = peaks.mlg_force_10ms.peak;
    S["max_nlg_stroke_m"] = peaks.nlg_stroke;
    S["max_mlg_stroke_m"] = peaks.mlg_stroke;
    S["release_load_N"] = peaks.holdback_force;
    S["min_tail_clearance_m"] = tail_bumper ? std::optional<double>(peaks.tail_clearance) : std::nullopt;
    S["max_tail_bumper_force_N"] = tail_bumper ? std::optional<double>(peaks.tail_force) : std::nullopt;
    S["max_nlg_tyre_deflection_ratio"] = peaks.nlg_deflection_ratio;
    S["max_mlg_tyre_deflection_ratio"] = peaks.mlg_deflection_ratio;
    S["motor_power_limited_time_s"] = peaks.power_limited_time;
    S["motor_voltage_limited_time_s"] = peaks.voltage_limited_time;
}

// The sink off the bow: how far the CG falls below its height at lift-off
// (the last tyre leaving the deck, at or past the bow) within the
// kSinkOffBowWindow after it, when that lowest point is, and the airspeed at
// lift-off. Heights and airspeed at lift-off are interpolated between rows.
// Null without a lift-off, or when the run ends before the window does
// (the lowest point might come later).
void addSink(Summary& S, const TimeSeries& ser, const EventLog& log) {
    S["sink_off_bow_m"] = std::nullopt;
    S["sink_off_bow_time_s"] = std::nullopt;
    S["bow_airspeed_mps"] = std::nullopt;
    if (!log.liftoff) return;
    const double t0 = *log.liftoff;
    const auto t = ser.column("t_s");
    const auto h = ser.column("h_m");
    const auto v = ser.column("airspeed_mps");
    const auto at = [&](const std::vector<double>& y, double time) {
        const auto hi = std::lower_bound(t.begin(), t.end(), time);
        if (hi == t.begin()) return y.front();
        if (hi == t.end()) return y.back();
        const std::size_t k = static_cast<std::size_t>(hi - t.begin());
        const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
        return y[k - 1] + w * (y[k] - y[k - 1]);
    };
    S["bow_airspeed_mps"] = at(v, t0);
    if (t.back() < t0 + kSinkOffBowWindow - 1e-9) return;
    const double h0 = at(h, t0);
    double lowest = h0, when = t0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] > t0 && t[i] <= t0 + kSinkOffBowWindow + 1e-9 && h[i] < lowest) lowest = h[i], when = t[i];
    S["sink_off_bow_m"] = h0 - lowest;
    S["sink_off_bow_time_s"] = when;
}

// The attitude's keys and the series' first and last rows.
void addSeries(Summary& S, const TimeSeries& ser, const EventLog& log) {
    const auto t = ser.column("t_s");
    const auto p = ser.column("pitch_deg");
    double mn = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] <= 1.0 + 1e-12) mn = std::min(mn, p[i]);
    S["min_pitch_deg_first_1s"] = mn;
    S["pitch_deg_end"] = p.back();
    S["max_pitch_rate_dps_after_stroke_end"] = std::nullopt;
    if (log.stroke_end) {
        const auto q = ser.column("pitch_rate_dps");
        double mx = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= *log.stroke_end) mx = std::max(mx, q[i]);
        if (std::isfinite(mx)) S["max_pitch_rate_dps_after_stroke_end"] = mx;
    }
    addSink(S, ser, log);
    S["hookup_holdback_force_N"] = ser.rows.front()[ser.index("holdback_force_N")];
    S["hookup_nlg_stroke_m"] = ser.rows.front()[ser.index("nlg_stroke_m")];
    S["climb_speed_end_mps"] = ser.rows.back()[ser.index("vz_mps")];
    S["height_end_m"] = ser.rows.back()[ser.index("h_m")];
}

void addEnergy(Summary& S, const EnergyBooks& eb, double balance0) {
    S["work_catapult_J"] = eb.w_motor;
    S["work_thrust_J"] = eb.w_thrust;
    S["work_aero_J"] = eb.w_aero;
    S["dissipated_J"] = eb.dissipated;
    S["energy_residual"] = std::abs(eb.balance() - balance0) / std::max(eb.w_motor, 1.0);
}

void addFe(Summary& S, const cosim::FeTyreSet& tyres, const cosim::FePinLink& link, const EnergyBooks& eb) {
    S["fe_energy_J"] = eb.fe;
    S["fe_step_s"] = tyres.step();
    S["nlg_fe_step_s"] = tyres.step(0);
    S["mlg_fe_step_s"] = tyres.step(1);
    S["nlg_fe_bead_step_s"] = tyres.beadStep(0);
    S["mlg_fe_bead_step_s"] = tyres.beadStep(1);
    S["nlg_fe_stepping_wall_time_s"] = tyres.steppingWallTime(0);
    S["mlg_fe_stepping_wall_time_s"] = tyres.steppingWallTime(1) + tyres.steppingWallTime(2);
    S["nlg_bottomed_time_s"] = tyres.canBottom() ? std::optional<double>(tyres.bottomedTime(0)) : std::nullopt;
    S["mlg_bottomed_time_s"] =
        tyres.canBottom() ? std::optional<double>(std::max(tyres.bottomedTime(1), tyres.bottomedTime(2))) : std::nullopt;
    const fe::FePin& pin = link.pin();
    const fe::FePinEnergies pe = pin.energies();
    S["pin_elements"] = pin.block().elementCount();
    S["pin_step_s"] = pin.step();
    S["pin_unscaled_step_s"] = pin.unscaledStep();
    S["pin_mass_kg"] = pin.physicalMass();
    S["pin_added_mass_kg"] = pin.addedMassTensioning();
    S["pin_added_mass_necking_kg"] = pin.addedMass();
    S["pin_necking_time_s"] = pin.neckingTime() >= 0 ? std::optional<double>(pin.neckingTime()) : std::nullopt;
    S["pin_separation_time_s"] = pin.separated() ? std::optional<double>(pin.status().separation_time) : std::nullopt;
    S["pin_failed_elements"] = pin.status().failed_elements;
    S["pin_energy_residual"] = std::abs(pe.residual()) / std::max(pe.work_in, 1.0);
}

}  // namespace

Summary summarise(const FinishedLaunch& r) {
    Summary S;
    const LaunchModel& m = r.model;
    addEvents(S, r.log);
    addPeaks(S, r.recorder.peaks(), m.tail_bumper != nullptr);
    addSeries(S, r.recorder.series(), r.log);
    addEnergy(S, r.books, r.balance0);
    if (r.tyres && r.pin) addFe(S, *r.tyres, *r.pin, r.books);
    S["release_element_fracture_load_N"] = r.pin ? r.pin->fractureForce() : m.holdback->element().fractureForce();
    S["hold_force_N"] = m.catapult->profile().hold_force;
    S["tow_height_m"] = r.hook.tow_height;
    S["hookup_iterations"] = r.hook.iterations;
    S["simulated_time_s"] = r.simulated_time;
    S["steps"] = r.steps;
    S["realizations"] = r.realizations;
    return S;
}

void addWallTimes(Summary& S, const WallTimes& w, bool full) {
    S["hookup_wall_time_s"] = w.hookup;
    if (full) {
        S["fe_calibration_wall_time_s"] = w.fe_calibration;
        S["fe_setup_wall_time_s"] = w.fe_setup;
        S["fe_wall_time_s"] = w.fe;
        S["pin_setup_wall_time_s"] = w.pin_setup;
        S["pin_wall_time_s"] = w.pin;
    }
    S["wall_time_s"] = w.total;
}

}  // namespace catapult
