#include "study/sweep.h"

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

// A CSV field (RFC 4180): quoted when it holds a comma, a quote, a line
// break or spaces at its ends.
std::string field(const std::string& s) {
    const bool quote = s.find_first_of(",\"\r\n") != std::string::npos || (!s.empty() && (s.front() == ' ' || s.back() == ' '));
    if (!quote) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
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

std::string sweepSummaryCsv(const Study& study, const std::string& out) {
    static const std::vector<std::string> kContract = {
        "release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps", "stroke_length_m",
        "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m", "min_pitch_deg_first_1s",
        "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end", "energy_residual", "fidelity", "wall_time_s"};
    struct Row {
        const StudyCase* c;
        Record record;
        Json summary;
        std::string message;
    };
    std::vector<Row> rows;
    std::vector<std::string> keys = kContract;
    for (const StudyCase& c : study.cases) {
        const Record rec = recordOf(out, c.name);
        if (rec == Record::None) continue;
        Row row{&c, rec, Json::object(), ""};
        if (rec == Record::Ok) {
            row.summary = readJson(caseDir(out, c.name) + "/summary.json");
            for (const auto& [k, v] : row.summary.items())
                if (!v.is_array() && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
        } else {
            row.message = readJson(caseDir(out, c.name) + "/failed.json").value("message", "");
        }
        rows.push_back(std::move(row));
    }
    std::string csv = "case,status,message";
    for (const std::string& p : study.paths) csv += "," + field(p);
    for (const std::string& k : keys) csv += "," + field(k);
    csv += "\n";
    for (const Row& r : rows) {
        std::map<std::string, std::string> values;
        for (const std::string& o : r.c->overrides) {
            const std::size_t eq = o.find('=');
            values[o.substr(0, eq)] = o.substr(eq + 1);  // the last one of a path wins, as in the model
        }
        csv += field(r.c->name) + "," + (r.record == Record::Ok ? "ok" : "failed") + "," + field(r.message);
        for (const std::string& p : study.paths) csv += "," + field(values.count(p) ? values[p] : "");
        for (const std::string& k : keys) csv += "," + field(r.summary.contains(k) ? text(r.summary[k]) : "");
        csv += "\n";
    }
    return csv;
}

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
    writeSweepSummary(study, o);
    return todo;
}

bool runSweepCase(const Study& study, std::size_t index, const SweepOptions& o) {
    return runCase(study, study.cases.at(index), o);
}

void writeSweepSummary(const Study& study, const SweepOptions& o) {
    writeFileAtomic(o.out + "/summary.csv", sweepSummaryCsv(study, o.out));
}

SweepResult runSweep(const Study& study, const SweepOptions& o) {
    SweepResult result;
    std::mutex mutex;
    const std::vector<std::size_t> todo = prepareSweep(study, o, result);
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
                writeSweepSummary(study, o);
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
