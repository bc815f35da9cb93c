// The `catapult` command line (interfaces.md). Exit status: 0 success,
// 2 bad usage or bad input, 1 a run that failed.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "model/describe.h"
#include "model/errors.h"
#include "model/fe_tyres.h"
#include "model/reader.h"
#include "study/launch.h"
#include "study/outputs.h"

namespace {

using namespace catapult;

int runCommand(const std::string& model, const std::string& out, const std::vector<std::string>& sets,
               const std::string& fidelity, bool quiet, bool vtk) {
    ModelDocument doc = ModelDocument::load(model);
    applyOverrides(doc, sets);
    if (!fidelity.empty()) doc.set("simulation@fidelity", fidelity);
    const ModelSpec spec = readModel(doc);
    if (vtk && spec.simulation.fidelity == Fidelity::Reduced)
        throw InputError("--vtk: the reduced model has no finite-element meshes to write; use --fidelity full");
    LaunchOptions opt;
    opt.progress = !quiet;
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
        std::cout << "  release " << v("release_time_s") << " s at " << v("release_load_N")
                  << " N; stroke end " << v("stroke_end_time_s") << " s; end speed " << v("end_speed_mps")
                  << " m/s over " << v("stroke_length_m") << " m; lift-off " << v("liftoff_time_s")
                  << " s; energy residual " << v("energy_residual") << "\n";
    }
    return 0;
}

// Calibrates each gear's analytic tyre from its FE tyre: the inflated FE
// tyre is pressed onto the deck and its static load-deflection curve is
// written as the tyre's <load_point> rows, measured from its inflated radius
// (load_radius).
int calibrateCommand(const std::string& model, const std::string& outfile, bool quiet) {
    ModelDocument doc = ModelDocument::load(model);
    const ModelSpec spec = readModel(doc);
    std::map<std::string, TyreCurve> done;  // the twin main gears share one tyre
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        const std::string key = feTyreKey(feTyreParams(spec, g));
        if (!done.count(key)) {
            if (!quiet) std::cerr << "calibrating the " << spec.gears[g].name << " tyre...\n";
            done[key] = staticCurve(inflatedTyre(spec, g), calibrationFractions());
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
    doc.save(outfile.empty() ? model : outfile);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"catapult: simulate catapult launches of carrier aircraft"};
    app.require_subcommand(1);

    std::string model, out, fidelity, path, outfile;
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

    auto* get = app.add_subcommand("get", "print a value of a model by path");
    get->add_option("MODEL", model, "model file (.xml)")->required();
    get->add_option("PATH", path, "model path, e.g. gear[nose]/oleo@orifice_area")->required();

    auto* set = app.add_subcommand("set", "edit values of a model by path, keeping comments and layout");
    set->add_option("MODEL", model, "model file (.xml)")->required();
    set->add_option("ASSIGNMENTS", assignments, "PATH=VALUE ...")->required();
    set->add_option("-o", outfile, "write to this file instead of editing in place");

    auto* calibrate = app.add_subcommand(
        "calibrate", "write each tyre's static load-deflection curve, from its FE tyre, into the model (<load_point> rows)");
    calibrate->add_option("MODEL", model, "model file (.xml)")->required();
    calibrate->add_option("-o", outfile, "write to this file instead of editing in place");
    calibrate->add_flag("--quiet", quiet, "print nothing");

    std::string study;
    int jobs = 0;
    bool resume = false;
    auto* sweep = app.add_subcommand("sweep", "run a parametric study (not available yet)");
    sweep->add_option("STUDY", study)->required();
    sweep->add_option("--out", out);
    sweep->add_option("--jobs", jobs);
    sweep->add_flag("--resume", resume);
    sweep->add_option("--fidelity", fidelity);
    auto* optimize = app.add_subcommand("optimize", "optimise orifices and launch bar angle (not available yet)");
    optimize->add_option("STUDY", study)->required();
    optimize->add_option("--out", out);
    optimize->add_option("--jobs", jobs);
    optimize->add_option("--fidelity", fidelity);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

    try {
        if (run->parsed()) return runCommand(model, out, sets, fidelity, quiet, vtk);
        if (calibrate->parsed()) return calibrateCommand(model, outfile, quiet);
        if (check->parsed()) {
            const ModelSpec spec = loadModel(model);
            std::cout << describeModel(spec);
            return 0;
        }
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
        if (sweep->parsed() || optimize->parsed()) {
            std::cerr << "catapult: error: '" << (sweep->parsed() ? "sweep" : "optimize")
                      << "' is not available in this build yet\n";
            return 2;
        }
    } catch (const InputError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const RunError& e) {
        std::cerr << "catapult: run failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "catapult: run failed: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
