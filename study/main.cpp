// The `catapult` command line (interfaces.md). Exit status: 0 success,
// 2 bad usage or bad input, 1 a run that failed.
#include <cstdlib>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "model/describe.h"
#include "model/errors.h"
#include "model/fe_pin.h"
#include "model/fe_tyres.h"
#include "model/reader.h"
#include "model/units.h"
#include "study/envelope.h"
#include "study/launch.h"
#include "study/monte_carlo.h"
#include "study/optimization_file.h"
#include "study/optimize.h"
#include "model/schema_xsd.h"
#include "study/study_schema.h"
#include "study/interrupt.h"
#include "study/outputs.h"
#include "study/study_file.h"
#include "study/sweep.h"
#include "subsystems/fe/simd_target.h"
#ifdef CATAPULT_HAVE_MPI
#include "study/sweep_mpi.h"
#endif

namespace {

using namespace catapult;

int runCommand(const std::string& model, const std::string& out, const std::vector<std::string>& sets,
               const std::string& fidelity, bool quiet, bool vtk) {
    installInterruptHandlers();  // SIGINT and SIGTERM stop the launch, keeping its rows
    ModelDocument doc = ModelDocument::load(model);
    applyOverrides(doc, sets);
    if (!fidelity.empty()) doc.set("simulation@fidelity", fidelity);
    const ModelSpec spec = readModel(doc);
    if (vtk && spec.simulation.fidelity == Fidelity::Reduced)
        throw InputError("--vtk: the reduced model has no finite-element meshes to write; use --fidelity full");
    LaunchOptions opt;
    opt.progress = !quiet;
    opt.background_rows = true;  // one launch: the second core records its rows
    const std::string dir = out.empty()
        ? "results/" + std::filesystem::path(model).stem().string() : out;
    // The meshes go to a folder beside the run folder while the run goes on,
    // and into it when the run has succeeded (never a half-written result).
    const std::filesystem::path vtk_partial = std::filesystem::path(dir).string() + ".vtk-partial";
    if (vtk) {
        std::filesystem::remove_all(vtk_partial);
        opt.vtk_dir = vtk_partial.string();
    }
    LaunchResult r;
    try {
        r = runLaunch(spec, opt);
    } catch (const StoppedRun& stop) {
        // What it computed up to the stop, marked as such (summary.json's
        // status, message, stopped_at_s); the meshes written so far kept
        // beside it.
        writeRunFolder(dir, stop.partial, doc.text());
        if (vtk && std::filesystem::exists(vtk_partial)) {
            std::filesystem::remove_all(std::filesystem::path(dir) / "vtk");
            std::filesystem::rename(vtk_partial, std::filesystem::path(dir) / "vtk");
        }
        if (!quiet) std::cerr << "run folder (" << stop.partial.status << "): " << dir << "\n";
        throw;
    } catch (...) {
        if (vtk) std::filesystem::remove_all(vtk_partial);
        throw;
    }
    writeRunFolder(dir, r, doc.text());
    if (vtk) {
        std::filesystem::remove_all(std::filesystem::path(dir) / "vtk");
        std::filesystem::rename(vtk_partial, std::filesystem::path(dir) / "vtk");
    }
    if (!quiet) {
        std::cout << "run folder: " << dir << "\n";
        for (const auto& e : r.events) std::cout << "  event " << e << "\n";
        auto v = [&](const char* k) {
            const auto it = r.summary.find(k);
            return (it == r.summary.end() || !it->second) ? std::string("null") : fmt::format("{:.6g}", *it->second);
        };
        std::cout << "  release " << v("release_time_s") << " s holding " << v("release_element_fracture_load_N")
                  << " N (holdback peak " << v("release_load_N") << " N); stroke end " << v("stroke_end_time_s") << " s; end speed " << v("end_speed_mps")
                  << " m/s over " << v("stroke_length_m") << " m; lift-off " << v("liftoff_time_s")
                  << " s; energy residual " << v("energy_residual") << "\n";
        if (r.summary.count("pin_added_mass_kg"))
            std::cout << "  FE pin: " << v("pin_elements") << " elements, mass " << v("pin_mass_kg") << " kg with "
                      << v("pin_added_mass_kg") << " kg added by mass scaling while tensioning ("
                      << v("pin_added_mass_necking_kg") << " kg from necking on); broken through at "
                      << v("pin_separation_time_s") << " s\n";
    }
    return 0;
}

// Calibrates each gear's analytic tyre from its FE tyre: the inflated FE
// tyre is pressed onto the deck and its static load-deflection curve is
// written as the tyre's <load_point> rows, measured from its inflated radius
// (load_radius).
void calibrateTyres(ModelDocument& doc, const ModelSpec& spec, bool quiet, double depth) {
    std::map<std::string, TyreCurve> done;  // the twin main gears share one tyre
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        const std::string key = feTyreKey(feTyreParams(spec, g));
        if (!done.count(key)) {
            if (!quiet) std::cerr << "calibrating the " << spec.gears[g].name << " tyre...\n";
            const fe::FeTyreParams p = feTyreParams(spec, g);
            done[key] = staticCurve(inflatedTyre(spec, g), depth > 0 ? calibrationFractions(depth) : calibrationFractions(p));
        }
        const TyreCurve& c = done[key];
        std::vector<std::string> rows;
        for (std::size_t i = 0; i < c.deflection.size(); ++i)
            rows.push_back(fmt::format("deflection=\"{:.2f} mm\" load=\"{:.3f} kN\"", c.deflection[i] * 1e3, c.load[i] / 1e3));
        const std::string tyre = "gear[" + spec.gears[g].name + "]/tyre";
        doc.setRows(tyre, "load_point", rows);
        doc.set(tyre + "@load_radius", fmt::format("{:.5f} m", c.inflated_radius));
        if (!quiet) {
            std::cout << spec.gears[g].name << ": inflated radius " << fmt::format("{:.4f}", c.inflated_radius) << " m\n";
            for (std::size_t i = 0; i < c.deflection.size(); ++i)
                std::cout << fmt::format("  {:7.2f} mm  {:9.3f} kN\n", c.deflection[i] * 1e3, c.load[i] / 1e3);
        }
    }
}

