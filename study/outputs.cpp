#include "study/outputs.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace catapult {

namespace fs = std::filesystem;

std::string csvField(const std::string& s) {
    const bool quote = s.find_first_of(",\"\r\n") != std::string::npos || (!s.empty() && (s.front() == ' ' || s.back() == ' '));
    if (!quote) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string summaryJson(const LaunchResult& r) {
    static const char* kContract[] = {
        "release_time_s", "stroke_end_time_s", "liftoff_time_s", "end_speed_mps", "stroke_length_m",
        "max_nlg_force_N", "max_mlg_force_N", "max_nlg_stroke_m", "min_pitch_deg_first_1s",
        "max_pitch_rate_dps_after_stroke_end", "pitch_deg_end", "energy_residual"};
    nlohmann::ordered_json j;
    auto put = [&](const std::string& k, const std::optional<double>& v) {
        if (v) j[k] = *v;
        else j[k] = nullptr;
    };
    for (const char* k : kContract) {
        const auto it = r.summary.find(k);
        put(k, it == r.summary.end() ? std::nullopt : it->second);
    }
    j["status"] = r.status;
    if (r.status != "ok") {
        j["message"] = r.message;
        put("stopped_at_s", r.stopped_at_s);
    }
    j["fidelity"] = r.fidelity;
    j["cpu"] = r.cpu;
    j["simd_target"] = r.simd_target;
    const auto w = r.summary.find("wall_time_s");
    put("wall_time_s", w == r.summary.end() ? std::nullopt : w->second);
    for (const auto& [k, v] : r.summary)
        if (!j.contains(k)) put(k, v);
    j["events"] = r.events;
    return j.dump(2) + "\n";
}

void writeRunFolder(const std::string& dir, const LaunchResult& r, const std::string& model_xml) {
    fs::create_directories(dir);
    std::string csv;
    csv.reserve(r.series.rows.size() * r.series.columns.size() * 14);
    for (std::size_t i = 0; i < r.series.columns.size(); ++i) {
        if (i) csv += ',';
        csv += r.series.columns[i];
    }
    csv += '\n';
    for (const auto& row : r.series.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) csv += ',';
            // std::to_chars: the same text as printf's %.9g (and fmt's
            // {:.9g}, used before), formatted in place; fmt::format made a
            // std::string per value (185 000 of them): the CSV took 6.7 %
            // of the reduced run (perf), now 4.4 % with the file's writing.
            char buf[32];
            const auto res = std::to_chars(buf, buf + sizeof buf, row[i], std::chars_format::general, 9);
            csv.append(buf, static_cast<std::size_t>(res.ptr - buf));
        }
        csv += '\n';
    }
    writeFileAtomic(dir + "/timeseries.csv", csv);
    writeFileAtomic(dir + "/model.xml", model_xml);
    writeFileAtomic(dir + "/summary.json", summaryJson(r));
}

}  // namespace catapult
