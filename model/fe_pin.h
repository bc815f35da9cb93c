#pragma once
/// The finite-element breaking pin of the full-fidelity model: its
/// parameters from the model file (the release element's neck and material,
/// the <fe_pin> shape, mesh and integration), and its slow pull, which
/// calibrates the reduced model's lumped release element so that the two
/// fidelities mean the same pin.
#include <string>
#include <vector>

#include "model/spec.h"
#include "subsystems/fe/fe_pin.h"

namespace catapult {

/// The FE pin as the model file describes it.
fe::FePinParams fePinParams(const ModelSpec& spec);

/// A key naming an FE pin by everything that shapes its response (equal
/// keys: the same pin, one calibration serves both).
std::string fePinKey(const fe::FePinParams& p);

/// fePinKey without the fracture strain ε_m: the pin whose pulls at several
/// ε_m make the release element's fracture rows (which then describe any ε_m
/// in their range).
std::string fePinCalibrationKey(const fe::FePinParams& p);

/// The stable name of that key written as <release_element pin_calibration>:
/// FNV-1a 64-bit of fePinCalibrationKey, 16 lower-case hex digits.
std::string pinCalibrationHash(const fe::FePinParams& p);

/// The FE pin pulled slowly from rest to its first element failure: the
/// pin's own force–elongation curve (the backbone of the lumped element).
struct PinPullCurve {
    /// Rows of the pin's own elongation u (grip displacement, the bar
    /// excluded), m, and its pull on the grip (the elements' resistance), N:
    /// monotonic loading from (0, 0) to the first element failure, 30 to 60
    /// rows chosen where the curve bends (yield, the peak): within 0.1 % of
    /// the peak of the pull's 2 ms moving average; the last row is the
    /// failure's (u_f, and the intact pull carried to it).
    std::vector<double> elongation, force;
    double fracture_elongation = 0;  ///< u at the first element failure, m
    double fracture_force = 0;       ///< the intact pull at u_f (the failing elements let go within that step), N
    double peak_force = 0;           ///< the largest pull of the pull, N
    double row_error = 0;            ///< largest |F_FE(u) − F_rows(u)| over every step of the pull, N
    /// Every step of the pull to the failure step: the fitting's elongation
    /// d, the pin's u, its pull (resistance) and the bar's force k_bar·(d − u).
    struct Step {
        double d = 0, u = 0, resistance = 0, force = 0;  ///< m, m, N, N
    };
    std::vector<Step> trace;
};

/// Pulls a fresh FePin(p): the fitting's elongation d grows by rate·H each
/// step H = 0.1 ms (rate in m/s of the fitting; 0.02 is quasi-static: the
/// first failure near 0.3 s against an axial mode near 0.05 ms; the speed
/// is ramped up smoothly over the first 5 ms) until the first element has
/// failed (status().failed_elements > 0). 2 to 7 s of wall time (the mass
/// scaling's steps). Throws std::runtime_error if the pin never fails within
/// 0.25 m of the fitting's travel, if an element inverts, or if the rows
/// fall faster than the bar stiffens (no lumped element could follow them).
/// u is the pin's own elongation: the rows are the pin's, and the lumped
/// element adds the bar in series.
PinPullCurve pullCurve(const fe::FePinParams& p, double rate = 0.02);

/// pullCurve(p, rate) once per pin (fePinKey, ε_m included) and rate in this
/// process; thread safe (concurrent callers for the same pin wait for the one
/// pull). The reference stays valid for the life of the process.
const PinPullCurve& cachedPullCurve(const fe::FePinParams& p, double rate = 0.02);

/// One pull of the FE pin at the fracture strain it was pulled at.
struct PinPull {
    double fracture_strain = 0;  ///< ε_m of the pull
    PinPullCurve curve;
};

/// The release element `element` made the lumped image of the FE pin from
/// pulls at one or more ε_m: its fracture rows are every pull's (ε_m, u_f);
/// its backbone is the pull nearest element.fracture_strain, carried on past
/// that pull's fracture through the fracture points (u_f, F_f) of the
/// tougher pulls (larger ε_m), so that an element given their ε_m breaks at
/// their FE fracture load (a pin's post-peak force depends on ε_m through its
/// damage law: at its own u_f a tougher pin holds more than the model's
/// would, extrapolated). Throws std::invalid_argument for no pulls.
ReleaseElementParams withPinRows(ReleaseElementParams element, std::vector<PinPull> pulls);

/// The lumped release element a run at reduced fidelity (and the hook-up at
/// either) must use: the model's own element if its pull and fracture rows
/// are present, were written for the current FE pin (pin_calibration equals
/// pinCalibrationHash(fePinParams(spec))) and their fracture strains cover
/// the model's ε_m; else the element with rows from a pull of the FE pin at
/// the model's ε_m in this process (cachedPullCurve: about 2 s once per pin),
/// and *note (if given) says so in a sentence for the run's events (empty
/// when the rows are used as they are).
ReleaseElementParams calibratedReleaseElement(const ModelSpec& spec, std::string* note = nullptr);

}  // namespace catapult