// The fracture strains `catapult calibrate` pulls the FE pin at (and the
// model's own): the range studies sweep (the seed's 0.27-0.33 and beyond).
const std::vector<double> kCalibrationFractureStrains = {0.26, 0.28, 0.30, 0.32, 0.34};

// Calibrates the lumped release element from the FE pin: the pin is pulled
// slowly to its first element failure at each fracture strain (two at a
// time); the pull at the model's ε_m gives the backbone (<pull_point> rows),
// every pull its fracture elongation (<fracture_point> rows), and
// pin_calibration names the pin they describe.
void calibratePin(ModelDocument& doc, const ModelSpec& spec, bool quiet) {
    const fe::FePinParams base = fePinParams(spec);
    const double own = spec.holdback.element.fracture_strain;
    std::vector<double> strains = kCalibrationFractureStrains;
    bool listed = false;
    for (double e : strains) listed = listed || std::abs(e - own) <= 1e-9;
    if (!listed) strains.push_back(own);
    std::sort(strains.begin(), strains.end());
    if (!quiet) {
        std::string list;
        for (double e : strains) list += (list.empty() ? "" : ", ") + fmt::format("{}", e);
        std::cerr << "pulling the FE pin to its first element failure at fracture_strain " << list << "...\n";
    }
    std::vector<PinPullCurve> pulls(strains.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < strains.size(); i = next++) {
            fe::FePinParams p = base;
            p.material.fracture_strain = strains[i];
            pulls[i] = pullCurve(p);
        }
    };
    std::future<void> other = std::async(std::launch::async, worker);  // the machine's two cores
    try {
        worker();
    } catch (...) {
        other.wait();
        throw;
    }
    other.get();

    std::vector<PinPull> all;
    for (std::size_t i = 0; i < strains.size(); ++i) all.push_back({strains[i], pulls[i]});
    const ReleaseElementParams e = withPinRows(spec.holdback.element, all);
    std::size_t mine = 0;
    for (std::size_t i = 0; i < strains.size(); ++i)
        if (std::abs(strains[i] - own) < std::abs(strains[mine] - own)) mine = i;
    std::vector<std::string> pull_rows, fracture_rows;
    std::string last;
    for (std::size_t i = 0; i < e.pull_elongation.size(); ++i) {
        const std::string u = fmt::format("{:.4f}", e.pull_elongation[i] * 1e3);
        if (u == last) continue;  // rows closer than the written 0.1 um: one is enough
        last = u;
        pull_rows.push_back(fmt::format("elongation=\"{} mm\" force=\"{:.3f} kN\"", u, e.pull_force[i] / 1e3));
    }
    for (std::size_t i = 0; i < e.fracture_strain_row.size(); ++i)
        fracture_rows.push_back(fmt::format("fracture_strain=\"{}\" elongation=\"{:.4f} mm\"", e.fracture_strain_row[i],
                                            e.fracture_elongation_row[i] * 1e3));
    const std::string element = "holdback/release_element";
    doc.set(element + "@pin_calibration", pinCalibrationHash(base));
    doc.setRows(element, {{"pull_point", pull_rows}, {"fracture_point", fracture_rows}});
    if (!quiet) {
        const PinPullCurve& b = pulls[mine];
        std::cout << fmt::format("release element: FE pin {}; backbone from the pull at fracture_strain {} (peak {:.3f} kN; "
                                 "its rows within {:.3f} kN of every step of the pull), on through the tougher pulls' "
                                 "fracture points\n",
                                 pinCalibrationHash(base), strains[mine], b.peak_force / 1e3, b.row_error / 1e3);
        for (std::size_t i = 0; i < e.pull_elongation.size(); ++i)
            std::cout << fmt::format("  {:8.4f} mm  {:9.3f} kN\n", e.pull_elongation[i] * 1e3, e.pull_force[i] / 1e3);
        std::cout << "  fracture (first element failure):\n";
        for (std::size_t i = 0; i < strains.size(); ++i)
            std::cout << fmt::format("  fracture_strain {:<5}  {:8.4f} mm  {:9.3f} kN\n", fmt::format("{}", strains[i]),
                                     pulls[i].fracture_elongation * 1e3, pulls[i].fracture_force / 1e3);
    }
}

