#include "study/sweep.h"

#include "study/interrupt.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/errors.h"
#include "model/reader.h"
#include "study/launch.h"
#include "study/outputs.h"

namespace catapult {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string caseDir(const std::string& out, const std::string& name) { return out + "/cases/" + name; }

// What a case's folder records: nothing yet, a finished run, or a failure.
enum class Record { None, Ok, Failed };

Record recordOf(const std::string& out, const std::string& name) {
    const std::string dir = caseDir(out, name);
    if (fs::exists(dir + "/summary.json")) return Record::Ok;
    if (fs::exists(dir + "/failed.json")) return Record::Failed;
    return Record::None;
}

Json readJson(const std::string& path) {
    std::ifstream f(path);
    return Json::parse(f);
}

std::string text(const Json& v) {
    if (v.is_null()) return "";
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number()) return fmt::format("{:.9g}", v.get<double>());
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    return v.dump();
}

// The case's model: the study's base with its overrides and the fidelity.
ModelDocument caseModel(const Study& study, const StudyCase& c, const std::string& fidelity) {
    ModelDocument doc = ModelDocument::load(study.model);
    applyOverrides(doc, c.overrides);
    const std::string f = fidelity.empty() ? study.fidelity : fidelity;
    if (!f.empty()) doc.set("simulation@fidelity", f);
    return doc;
}

// Runs one case into its folder (through NAME.partial): true if it ran,
// false if it failed (failed.json written).
bool runCase(const Study& study, const StudyCase& c, const SweepOptions& o) {
    const std::string dir = caseDir(o.out, c.name), partial = dir + ".partial";
    fs::remove_all(partial);
    fs::remove_all(dir);
    std::string message;
    try {
        const ModelDocument doc = caseModel(study, c, o.fidelity);
        LaunchOptions lo;
        lo.progress = false;
        const LaunchResult r = runLaunch(readModel(doc), lo);
        writeRunFolder(partial, r, doc.text());
        fs::rename(partial, dir);
        return true;
    } catch (const StoppedRun& e) {
        // Interrupted (SIGINT, SIGTERM): not a result; the case is left
        // unrecorded, so that --resume runs it again.
        if (e.signal) {
            fs::remove_all(partial);
            throw Interrupted(e.signal, e.what());
        }
        message = e.what();
    } catch (const InputError& e) {
        message = e.what();
    } catch (const RunError& e) {
        message = e.what();
    } catch (const std::exception& e) {
        message = std::string("error: ") + e.what();
    }
    fs::remove_all(partial);
    fs::create_directories(partial);
    Json j;
    j["status"] = "failed";
    j["message"] = message;
    writeFileAtomic(partial + "/failed.json", j.dump(2) + "\n");
    fs::rename(partial, dir);
    return false;
}

}  // namespace

namespace {

const std::vector<std::string> kContractKeys = {
    "release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps", "stroke_length_m",
    "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m", "min_pitch_deg_first_1s",
    "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end", "energy_residual", "fidelity", "wall_time_s"};

}  // namespace

struct SweepSummary::Row {
    bool ok = false;
    Json summary = Json::object();
    std::string message;
};

SweepSummary::SweepSummary(const Study& study, std::string out) : study_(study), out_(std::move(out)) {
    rows_.resize(study.cases.size());
    for (std::size_t i = 0; i < study.cases.size(); ++i) record(i);
}

SweepSummary::~SweepSummary() = default;

void SweepSummary::record(std::size_t index) {
    const std::string& name = study_.cases.at(index).name;
    const Record rec = recordOf(out_, name);
    rows_[index].reset();
    if (rec == Record::None) return;
    Row row;
    row.ok = rec == Record::Ok;
    if (row.ok) {
        row.summary = readJson(caseDir(out_, name) + "/summary.json");
    } else {
        row.message = readJson(caseDir(out_, name) + "/failed.json").value("message", "");
    }
    rows_[index] = std::make_unique<Row>(std::move(row));
}

std::string SweepSummary::csv() const {
    std::vector<std::string> keys = kContractKeys;
    for (const auto& r : rows_)
        if (r)
            for (const auto& [k, v] : r->summary.items())
                if (!v.is_array() && k != "status" && k != "message" &&  // the rows' own columns
                    std::find(keys.begin(), keys.end(), k) == keys.end())
                    keys.push_back(k);
    std::string csv = "case,status,message";
    for (const std::string& p : study_.paths) csv += "," + csvField(p);
    for (const std::string& k : keys) csv += "," + csvField(k);
    csv += "\n";
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        if (!rows_[i]) continue;  // not run yet
        const Row& r = *rows_[i];
        const StudyCase& c = study_.cases[i];
        std::map<std::string, std::string> values;
        for (const std::string& o : c.overrides) {
            const std::size_t eq = o.find('=');
            values[o.substr(0, eq)] = o.substr(eq + 1);  // the last one of a path wins, as in the model
        }
        csv += csvField(c.name) + "," + (r.ok ? "ok" : "failed") + "," + csvField(r.message);
        for (const std::string& p : study_.paths) csv += "," + csvField(values.count(p) ? values[p] : "");
        for (const std::string& k : keys) csv += "," + csvField(r.summary.contains(k) ? text(r.summary[k]) : "");
        csv += "\n";
    }
    return csv;
}

void SweepSummary::write() const { writeFileAtomic(out_ + "/summary.csv", csv()); }

std::vector<std::size_t> prepareSweep(const Study& study, const SweepOptions& o, SweepResult& result) {
    if (fs::exists(o.out + "/cases") && !o.resume)
        throw InputError(fmt::format("the sweep folder {} already holds cases: give --resume to finish it, or another --out",
                                     o.out));
    fs::create_directories(o.out + "/cases");
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < study.cases.size(); ++i) {
        const StudyCase& c = study.cases[i];
        if (o.resume && recordOf(o.out, c.name) != Record::None) {
            ++result.kept;
            if (o.progress) o.progress(c.name, "kept", result.kept);
            continue;
        }
        todo.push_back(i);
    }
    return todo;
}

bool runSweepCase(const Study& study, std::size_t index, const SweepOptions& o) {
    return runCase(study, study.cases.at(index), o);
}


SweepResult runSweep(const Study& study, const SweepOptions& o) {
    SweepResult result;
    std::mutex mutex;
    const std::vector<std::size_t> todo = prepareSweep(study, o, result);
    SweepSummary summary(study, o.out);  // the kept cases' records, read once
    summary.write();
    int done = result.kept;
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;  // the first the sweep itself hit (I/O), not a case's
    auto worker = [&] {
        try {
            for (std::size_t i = next++; i < todo.size(); i = next++) {
                const bool ok = runCase(study, study.cases[todo[i]], o);
                std::lock_guard<std::mutex> lock(mutex);
                ++done;
                ++result.ran;
                if (!ok) ++result.failed;
                summary.record(todo[i]);
                summary.write();
                if (o.progress) o.progress(study.cases[todo[i]].name, ok ? "ok" : "failed", done);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!error) error = std::current_exception();
            next = todo.size();  // the others stop after their case
        }
    };
    const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(todo.size())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    return result;
}

}  // namespace catapult
