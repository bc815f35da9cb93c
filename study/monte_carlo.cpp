#include "study/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/units.h"
#include "study/outputs.h"
#include "study/statistics.h"

namespace catapult {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::json;

// A wall time is the machine's, not the launch's.
bool isWallTime(const std::string& key) {
    const std::string suffix = "wall_time_s";
    return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("–"); }

// What a case left: its summary's numeric keys, or nothing (failed or not run).
struct CaseResult {
    bool ok = false;
    std::map<std::string, std::optional<double>> keys;
};

CaseResult readCase(const std::string& out, const std::string& name) {
    CaseResult r;
    const fs::path dir = fs::path(out) / "cases" / name;
    if (!fs::exists(dir / "summary.json")) return r;
    std::ifstream in(dir / "summary.json");
    Json j;
    try {
        j = Json::parse(in);
    } catch (const Json::exception& e) {
        throw std::runtime_error(fmt::format("{}: not a run's summary ({})", (dir / "summary.json").string(), e.what()));
    }
    r.ok = true;
    for (const auto& [key, value] : j.items()) {
        if (isWallTime(key)) continue;
        if (value.is_number()) r.keys[key] = value.get<double>();
        else if (value.is_null()) r.keys[key] = std::nullopt;
    }
    return r;
}

}  // namespace