// Runs a launch envelope (study/envelope.h) into o.out: exit status 0.
int envelopeCommand(const Study& st, const SweepOptions& o, const std::string& verify, bool quiet) {
    EnvelopeOptions eo;
    eo.verify = verify;
    eo.out = o.out;
    eo.jobs = o.jobs;
    eo.fidelity = o.fidelity;
    if (!quiet)
        eo.progress = [&](const std::string& where, const std::string& status, int done) {
            std::cerr << fmt::format("  [{}] {}: {}\n", done, where, status);
        };
    installInterruptHandlers();
    try {
        const EnvelopeResult r = runEnvelope(st, eo);
        if (!quiet)
            std::cout << fmt::format("envelope {}: {} points, {} launches; {}/envelope.csv\n", st.file, r.points.size(),
                                     r.launches, o.out);
    } catch (const Interrupted&) {
        std::cerr << fmt::format("envelope {}: interrupted; the points finished are in {}/envelope.csv\n", st.file, o.out);
        throw;
    }
    return 0;
}

// Runs a study's cases (study/sweep.h): exit status 0 when every case ran,
// 1 when any failed (each recorded in summary.csv with its message).
// Under an MPI launcher (and built with MPI) the cases go to the ranks
// (study/sweep_mpi.h) instead of threads.
int sweepCommand(const std::string& file, const std::string& out, int jobs, bool resume, const std::string& fidelity,
                 const std::string& verify, bool quiet) {
    SweepOptions o;
    o.out = out.empty() ? "results/" + std::filesystem::path(file).stem().string() : out;
    o.jobs = jobs > 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
    o.resume = resume;
    o.fidelity = fidelity;
#ifdef CATAPULT_HAVE_MPI
    if (launchedUnderMpi()) return mpiSweep(file, o, quiet);
#endif
    const Study st = readStudy(file);
    if (st.envelope) return envelopeCommand(st, o, verify, quiet);
    const std::size_t n = st.cases.size();
    if (!quiet)
        o.progress = [&](const std::string& name, const std::string& status, int done) {
            std::cerr << fmt::format("  [{}/{}] {}: {}\n", done, n, name, status);
        };
    // SIGINT and SIGTERM stop the cases running at their next step; the
    // finished ones stay recorded (summary.csv), --resume runs the rest.
    installInterruptHandlers();
    SweepResult r;
    try {
        r = runSweep(st, o);
    } catch (const Interrupted&) {
        std::cerr << fmt::format("sweep {}: interrupted; the finished cases are in {}/summary.csv, and "
                                 "catapult sweep {} --resume --out {} runs the rest\n",
                                 file, o.out, file, o.out);
        throw;
    }
    if (st.monte_carlo) writeMonteCarloStatistics(st, o.out);
    if (!quiet)
        std::cout << fmt::format("sweep {}: {} cases ran, {} kept from before, {} failed; {}/summary.csv{}\n", file, r.ran,
                                 r.kept, r.failed, o.out, st.monte_carlo ? ", statistics.md" : "");
    return r.failed > 0 ? 1 : 0;
}

