#pragma once
/// An optimisation study file: a base model, the design variables (model
/// paths with bounds), an objective and constraints on run metrics, and the
/// solver's settings (interfaces.md, architecture.md "The study layer").
/// XML, with the model's paths and units:
///
///   <optimization model="../models/uav20t.xml" fidelity="reduced" verify="full">
///     <set path="simulation@t_end" value="3.3 s"/>          every run (optional, repeated)
///     <variable path="launch_bar@angle" lower="30 deg" upper="50 deg" start="35 deg" scale="5 deg"/>
///     <objective>                                           one or more terms, summed
///       <target series="pitch_rate_dps" event="stroke_end" at="0.3 s" value="12 deg/s" tolerance="1 deg/s"/>
///       <profile series="pitch_rate_dps" event="stroke_end" tolerance="1 deg/s">
///         <point at="0.1 s" value="8 deg/s"/> ...
///       </profile>
///       <minimize metric="max_nlg_force_N" scale="100 kN"/>  (or <maximize>)
///     </objective>
///     <constraint metric="max_nlg_force_N" upper="450 kN"/>  (lower and/or upper; repeated)
///     <constraint series="pitch_deg" event="start" at="0.8 s" lower="-3 deg"/>
///     <finite_differences scheme="central" relative_step="1e-2"/>
///     <ipopt tolerance="1e-6" acceptable_tolerance="1e-4" acceptable_iterations="3"
///            acceptable_objective_change="1e-4" max_iterations="40"/>
///   </optimization>
///
/// Metrics: a summary key of the run (summary.json's numeric keys, e.g.
/// max_nlg_force_N, end_speed_mps, min_pitch_deg_first_1s), or a time-series
/// column (timeseries.csv, e.g. pitch_rate_dps) at a time `at` after an event:
/// start (t = 0), release, stroke_end, separation, nlg_liftoff, liftoff. A
/// metric's unit is its key's suffix (_N: N, _m: m, _s: s, _deg: deg, _dps:
/// deg/s, _mps: m/s, _mps2: m/s², _J: J; none: dimensionless); values in the
/// file may be written in any unit of that dimension.
///
/// Objective terms (each dimensionless, summed into f):
///   target:   ((q(t_e + at) − value)/tolerance)²
///   profile:  (1/N)·Σ_k ((q(t_e + at_k) − value_k)/tolerance)²  over its N points
///   minimize: m/scale;  maximize: −m/scale
/// Constraints g = m/scale within [lower/scale, upper/scale], scale the
/// constraint's `scale` or else the larger bound's magnitude, so that Ipopt
/// sees values of order one.
///
/// A design variable's bounds, start and scale are in its path's unit; start
/// defaults to the model's value, scale to a tenth of upper − lower.
/// Finite differences default to central ones with steps of 1e-2 of each
/// variable's scale, and Ipopt's settings to what launch metrics allow: tolerance 1e-4,
/// acceptable tolerance 1e-3 over 3 iterations, constraint tolerance 1e-4
/// (of each constraint's scale); their gradients carry the integrator's
/// noise, which tighter tolerances would chase without end.
/// `verify`: the fidelity of the run of the optimum in verify/ (full, reduced
/// or none); full by default.
///
/// readOptimization checks everything before anything runs (InputError
/// naming the file, line and variable or term: exit status 2): the
/// structure and attributes; each variable's path is a real-valued attribute
/// of the model, lower < upper, the start inside, the bounds allowed by the
/// schema; metrics and events known; a window past the run's end (t_end
/// with the study's overrides) or, for a window after an event, one the run
/// at the start never reaches (checked in optimize(), which runs the start
/// first).
#include <string>
#include <vector>

#include "study/fd_nlp.h"

namespace catapult {

/// Where a metric is read: a summary key, or a series column at a time
/// after an event.
struct Metric {
    std::string key;            ///< summary key or series column
    bool series = false;        ///< a time-series column at event + at
    std::string event;          ///< start, release, stroke_end, separation, nlg_liftoff, liftoff
    double at = 0;              ///< s after the event
    std::string unit;           ///< the key's unit ("deg/s"); values below are in it
    int line = 0;

    /// "pitch_rate_dps at stroke_end + 0.3 s" or "max_nlg_force_N".
    std::string describe() const;
};

struct ObjectiveTerm {
    enum class Kind { Target, Profile, Minimize, Maximize } kind = Kind::Target;
    std::vector<Metric> metrics;     ///< one (target, minimize, maximize) or one per profile point
    std::vector<double> values;      ///< the targets, in the metric's unit (target, profile)
    double scale = 1;                ///< tolerance (target, profile) or scale, in the metric's unit
    int line = 0;
};

struct OptimizationConstraint {
    Metric metric;
    double lower = -kNoBound, upper = kNoBound;  ///< in the metric's unit
    double scale = 1;                            ///< in the metric's unit
    int line = 0;
};

struct DesignVariable {
    std::string path;
    std::string unit;            ///< the path's display unit ("m^2", "deg")
    double lower = 0, upper = 0, start = 0, scale = 1;  ///< SI
    int line = 0;
};

struct OptimizationStudy {
    std::string file;            ///< the study file as given
    std::string model;           ///< the base model (resolved against the study file's folder)
    std::string fidelity;        ///< "full", "reduced" or empty (the model's)
    std::string verify = "full"; ///< full, reduced or none
    std::vector<std::string> overrides;      ///< PATH=VALUE, every run
    std::vector<DesignVariable> variables;
    std::vector<ObjectiveTerm> objective;
    std::vector<OptimizationConstraint> constraints;
    NlpSettings settings;        ///< jobs left at 1 (the command line sets it)
    int line = 0;                ///< of <optimization>
};

/// Reads and checks an optimisation study file. Throws InputError.
OptimizationStudy readOptimization(const std::string& path);

/// Whether `path` is an optimisation study (root <optimization>).
bool isOptimizationFile(const std::string& path);

/// The run's numeric summary keys and time-series columns a study may use
/// as metrics (interfaces.md's and the extras the launch writes).
const std::vector<std::string>& optimizableSummaryKeys();
const std::vector<std::string>& optimizableSeriesColumns();
/// The events a series metric's time counts from (start is t = 0).
const std::vector<std::string>& optimizationEvents();

/// The unit of a summary key or series column by its suffix ("deg/s" for
/// pitch_rate_dps, "" for a dimensionless key).
std::string metricUnit(const std::string& key);

}  // namespace catapult
