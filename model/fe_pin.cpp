#include "model/fe_pin.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "subsystems/common/fnv_hash.h"

namespace catapult {

fe::FePinParams fePinParams(const ModelSpec& spec) {
    const ReleaseElementParams& r = spec.holdback.element;
    const FePinSpec& f = spec.holdback.fe_pin;
    fe::FePinParams p;
    p.name = "release element (FE pin)";
    fe::PinGeometry& g = p.geometry;
    g.neck_diameter = std::sqrt(4.0 * r.neck_area / M_PI);
    g.neck_length = r.neck_length;
    g.bar_diameter = f.bar_diameter;
    g.transition_length = f.transition_length;
    g.shank_length = f.shank_length;
    g.core = f.core;
    g.ring = f.ring;
    g.along_neck = f.along_neck;
    g.along_transition = f.along_transition;
    g.along_shank = f.along_shank;
    g.quarter = f.quarter;
    fe::ElastoPlasticParams& m = p.material;
    m.youngs_modulus = r.E;
    m.poisson_ratio = r.nu;
    m.yield = r.yield;
    m.ultimate = r.ultimate;
    m.uniform_strain = r.uniform_strain;
    m.density = r.density;
    m.fracture_strain = r.fracture_strain;
    m.damage_onset = r.damage_onset;
    m.damage_at_fracture = r.damage_at_fracture;
    p.bar_stiffness = r.bar_stiffness;
    p.time_step = f.time_step;
    p.necking_time_step = f.necking_time_step;
    p.hourglass = f.hourglass;
    p.damping = f.damping;
    p.regularisation_length = f.regularisation_length;
    return p;
}

namespace {

// Everything that shapes the pin's response, ε_m written only when asked.
std::string pinKey(const fe::FePinParams& p, bool with_fracture_strain) {
    const fe::PinGeometry& g = p.geometry;
    const fe::ElastoPlasticParams& m = p.material;
    const std::string eps = with_fracture_strain ? fmt::format(" {:.17g}", m.fracture_strain) : std::string(" -");
    return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {} {} {} {} {} | {:.17g} {:.17g} {:.17g} {:.17g} "
                       "{:.17g} {:.17g}",
                       g.neck_diameter, g.neck_length, g.bar_diameter, g.transition_length, g.shank_length, g.core,
                       g.ring, g.along_neck, g.along_transition, g.along_shank, g.quarter ? 1 : 0, m.youngs_modulus,
                       m.poisson_ratio, m.yield, m.ultimate, m.uniform_strain, m.density) +
           eps +
           fmt::format(" {:.17g} {:.17g} | {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {}", m.damage_onset,
                       m.damage_at_fracture, p.bar_stiffness, p.time_step, p.step_safety, p.hourglass, p.damping,
                       p.regularisation_length, p.removal_steps) +
           fmt::format(" {:.17g}", p.necking_time_step);
}

// The pull's samples thinned to rows: greedy insertion of the sample the
// rows miss most (force at the same u), from the two ends, until they miss
// no sample by more than `tolerance` of the peak or hold `max_rows`; so the
// rows crowd where the curve bends (yield, the peak) and stay few on the
// straight parts. Returns the chosen sample indices, increasing.
std::vector<std::size_t> thin(const std::vector<double>& u, const std::vector<double>& F, double peak,
                              double tolerance, std::size_t min_rows, std::size_t max_rows, double* worst) {
    std::vector<std::size_t> rows = {0, u.size() - 1};
    auto miss = [&](std::size_t a, std::size_t b, std::size_t* at) {
        double w = 0;
        for (std::size_t j = a + 1; j < b; ++j) {
            const double line = F[a] + (F[b] - F[a]) * (u[j] - u[a]) / (u[b] - u[a]);
            const double e = std::abs(F[j] - line);
            if (e > w) w = e, *at = j;
        }
        return w;
    };
    for (;;) {
        double w = 0;
        std::size_t at = 0;
        for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
            std::size_t j = 0;
            const double e = miss(rows[r], rows[r + 1], &j);
            if (e > w) w = e, at = j;
        }
        *worst = w;
        if (rows.size() >= max_rows || (w <= tolerance * peak && rows.size() >= min_rows) || at == 0) break;
        rows.insert(std::upper_bound(rows.begin(), rows.end(), at), at);
    }
    return rows;
}

}  // namespace