// Runs an optimisation study (study/optimize.h): exit status 0 when Ipopt
// converged (to its tolerance or its acceptable one) and the verification
// run ran, 1 otherwise, with Ipopt's status on stderr and in result.json.
int optimizeCommand(const std::string& file, const std::string& out, int jobs, const std::string& fidelity,
                    const std::string& verify, bool resume, bool quiet) {
    const OptimizationStudy st = readOptimization(file);
    OptimizeOptions o;
    o.out = out.empty() ? "results/" + std::filesystem::path(file).stem().string() : out;
    o.jobs = jobs > 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
    o.fidelity = fidelity;
    o.verify = verify;
    o.resume = resume;
    o.progress = !quiet;
    // SIGINT and SIGTERM stop the launches running at their next step; the
    // finished ones stay in history.csv and launches.json, --resume goes on.
    installInterruptHandlers();
    OptimizeResult r;
    try {
        r = runOptimization(st, o);
    } catch (const Interrupted&) {
        std::cerr << fmt::format("optimize {}: interrupted; the launches made are in {}/history.csv, and "
                                 "catapult optimize {} --resume --out {} goes on from there\n",
                                 file, o.out, file, o.out);
        throw;
    }
    const bool ok = r.nlp.success && r.verify_error.empty();
    if (!r.nlp.success)
        std::cerr << fmt::format("catapult: optimisation did not converge: Ipopt {} ({}): {}\n", r.nlp.status_name,
                                 r.nlp.status, r.nlp.status_message);
    if (!r.verify_error.empty()) std::cerr << "catapult: the verification run of the optimum failed: " << r.verify_error << "\n";
    if (!quiet)
        std::cout << fmt::format("optimize {}: Ipopt {} after {} iterations, {} launches, {:.1f} s; {}/result.json\n", file,
                                 r.nlp.status_name, r.nlp.iterations, r.nlp.evaluations, r.nlp.wall_time, o.out);
    return ok ? 0 : 1;
}

