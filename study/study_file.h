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
///     <latin_hypercube samples="8" seed="1">                a Latin hypercube (seeded)
///       <axis path="aircraft@mass" from="18 t" to="22 t"/>
///     </latin_hypercube>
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
/// readStudy checks everything before any case runs: the file's structure
/// and attributes, an empty case list or a grid of no points, duplicate case
/// names, and each case's model (every override applied and the model read,
/// so an unknown path, a value of the wrong unit or out of range, or a model
/// the overrides make inconsistent): an InputError naming the study file,
/// the line and the case (exit status 2).
#include <string>
#include <vector>

namespace catapult {

struct StudyCase {
    std::string name;
    std::vector<std::string> overrides;  ///< PATH=VALUE, the study's common ones first
    int line = 0;                        ///< where the case is defined in the study file
};

struct Study {
    std::string file;        ///< the study file as given
    std::string model;       ///< the base model's path (resolved against the study file's folder)
    std::string fidelity;    ///< "full", "reduced" or empty (the model's)
    std::vector<std::string> paths;  ///< every path a case overrides, in order of first appearance
    std::vector<StudyCase> cases;
};

/// Reads and checks a study file. Throws InputError (file, line, case).
Study readStudy(const std::string& path);

/// Whether `path` is a study file (its root element is <study>), as opposed
/// to a model; false for anything that cannot be read or parsed.
bool isStudyFile(const std::string& path);

}  // namespace catapult