std::string fePinKey(const fe::FePinParams& p) { return pinKey(p, true); }

std::string fePinCalibrationKey(const fe::FePinParams& p) { return pinKey(p, false); }

std::string pinCalibrationHash(const fe::FePinParams& p) { return fnv1a64Hex(fePinCalibrationKey(p)); }

PinPullCurve pullCurve(const fe::FePinParams& p, double rate) {
    if (!(rate > 0)) throw std::invalid_argument(fmt::format("pullCurve: rate {} m/s is not > 0", rate));
    fe::FePin pin(p);
    const double H = 1e-4, d_max = 0.25;
    // Samples of (u, F), u kept strictly increasing (the grip's small
    // vibration can step it back by a hair; such a sample is dropped).
    std::vector<double> u = {0.0}, F = {0.0};
    // The fitting sets off smoothly: its speed rises as rate·(1 − cos(πt/T))/2
    // over T = 5 ms (several periods of the scaled pin's first axial mode,
    // about 1 ms), d = rate·(t − (T/π)·sin(πt/T))/2, then d += rate·H; a
    // sudden start would set the grip ringing (±4 % of the elastic force).
    const double T = 5e-3;
    double d = 0, peak = 0;
    std::vector<PinPullCurve::Step> trace;
    for (;;) {
        const double t = double(trace.size() + 1) * H;
        d = t < T ? 0.5 * rate * (t - T / M_PI * std::sin(M_PI * t / T)) : d + rate * H;
        pin.advance(H, d);
        const fe::FePinStatus& s = pin.status();
        trace.push_back({d, s.grip_displacement, s.resistance, s.force});
        if (s.failed_elements > 0) {
            // The failing elements' resistance starts to go within this
            // step: the pin's intact pull at the failure elongation u_f is
            // the last samples' line carried to it (≈ 2 µm on).
            const double uf = std::max(s.grip_displacement, u.back());
            const std::size_t j = u.size() - 1;
            const double slope = j >= 1 ? (F[j] - F[j - 1]) / (u[j] - u[j - 1]) : 0.0;
            if (uf > u.back()) {
                u.push_back(uf);
                F.push_back(std::max(F[j] + slope * (uf - u[j]), 0.0));
            }
            break;
        }
        const double force = std::max(s.resistance, 0.0);
        peak = std::max(peak, force);
        if (s.grip_displacement > u.back()) {
            u.push_back(s.grip_displacement);
            F.push_back(force);
        }
        if (d > d_max)
            throw std::runtime_error(fmt::format("{}: no element failed in a pull to {} m", p.name, d_max));
    }
    PinPullCurve c;
    c.trace = std::move(trace);
    c.peak_force = peak;
    c.fracture_elongation = u.back();
    c.fracture_force = F.back();
    // The grip rings a little at the scaled pin's first axial mode (about
    // 1 ms, set off mostly by the yield knee; a few tenths of a kN): the rows
    // follow the curve's moving average over 2 ms (centred, narrowing to the
    // exact ends, the origin and the failure), thinned to the samples it
    // needs (thin), and row_error says how close they stay to every step.
    const std::size_t n = u.size();
    const std::size_t half = 10;
    std::vector<double> us(n), Fs(n);
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t w = std::min({half, j, n - 1 - j});
        double su = 0, sf = 0;
        for (std::size_t i = j - w; i <= j + w; ++i) su += u[i], sf += F[i];
        us[j] = su / double(2 * w + 1);
        Fs[j] = sf / double(2 * w + 1);
    }
    std::vector<double> uk = {us[0]}, Fk = {Fs[0]};
    for (std::size_t j = 1; j < n; ++j) {
        if (us[j] > uk.back()) {
            uk.push_back(us[j]);
            Fk.push_back(Fs[j]);
        }
    }
    double worst = 0;
    const std::vector<std::size_t> rows = thin(uk, Fk, peak, 1e-3, 30, 60, &worst);
    for (std::size_t j : rows) {
        c.elongation.push_back(uk[j]);
        c.force.push_back(Fk[j]);
    }
    // A falling part steeper than the bar would make the lumped element snap
    // through (release_element.h): the rows of a slow pull never do (the
    // default pin falls at about −20 kN/mm after its peak, the bar is 100 kN/mm).
    for (std::size_t i = 1; i < c.elongation.size(); ++i) {
        const double slope = (c.force[i] - c.force[i - 1]) / (c.elongation[i] - c.elongation[i - 1]);
        if (!(slope > -p.bar_stiffness))
            throw std::runtime_error(fmt::format(
                "{}: the pulled pin's force falls at {:.4g} N/m between u = {:.4g} and {:.4g} m, steeper than the "
                "holdback bar's -{:.4g} N/m: no lumped element can follow it",
                p.name, slope, c.elongation[i - 1], c.elongation[i], p.bar_stiffness));
    }
    // How far the rows are from every sample of the pull (the ringing included).
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = std::min<std::size_t>(
            std::max<std::size_t>(std::upper_bound(c.elongation.begin(), c.elongation.end(), u[j]) - c.elongation.begin(), 1),
            c.elongation.size() - 1);
        const double line = c.force[i - 1] + (c.force[i] - c.force[i - 1]) * (u[j] - c.elongation[i - 1]) /
                                                  (c.elongation[i] - c.elongation[i - 1]);
        c.row_error = std::max(c.row_error, std::abs(F[j] - line));
    }
    return c;
}