int calibrateCommand(const std::string& model, const std::string& outfile, bool quiet, bool pin_only, double depth) {
    ModelDocument doc = ModelDocument::load(model);
    const ModelSpec spec = readModel(doc);
    if (!pin_only) calibrateTyres(doc, spec, quiet, depth);
    calibratePin(doc, spec, quiet);
    doc.save(outfile.empty() ? model : outfile);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"catapult: simulate catapult launches of carrier aircraft"};
    app.require_subcommand(1);

    std::string model, out, fidelity, path, outfile, verify;
    std::vector<std::string> sets, assignments;
    bool quiet = false, vtk = false;

    auto* run = app.add_subcommand("run", "simulate a launch into a run folder");
    run->add_option("MODEL", model, "model file (.xml)")->required();
    run->add_option("--out", out, "run folder (default results/MODEL_NAME)");
    run->add_option("--set", sets, "override PATH=VALUE (repeatable)");
    run->add_option("--fidelity", fidelity, "full or reduced (overrides simulation@fidelity)")
        ->check(CLI::IsMember({"full", "reduced"}));
    run->add_flag("--quiet", quiet, "no progress or summary on the terminal");
    run->add_flag("--vtk", vtk, "write the FE meshes as a ParaView series (full fidelity)");

    auto* check = app.add_subcommand("check", "validate a model and describe it");
    check->add_option("MODEL", model, "model file (.xml)")->required();

    std::string schema_kind;
    auto* schema_cmd = app.add_subcommand("schema", "print the XML Schema (XSD) of a file kind, for XML editors");
    schema_cmd->add_option("KIND", schema_kind, "model, study or optimization")
        ->required()
        ->check(CLI::IsMember({"model", "study", "optimization"}));

    auto* get = app.add_subcommand("get", "print a value of a model by path");
    get->add_option("MODEL", model, "model file (.xml)")->required();
    get->add_option("PATH", path, "model path, e.g. gear[nose]/oleo@orifice_area")->required();

    auto* set = app.add_subcommand("set", "edit values of a model by path, keeping comments and layout");
    set->add_option("MODEL", model, "model file (.xml)")->required();
    set->add_option("ASSIGNMENTS", assignments, "PATH=VALUE ...")->required();
    set->add_option("-o", outfile, "write to this file instead of editing in place");

    bool pin_only = false;
    auto* calibrate = app.add_subcommand(
        "calibrate", "write each tyre's static load-deflection curve, from its FE tyre, into the model (<load_point> rows), "
                     "and the release element's from the FE pin (<pull_point>, <fracture_point> rows, pin_calibration)");
    calibrate->add_option("MODEL", model, "model file (.xml)")->required();
    calibrate->add_option("-o", outfile, "write to this file instead of editing in place");
    calibrate->add_flag("--quiet", quiet, "print nothing");
    calibrate->add_flag("--pin-only", pin_only, "calibrate only the release element (the tyres' rows stay as they are)");
    double depth = 0;
    calibrate
        ->add_option("--depth", depth,
                     "the deepest row's press depth as a fraction of the section height, inside (0, 1) (default: 0.68, "
                     "or 0.90 for a tyre with a bead region)")
        ->check([](const std::string& v) -> std::string {
            char* end = nullptr;
            const double d = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end != '\0' || !(d > 0 && d < 1))
                return "--depth " + v + " is not inside (0, 1): the press depth is a fraction of the section height";
            return {};
        });

    std::string study;
    int jobs = 0;
    bool resume = false;
    auto* sweep = app.add_subcommand("sweep", "run a parametric study's cases into a sweep folder");
    sweep->add_option("STUDY", study, "study file (.xml)")->required();
    sweep->add_option("--out", out, "sweep folder (default results/STUDY_NAME)");
    sweep->add_option("--jobs", jobs, "cases at once (default: the cores)")->check(CLI::Range(1, 1024));
    sweep->add_flag("--resume", resume, "keep the cases already recorded, run the rest");
    sweep->add_option("--fidelity", fidelity, "full or reduced (overrides the study's and the model's)")
        ->check(CLI::IsMember({"full", "reduced"}));
    sweep->add_option("--verify", verify, "an envelope's corner check: full or none (overrides the study's)")
        ->check(CLI::IsMember({"full", "none"}));
    sweep->add_flag("--quiet", quiet, "no progress on the terminal");
    auto* optimize = app.add_subcommand("optimize", "choose model values (orifices, launch bar angle) with Ipopt to meet "
                                                    "an optimisation study's objective and constraints");
    optimize->add_option("STUDY", study, "optimisation study file (.xml)")->required();
    optimize->add_option("--out", out, "optimisation folder (default results/STUDY_NAME)");
    optimize->add_option("--jobs", jobs, "launches at once for the finite differences (default: the cores)")
        ->check(CLI::Range(1, 1024));
    optimize->add_option("--fidelity", fidelity, "full or reduced (overrides the study's and the model's)")
        ->check(CLI::IsMember({"full", "reduced"}));
    optimize->add_option("--verify", verify, "fidelity of the optimum's run in verify/: full, reduced or none (overrides the study's)")
        ->check(CLI::IsMember({"full", "reduced", "none"}));
    optimize->add_flag("--resume", resume, "go on with the interrupted optimisation in --out (its launches.json)");
    optimize->add_flag("--quiet", quiet, "no progress on the terminal");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

    // The FE kernels' SIMD target, if CATAPULT_SIMD forces one, is input:
    // checked before anything is read or written.
    try {
        fe::simdTarget();
    } catch (const std::invalid_argument& e) {
        std::cerr << "catapult: " << e.what() << "\n";
        return 2;
    }

    try {
        if (run->parsed()) return runCommand(model, out, sets, fidelity, quiet, vtk);
        if (calibrate->parsed()) return calibrateCommand(model, outfile, quiet, pin_only, depth);
        if (schema_cmd->parsed()) {
            std::cout << (schema_kind == "model"   ? schema::modelXsd()
                          : schema_kind == "study" ? study_schema::studyXsd()
                                                   : study_schema::optimizationXsd());
            return 0;
        }
        if (check->parsed()) {
            if (isOptimizationFile(model)) {
                const OptimizationStudy st = readOptimization(model);
                std::cout << fmt::format("optimisation {}: {} variables, {} objective terms, {} constraints on {}{}\n", model,
                                         st.variables.size(), st.objective.size(), st.constraints.size(), st.model,
                                         st.fidelity.empty() ? "" : " (" + st.fidelity + " fidelity)");
                for (const DesignVariable& v : st.variables)
                    std::cout << fmt::format("  {}: {} in [{}, {}]\n", v.path, units::format(v.start, v.unit),
                                             units::format(v.lower, v.unit), units::format(v.upper, v.unit));
                for (const OptimizationConstraint& c : st.constraints)
                    std::cout << fmt::format("  constraint {} in [{}, {}] {}\n", c.metric.describe(), c.lower, c.upper, c.metric.unit);
                return 0;
            }
            if (isStudyFile(model)) {
                const Study st = readStudy(model);
                if (st.envelope) {
                    const Envelope& e = *st.envelope;
                    std::cout << fmt::format("study {}: a launch envelope on {}{}: {} from {} to {} (to {}), over\n",
                                             model, st.model, st.fidelity.empty() ? "" : " (" + st.fidelity + " fidelity)",
                                             e.speed_path, units::format(e.from, e.speed_unit),
                                             units::format(e.to, e.speed_unit), units::format(e.tolerance, e.speed_unit));
                    for (const Envelope::Axis& a : e.axes) {
                        std::cout << "  " << a.path << ":";
                        for (const std::string& v : a.values) std::cout << "  " << v;
                        std::cout << "\n";
                    }
                    for (const StudyLimit& l : e.limits)
                        std::cout << fmt::format("  limit {}{}{} {}\n", l.metric,
                                                 std::isfinite(l.lower) ? fmt::format(" >= {:g}", l.lower) : "",
                                                 std::isfinite(l.upper) ? fmt::format(" <= {:g}", l.upper) : "", l.unit);
                    return 0;
                }
                std::cout << fmt::format("study {}: {} cases on {}{}\n", model, st.cases.size(), st.model,
                                         st.fidelity.empty() ? "" : " (" + st.fidelity + " fidelity)");
                for (const StudyCase& c : st.cases) {
                    std::cout << "  " << c.name;
                    for (const std::string& o : c.overrides) std::cout << "  " << o;
                    std::cout << "\n";
                }
                return 0;
            }
            const ModelSpec spec = loadModel(model);
            std::cout << describeModel(spec);
            return 0;
        }
        if (sweep->parsed()) return sweepCommand(study, out, jobs, resume, fidelity, verify, quiet);
        if (get->parsed()) {
            const ModelDocument doc = ModelDocument::load(model);
            std::cout << doc.get(path) << "\n";
            return 0;
        }
        if (set->parsed()) {
            ModelDocument doc = ModelDocument::load(model);
            applyOverrides(doc, assignments);
            readModel(doc);  // the edited model must still be valid as a whole
            doc.save(outfile.empty() ? model : outfile);
            return 0;
        }
        if (optimize->parsed()) return optimizeCommand(study, out, jobs, fidelity, verify, resume, quiet);
    } catch (const InputError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const StoppedRun& e) {
        std::cerr << "catapult: run " << (e.signal ? "interrupted" : "failed") << ": " << e.what() << "\n";
        return e.signal ? 128 + e.signal : 1;
    } catch (const Interrupted& e) {
        std::cerr << "catapult: " << e.what() << "\n";
        return 128 + e.signal;
    } catch (const RunError& e) {
        std::cerr << "catapult: run failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "catapult: run failed: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