void writeMonteCarloStatistics(const Study& study, const std::string& out) {
    if (!study.monte_carlo) throw std::logic_error("writeMonteCarloStatistics: not a Monte Carlo study");
    const MonteCarlo& mc = *study.monte_carlo;
    std::vector<CaseResult> results;
    std::size_t ran = 0, failed = 0;
    std::set<std::string> names;
    for (const StudyCase& c : study.cases) {
        results.push_back(readCase(out, c.name));
        if (results.back().ok) {
            ++ran;
            for (const auto& [k, v] : results.back().keys) names.insert(k);
        } else {
            ++failed;
        }
    }

    Json j;
    j["study"] = study.file;
    j["samples"] = mc.samples;
    j["seed"] = mc.seed;
    j["sampling"] = mc.sampling;
    j["ran"] = ran;
    j["failed"] = failed;
    j["quantile_definition"] = "Hyndman and Fan 7 (linear between order statistics)";

    Json varied = Json::array();
    for (const MonteCarloVary& v : mc.vary) {
        const double scale = units::parseUnit(v.unit).scale;
        varied.push_back({{"path", v.path}, {"unit", v.unit}, {"distribution", v.distribution},
                          {"parameters", v.parameters}, {"sample_mean", v.mean / scale}, {"sample_sd", v.sd / scale}});
    }
    j["varied"] = varied;

    // Per key: the values of the cases that ran and give it, with the draws beside.
    struct Column {
        std::vector<double> values;
        std::vector<std::vector<double>> draws;  // per varied path, paired with values
        std::size_t missing = 0;
    };
    std::map<std::string, Column> columns;
    for (const std::string& k : names) {
        Column& col = columns[k];
        col.draws.resize(mc.vary.size());
        for (std::size_t c = 0; c < results.size(); ++c) {
            if (!results[c].ok) continue;
            const auto it = results[c].keys.find(k);
            if (it == results[c].keys.end() || !it->second || !std::isfinite(*it->second)) {
                ++col.missing;
                continue;
            }
            col.values.push_back(*it->second);
            for (std::size_t i = 0; i < mc.vary.size(); ++i) col.draws[i].push_back(study.cases[c].sample.at(i));
        }
    }

    Json limits = Json::array();
    std::string md_limits;
    for (const StudyLimit& l : mc.limits) {
        const auto it = columns.find(l.metric);
        const std::size_t n = it == columns.end() ? 0 : it->second.values.size();
        std::size_t k = 0;
        if (it != columns.end())
            for (double v : it->second.values) k += (v < l.lower || v > l.upper) ? 1 : 0;
        Json row = {{"metric", l.metric}, {"unit", l.unit}, {"lower", number(l.lower)}, {"upper", number(l.upper)},
                    {"reason", l.reason}, {"cases", n}, {"exceedances", k},
                    {"missing", it == columns.end() ? ran : it->second.missing}};
        std::string interval = "–", probability = "–";
        if (n > 0) {
            const stats::Interval w = stats::wilson(k, n);
            row["probability"] = static_cast<double>(k) / static_cast<double>(n);
            row["wilson95"] = {w.lower, w.upper};
            probability = fmt::format("{:.4g}", static_cast<double>(k) / static_cast<double>(n));
            interval = fmt::format("[{:.4g}, {:.4g}]", w.lower, w.upper);
        } else {
            row["probability"] = nullptr;
            row["wilson95"] = nullptr;
        }
        limits.push_back(row);
        const std::string bound = std::string(std::isfinite(l.lower) ? fmt::format("≥ {:g}", l.lower) : "") +
                                  (std::isfinite(l.lower) && std::isfinite(l.upper) ? ", " : "") +
                                  (std::isfinite(l.upper) ? fmt::format("≤ {:g}", l.upper) : "");
        md_limits += fmt::format("| `{}` | {} {} | {} / {} | {} | {} | {} |\n", l.metric, bound, l.unit, k, n, probability,
                                 interval, l.reason.empty() ? "–" : l.reason);
    }
    j["limits"] = limits;

    Json keys = Json::object();
    std::string md_keys;
    for (const auto& [k, col] : columns) {
        if (col.values.empty()) {
            keys[k] = {{"cases", 0}, {"missing", col.missing}};
            continue;
        }
        const stats::Summary s = stats::summarise(col.values);
        keys[k] = {{"cases", s.n},          {"missing", col.missing}, {"mean", s.mean}, {"sd", s.sd}, {"min", s.min},
                   {"q05", s.q05},          {"q50", s.q50},          {"q95", s.q95},   {"max", s.max}};
        md_keys += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} |\n", k, s.n, cell(s.mean), cell(s.sd),
                               cell(s.q05), cell(s.q50), cell(s.q95), cell(s.max));
    }
    j["keys"] = keys;

    Json spearman = Json::object();
    for (std::size_t i = 0; i < mc.vary.size(); ++i) {
        Json row = Json::object();
        for (const auto& [k, col] : columns)
            row[k] = col.values.size() >= 2 ? number(stats::spearman(col.draws[i], col.values)) : Json(nullptr);
        spearman[mc.vary[i].path] = row;
    }
    j["spearman"] = spearman;

    // The rank correlations of the limits' keys (or, without limits, of
    // every key) in the Markdown: what drives the scatter that matters.
    std::vector<std::string> shown;
    for (const StudyLimit& l : mc.limits)
        if (std::find(shown.begin(), shown.end(), l.metric) == shown.end()) shown.push_back(l.metric);
    if (shown.empty())
        for (const auto& [k, col] : columns) shown.push_back(k);

    std::string md = fmt::format("# Monte Carlo statistics: {}\n\n{} samples ({} sampling, seed {}): {} ran, {} failed.\n\n",
                                 study.file, mc.samples, mc.sampling, mc.seed, ran, failed);
    md += "## Varied\n\n| path | distribution | parameters | sample mean | sample sd |\n|---|---|---|---|---|\n";
    for (const Json& v : varied)
        md += fmt::format("| `{}` | {} | {} | {} {} | {} {} |\n", v["path"].get<std::string>(), v["distribution"].get<std::string>(),
                          v["parameters"].get<std::string>(), cell(v["sample_mean"].get<double>()), v["unit"].get<std::string>(),
                          cell(v["sample_sd"].get<double>()), v["unit"].get<std::string>());
    if (!mc.limits.empty())
        md += "\n## Limits\n\nExceedance probability k/n over the cases that ran, with Wilson's 95 % interval.\n\n"
              "| key | limit | exceeded | probability | 95 % interval | reason |\n|---|---|---|---|---|---|\n" +
              md_limits;
    md += "\n## Rank correlations (Spearman)\n\n| key |";
    for (const MonteCarloVary& v : mc.vary) md += fmt::format(" `{}` |", v.path);
    md += "\n|---|";
    for (std::size_t i = 0; i < mc.vary.size(); ++i) md += "---|";
    md += "\n";
    for (const std::string& k : shown) {
        md += fmt::format("| `{}` |", k);
        for (const MonteCarloVary& v : mc.vary) {
            const Json& r = spearman[v.path][k];
            md += " " + (r.is_number() ? fmt::format("{:+.3f}", r.get<double>()) : std::string("–")) + " |";
        }
        md += "\n";
    }
    md += "\n## Summary keys\n\n| key | cases | mean | sd | 5 % | 50 % | 95 % | max |\n|---|---|---|---|---|---|---|---|\n" +
          md_keys;

    writeFileAtomic((fs::path(out) / "statistics.json").string(), j.dump(2) + "\n");
    writeFileAtomic((fs::path(out) / "statistics.md").string(), md);
}

}  // namespace catapult