const PinPullCurve& cachedPullCurve(const fe::FePinParams& p, double rate) {
    struct Slot {
        std::once_flag pulled;
        std::optional<PinPullCurve> curve;
    };
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<Slot>> cache;
    Slot* slot = nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto& s = cache[fmt::format("{} @ {:.17g}", fePinKey(p), rate)];
        if (!s) s = std::make_unique<Slot>();
        slot = s.get();
    }
    std::call_once(slot->pulled, [&] { slot->curve.emplace(pullCurve(p, rate)); });
    return *slot->curve;
}

ReleaseElementParams withPinRows(ReleaseElementParams element, std::vector<PinPull> pulls) {
    if (pulls.empty()) throw std::invalid_argument("withPinRows: no pull of the FE pin");
    std::sort(pulls.begin(), pulls.end(),
              [](const PinPull& a, const PinPull& b) { return a.fracture_strain < b.fracture_strain; });
    std::size_t own = 0;
    for (std::size_t i = 0; i < pulls.size(); ++i)
        if (std::abs(pulls[i].fracture_strain - element.fracture_strain) <
            std::abs(pulls[own].fracture_strain - element.fracture_strain))
            own = i;
    const PinPullCurve& b = pulls[own].curve;
    element.pull_elongation = b.elongation;
    element.pull_force = b.force;
    for (std::size_t i = own + 1; i < pulls.size(); ++i) {
        const PinPullCurve& c = pulls[i].curve;
        if (c.fracture_elongation <= element.pull_elongation.back()) continue;
        element.pull_elongation.push_back(c.fracture_elongation);
        element.pull_force.push_back(c.fracture_force);
    }
    element.fracture_strain_row.clear();
    element.fracture_elongation_row.clear();
    for (const PinPull& p : pulls) {
        element.fracture_strain_row.push_back(p.fracture_strain);
        element.fracture_elongation_row.push_back(p.curve.fracture_elongation);
    }
    return element;
}

ReleaseElementParams calibratedReleaseElement(const ModelSpec& spec, std::string* note) {
    const ReleaseElementParams& r = spec.holdback.element;
    const fe::FePinParams pin = fePinParams(spec);
    std::string why;
    if (r.pull_elongation.empty() || r.fracture_strain_row.empty()) {
        why = "rows absent";
    } else if (spec.holdback.pin_calibration != pinCalibrationHash(pin)) {
        why = spec.holdback.pin_calibration.empty()
                  ? "rows stale: no pin_calibration"
                  : fmt::format("rows stale: written for pin {}, the model's is {}", spec.holdback.pin_calibration,
                                pinCalibrationHash(pin));
    } else {
        const double em = r.fracture_strain, tol = 1e-9 * std::max(std::abs(em), 1.0);
        if (em < r.fracture_strain_row.front() - tol || em > r.fracture_strain_row.back() + tol)
            why = fmt::format("eps_m {} outside the rows' {} to {}", em, r.fracture_strain_row.front(),
                              r.fracture_strain_row.back());
    }
    if (note) note->clear();
    if (why.empty()) return r;
    const PinPullCurve& c = cachedPullCurve(pin);
    if (note)
        *note = fmt::format("release element: calibrated from the FE pin for this run ({}); catapult calibrate "
                            "writes the rows",
                            why);
    return withPinRows(r, {{r.fracture_strain, c}});
}

}  // namespace catapult
