#pragma once
/// A study file: a base model and the cases to run on it (interfaces.md,
/// architecture.md "The study layer"). XML, with the model's paths and units:
///
///   <study model="../models/uav20t.xml" fidelity="reduced">
///     <set path="simulation@t_end" value="3.8 s"/>          every case (optional, repeated)
///     <case name="A1">                                      a list of named cases, or
///       <set path="launch_bar@angle" value="35 deg"/>
///     </case>
///     <grid>                                                a full-factorial grid, or
///       <axis path="launch_bar@angle" values="35 deg; 40 deg; 45 deg"/>
///       <axis path="holdback/release_element@fracture_strain" from="0.28" to="0.32" points="3"/>
///     </grid>
///     <latin_hypercube samples="8" seed="1">                a Latin hypercube (seeded), or
///       <axis path="aircraft@mass" from="18 t" to="22 t"/>
///     </latin_hypercube>
///     <monte_carlo samples="200" seed="1" sampling="latin_hypercube">   a Monte Carlo study
///       <vary path="aircraft@mass" distribution="normal" sigma="2 %"/>
///       <vary path="deck@wind_over_deck" distribution="uniform" lower="-2 m/s" upper="2 m/s"/>
///       <limit metric="max_nlg_force_N" upper="360 kN" reason="..."/>
///     </monte_carlo>
///   </study>
///
/// `model` is relative to the study file. `fidelity` (optional) overrides
/// the model's. An axis gives its values as a list (`values`, separated by
/// ';') or as `from`, `to` (the same unit) and `points` (evenly spaced; for
/// a Latin hypercube no points: each of the `samples` strata of [from, to]
/// gets one value, uniform within it, the strata paired at random across the
/// axes by a generator seeded with `seed`). Grid cases are named grid_001,
/// …, in the order of the axes (the last fastest), Latin hypercube cases
/// lhs_001, ….
///
/// A Monte Carlo study's cases mc_001, … draw each <vary>'s value from its
/// distribution (study/distributions.h), in the path's own unit: normal
/// (mean, sigma), lognormal (mean, sigma of the value itself: the log's
/// σ² = ln(1 + sigma²/mean²)), uniform (lower, upper), triangular (lower,
/// mode, upper); mean defaults to the model's value and sigma may be given
/// as a percentage of the mean ("3 %"); min and max truncate. The uniform
/// numbers behind the draws are a Latin hypercube (sampling="latin_hypercube",
/// the default: each path's N strata one sample each, paired at random) or
/// plain random ones (sampling="random"), from a generator seeded with
/// `seed`; the same seed gives the same cases. Limits are on summary keys
/// (study/monte_carlo.h writes the statistics).
///
/// readStudy checks everything before any case runs: the file's structure
/// and attributes, an empty case list or a grid of no points, duplicate case
/// names, and each case's model (every override applied and the model read,
/// so an unknown path, a value of the wrong unit or out of range, or a model
/// the overrides make inconsistent): an InputError naming the study file,
/// the line and the case (exit status 2).
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace catapult {

struct StudyCase {
    std::string name;
    std::vector<std::string> overrides;  ///< PATH=VALUE, the study's common ones first
    int line = 0;                        ///< where the case is defined in the study file
    std::vector<double> sample;          ///< a Monte Carlo case's varied values, SI, in <vary> order
};

/// One varied path of a Monte Carlo study.
struct MonteCarloVary {
    std::string path;
    std::string unit;          ///< the path's display unit
    std::string distribution;  ///< normal, lognormal, uniform or triangular
    std::string parameters;    ///< as written, e.g. "mean 20000 kg, sigma 2 %"
    double mean = 0, sd = 0;   ///< of the distribution as sampled (truncation included, from its samples), SI
    int line = 0;
};

/// A limit on a summary key: a case exceeds it when the key is below
/// `lower` or above `upper` (in the key's unit).
struct StudyLimit {
    std::string metric;
    std::string unit;          ///< the key's unit, by its suffix
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    std::string reason;        ///< why this limit (shown with its result)
    int line = 0;
};

struct MonteCarlo {
    int samples = 0;
    unsigned seed = 1;
    std::string sampling;      ///< latin_hypercube or random
    std::vector<MonteCarloVary> vary;
    std::vector<StudyLimit> limits;
};

/// A launch envelope (study/envelope.h): over a grid of two paths (a mass
/// and the wind over deck), the lowest and the highest catapult setting
/// that meet every limit.
struct Envelope {
    struct Axis {
        std::string path;
        std::vector<std::string> values;  ///< as the study writes them, with their unit
        int line = 0;
    };
    std::string speed_path = "catapult@end_speed";
    std::string speed_unit;      ///< the speed path's display unit
    double from = 0, to = 0;     ///< the range searched, SI
    double tolerance = 0;        ///< the search's resolution, SI
    int scan = 0;                ///< evenly spaced speeds tried first, from … to
    std::string verify;          ///< full: the corners at full fidelity; none
    std::vector<Axis> axes;      ///< two: the chart's abscissa, then a line per value
    std::vector<StudyLimit> limits;
    std::vector<std::string> overrides;  ///< the study's <set> assignments, PATH=VALUE, every launch
    int line = 0;
};

struct Study {
    std::string file;        ///< the study file as given
    std::string model;       ///< the base model's path (resolved against the study file's folder)
    std::string fidelity;    ///< "full", "reduced" or empty (the model's)
    std::vector<std::string> paths;  ///< every path a case overrides, in order of first appearance
    std::vector<StudyCase> cases;
    std::optional<MonteCarlo> monte_carlo;  ///< a Monte Carlo study's sampling and limits
    std::optional<Envelope> envelope;       ///< a launch envelope's grid, range and limits (no cases)
};

/// Reads and checks a study file. Throws InputError (file, line, case).
Study readStudy(const std::string& path);

/// Whether `path` is a study file (its root element is <study>), as opposed
/// to a model; false for anything that cannot be read or parsed.
bool isStudyFile(const std::string& path);

}  // namespace catapult
