// The optimiser on launches (study/optimization_file.h, study/run_metrics.h,
// study/optimize.h): the study file and its bad input (file, line,
// variable), the metrics' interpolation, the finite-difference gradient of a
// pitch-rate metric against a finer one, identifiability (targets made by
// the model at known orifices and angle, recovered from 30 % away), an
// active constraint respected at the optimum, and an infeasible study. All on
// the reduced model with short runs.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/errors.h"
#include "model/reader.h"
#include "study/launch.h"
#include "study/optimization_file.h"
#include "study/optimize.h"
#include "study/run_metrics.h"
#include "tests/scratch_files.h"

namespace catapult {
namespace {

namespace fs = std::filesystem;

const std::string& kModel = test_files::kDefaultModelPath;

fs::path scratch(const std::string& name) { return test_files::scratch("optimize", name); }
using test_files::readFile;

// An optimisation file with `body` below <optimization model=... fidelity="reduced" verify=...>.
std::string studyFile(const std::string& name, const std::string& body, const std::string& verify = "none") {
    const std::string path = scratch(name + ".xml").string();
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<optimization model=\"" << kModel
                        << "\" fidelity=\"reduced\" verify=\"" << verify << "\">\n" << body << "</optimization>\n";
    return path;
}


// A short reduced launch with overrides.
LaunchResult launch(const std::vector<std::string>& overrides) {
    std::vector<std::string> all{"simulation@fidelity=reduced"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    return runLaunch(loadModel(kModel, all));
}

void expectInputError(const std::string& file, int line, const std::string& fragment) {
    try {
        readOptimization(file);
        ADD_FAILURE() << "no InputError; expected one with '" << fragment << "'";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file, file);
        EXPECT_EQ(e.line, line) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

const char* kVariables = R"(  <variable path="gear[nose]/oleo@orifice_area" lower="1.5e-4 m^2" upper="6e-4 m^2" start="3e-4 m^2" scale="1e-4 m^2"/>
  <variable path="launch_bar@angle" lower="30 deg" upper="50 deg" start="35 deg"/>
)";

TEST(OptimizationFile, TheReadyStudyReadsInSI) {
    const OptimizationStudy s = readOptimization(std::string(CATAPULT_SOURCE_DIR) + "/data/studies/pitch_rate.xml");
    ASSERT_EQ(s.variables.size(), 3u);
    EXPECT_EQ(s.variables[0].path, "gear[nose]/oleo@orifice_area");
    EXPECT_DOUBLE_EQ(s.variables[0].lower, 1.5e-4);
    EXPECT_DOUBLE_EQ(s.variables[0].scale, 1e-4);
    EXPECT_NEAR(s.variables[2].start, 35 * M_PI / 180, 1e-12);
    EXPECT_NEAR(s.variables[2].scale, 5 * M_PI / 180, 1e-12);
    ASSERT_EQ(s.objective.size(), 1u);
    EXPECT_EQ(s.objective[0].metrics[0].event, "stroke_end");
    EXPECT_DOUBLE_EQ(s.objective[0].metrics[0].at, 0.3);
    EXPECT_DOUBLE_EQ(s.objective[0].values[0], 12.0);  // deg/s, the metric's unit
    ASSERT_EQ(s.constraints.size(), 1u);
    EXPECT_DOUBLE_EQ(s.constraints[0].upper, 360e3);
    EXPECT_DOUBLE_EQ(s.constraints[0].scale, 360e3);  // the bound's magnitude
    EXPECT_EQ(s.settings.scheme, DifferenceScheme::Central);
    EXPECT_EQ(s.overrides, std::vector<std::string>{"simulation@t_end=3.2 s"});
}

TEST(OptimizationFile, BadInputNamesFileLineAndVariable) {
    const std::string objective = "  <objective><minimize metric=\"max_nlg_force_N\" scale=\"100 kN\"/></objective>\n";
    expectInputError(studyFile("lower_above_upper",
                               "  <variable path=\"launch_bar@angle\" lower=\"45 deg\" upper=\"40 deg\"/>\n" + objective),
                     3, "variable 'launch_bar@angle': lower 45 deg is not below upper 40 deg");
    expectInputError(studyFile("start_outside",
                               "  <variable path=\"launch_bar@angle\" lower=\"35 deg\" upper=\"40 deg\" start=\"45 deg\"/>\n" + objective),
                     3, "start 45 deg is outside its bounds");
    expectInputError(studyFile("not_a_number", "  <variable path=\"simulation@fidelity\" lower=\"0\" upper=\"1\"/>\n" + objective),
                     3, "variable 'simulation@fidelity' is not a number");
    expectInputError(studyFile("unknown_path", "  <variable path=\"gear[nose]/oleo@orifice_aera\" lower=\"0\" upper=\"1\"/>\n" + objective),
                     3, "orifice_area");
    expectInputError(studyFile("wrong_unit", "  <variable path=\"launch_bar@angle\" lower=\"30 m\" upper=\"40 deg\"/>\n" + objective),
                     3, "variable 'launch_bar@angle' attribute 'lower'");
    expectInputError(studyFile("past_the_end",
                               std::string(kVariables) + "  <set path=\"simulation@t_end\" value=\"1 s\"/>\n"
                               "  <objective><target series=\"pitch_rate_dps\" event=\"start\" at=\"2 s\" value=\"5 deg/s\" tolerance=\"1 deg/s\"/></objective>\n"),
                     6, "past the end of the run");
    expectInputError(studyFile("unknown_metric", std::string(kVariables) +
                               "  <objective><minimize metric=\"max_nose_force_N\" scale=\"1 kN\"/></objective>\n"),
                     5, "max_nlg_force_N");
    expectInputError(studyFile("no_variable", objective), 2, "has no <variable>");
    expectInputError(studyFile("constraint_without_bounds", std::string(kVariables) + objective +
                               "  <constraint metric=\"max_nlg_force_N\"/>\n"),
                     6, "needs lower, upper or both");
    expectInputError(studyFile("bad_scheme", std::string(kVariables) + objective + "  <finite_differences scheme=\"backward\"/>\n"),
                     6, "scheme 'backward'");
}

TEST(OptimizationFile, AWindowAfterAnEventTheStartNeverReachesIsBadInput) {
    // Lift-off happens after 3 s; the run ends at 2 s: only the start's run can tell.
    const std::string file = studyFile("never_reached", std::string(kVariables) +
                                       "  <set path=\"simulation@t_end\" value=\"2 s\"/>\n"
                                       "  <objective><target series=\"pitch_rate_dps\" event=\"liftoff\" at=\"0.1 s\" value=\"5 deg/s\" tolerance=\"1 deg/s\"/></objective>\n");
    const OptimizationStudy s = readOptimization(file);
    OptimizeOptions o;
    o.out = scratch("never_reached_out").string();
    try {
        runOptimization(s, o);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, 6) << e.what();
        EXPECT_NE(std::string(e.what()).find("no liftoff event"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(fs::path(o.out) / "result.json"));
}

TEST(RunMetrics, TheSeriesInterpolantIsExactForAQuadraticOnUnevenRows) {
    // The three-point slopes are exact for a quadratic, so is the cubic
    // Hermite between rows (to round-off).
    TimeSeries ts;
    ts.columns = {"t_s", "q_m"};
    const auto q = [](double t) { return 2.0 - 3.0 * t + 5.0 * t * t; };
    for (double t : {0.0, 0.1, 0.25, 0.3, 0.5, 0.8}) ts.rows.push_back({t, q(t)});
    for (double t : {0.0, 0.03, 0.17, 0.26, 0.44, 0.61, 0.8}) {
        const std::optional<double> v = seriesAt(ts, "q_m", t);
        ASSERT_TRUE(v);
        if (t > 0.1 && t < 0.5) {  // the end intervals use one-sided slopes
            EXPECT_NEAR(*v, q(t), 1e-12) << "t = " << t;
        }
    }
    EXPECT_FALSE(seriesAt(ts, "q_m", 0.81));
}

TEST(RunMetrics, EveryListedKeyIsInARun) {
    // The study file's lists of summary keys and columns against a run: they
    // must not name what the launch does not write.
    const LaunchResult r = launch({"simulation@t_end=0.5 s"});
    for (const std::string& key : optimizableSummaryKeys()) EXPECT_TRUE(r.summary.count(key)) << key;
    for (const std::string& column : optimizableSeriesColumns()) EXPECT_NO_THROW(r.series.index(column)) << column;
    EXPECT_EQ(metricUnit("pitch_rate_dps"), "deg/s");
    EXPECT_EQ(metricUnit("max_nlg_force_N"), "N");
    EXPECT_EQ(metricUnit("ax_mps2"), "m/s^2");
    EXPECT_EQ(metricUnit("energy_residual"), "");
}

// The pitch rate 0.3 s after the stroke's end, the ready study's metric.
double pitchRateAfterStroke(const std::vector<std::string>& overrides) {
    std::vector<std::string> all{"simulation@t_end=3.2 s", "simulation@accuracy=1e-7"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    const LaunchResult r = launch(all);
    Metric m;
    m.key = "pitch_rate_dps";
    m.series = true;
    m.event = "stroke_end";
    m.at = 0.3;
    std::string why;
    const std::optional<double> v = metricValue(r, m, why);
    EXPECT_TRUE(v) << why;
    return v.value_or(0);
}

TEST(OptimizeGradient, TheFiniteDifferenceGradientAgreesWithAFinerOne) {
    // Central differences at the ready study's step (1e-2 of each scale) and
    // at a quarter of it: a smooth metric (the stroke's end located by its
    // witness function, the rate interpolated at the exact time, the
    // integrator at 1e-7) gives the same slope; a metric that jumped with
    // the output rows or the integrator's steps would not.
    struct Variable {
        std::string path, unit;
        double value, scale;
    };
    const std::vector<Variable> vars{{"gear[nose]/oleo@orifice_area", "m^2", 3e-4, 1e-4},
                                     {"gear[nose]/oleo@return_area_extension", "m^2", 1.2e-4, 0.5e-4},
                                     {"launch_bar@angle", "deg", 35, 5}};
    for (const Variable& v : vars) {
        const auto slope = [&](double h) {
            const auto at = [&](double x) { return pitchRateAfterStroke({fmt::format("{}={:.17g} {}", v.path, x, v.unit)}); };
            return (at(v.value + h) - at(v.value - h)) / (2 * h);
        };
        const double coarse = slope(1e-2 * v.scale), fine = slope(0.25e-2 * v.scale);
        // 2 %: the two differ by the O(h²) truncation (tiny) and the
        // integrator's error over the step (accuracy 1e-7 of rates of 10 deg/s).
        EXPECT_NEAR(coarse, fine, 0.02 * std::abs(fine)) << v.path << ": " << coarse << " vs " << fine;
        // Measured 0.5 to 2.6 deg/s per scale: a tenth of the smallest says the metric depends on each.
        EXPECT_GT(std::abs(fine) * v.scale, 0.05) << v.path << ": the metric must depend on it";
    }
}

// Writes `values` of series metrics at times after the release into
// <profile> points.
std::string profile(const std::string& series, const std::vector<double>& times, const std::vector<double>& values,
                    const std::string& unit, const std::string& tolerance) {
    std::string out = fmt::format("    <profile series=\"{}\" event=\"release\" tolerance=\"{}\">\n", series, tolerance);
    for (std::size_t k = 0; k < times.size(); ++k)
        out += fmt::format("      <point at=\"{:.17g} s\" value=\"{:.17g} {}\"/>\n", times[k], values[k], unit);
    return out + "    </profile>\n";
}

TEST(OptimizeLaunch, TargetsMadeByTheModelAreRecoveredFromThirtyPercentAway) {
    // The truth: orifice 3e-4 m², extension return orifice 1.2e-4 m², bar
    // 45 deg. Its nose strut stroke and pitch rate over 0.6 s after the
    // release are the targets; the optimiser starts 30 % away on each.
    const std::vector<std::string> truth{"simulation@t_end=1.0 s", "gear[nose]/oleo@orifice_area=3e-4 m^2",
                                         "gear[nose]/oleo@return_area_extension=1.2e-4 m^2", "launch_bar@angle=45 deg"};
    std::vector<std::string> at_truth = truth;
    at_truth.push_back("simulation@accuracy=1e-7");  // as the optimiser runs it
    const LaunchResult r = launch(at_truth);
    std::vector<double> times, stroke, rate;
    std::string why;
    for (int k = 1; k <= 12; ++k) {
        times.push_back(0.05 * k);
        Metric m;
        m.series = true;
        m.event = "release";
        m.at = times.back();
        m.key = "nlg_stroke_m";
        stroke.push_back(metricValue(r, m, why).value());
        m.key = "pitch_rate_dps";
        rate.push_back(metricValue(r, m, why).value());
    }
    const std::string file = studyFile(
        "identify",
        "  <set path=\"simulation@t_end\" value=\"1.0 s\"/>\n"
        "  <variable path=\"gear[nose]/oleo@orifice_area\" lower=\"1e-4 m^2\" upper=\"6e-4 m^2\" start=\"3.9e-4 m^2\" scale=\"1e-4 m^2\"/>\n"
        "  <variable path=\"gear[nose]/oleo@return_area_extension\" lower=\"0.4e-4 m^2\" upper=\"3e-4 m^2\" start=\"0.84e-4 m^2\" scale=\"0.5e-4 m^2\"/>\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"50 deg\" start=\"31.5 deg\" scale=\"5 deg\"/>\n"
        "  <objective>\n" +
            profile("nlg_stroke_m", times, stroke, "m", "1 mm") + profile("pitch_rate_dps", times, rate, "deg/s", "0.1 deg/s") +
            "  </objective>\n"
            "  <ipopt max_iterations=\"40\"/>\n");  // the study defaults otherwise
    OptimizeOptions o;
    o.out = scratch("identify_out").string();
    o.jobs = 2;
    fs::create_directories(o.out + "/verify");  // an earlier optimisation's, to be cleared
    const OptimizeResult res = runOptimization(readOptimization(file), o);
    EXPECT_TRUE(res.nlp.success) << res.nlp.status_name << ": " << res.nlp.status_message;
    ASSERT_EQ(res.nlp.x.size(), 3u);
    const std::vector<double> expected{3e-4, 1.2e-4, 45 * M_PI / 180};
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(res.nlp.x[i], expected[i], 0.02 * expected[i]) << "variable " << i;  // the issue's 2 %
    std::printf("identify: %d launches, %d iterations, %.1f s; x = %.5g m^2, %.5g m^2, %.4f deg\n", res.nlp.evaluations,
                res.nlp.iterations, res.nlp.wall_time, res.nlp.x[0], res.nlp.x[1], res.nlp.x[2] * 180 / M_PI);

    // The folder: a history row per launch, the result, the optimum's model
    // with its comments.
    const std::string history = readFile(o.out + "/history.csv");
    EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), res.nlp.evaluations + 1);
    const nlohmann::json j = nlohmann::json::parse(readFile(o.out + "/result.json"));
    EXPECT_EQ(j["status"], res.nlp.status_name);
    EXPECT_EQ(j["evaluations"], res.nlp.evaluations);
    const std::string optimum = readFile(o.out + "/optimum.xml");
    EXPECT_NE(optimum.find("<!--"), std::string::npos);
    const ModelDocument doc = ModelDocument::load(o.out + "/optimum.xml");
    // Written with 17 significant digits: read back to round-off.
    EXPECT_NEAR(loadModel(o.out + "/optimum.xml").launch_bar.angle, res.nlp.x[2], 1e-12);
    EXPECT_FALSE(fs::exists(o.out + "/verify"));  // verify="none": and the earlier one is gone
}

TEST(OptimizeLaunch, AnActiveConstraintIsRespectedAtTheOptimum) {
    // Maximise the pitch rate 0.3 s after the stroke over the bar angle in
    // [30, 33] deg with the nose gear's peak force at most 310 kN: between 30
    // and 33 deg the rate grows with the angle (13.7 to 15.4 deg/s) and so does
    // the force (285 to 334 kN), so the limit binds, near 31.6 deg.
    const std::string file = studyFile(
        "active",
        "  <set path=\"simulation@t_end\" value=\"3.2 s\"/>\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"33 deg\" start=\"30.5 deg\" scale=\"2 deg\"/>\n"
        "  <objective><maximize series=\"pitch_rate_dps\" event=\"stroke_end\" at=\"0.3 s\" scale=\"1 deg/s\"/></objective>\n"
        "  <constraint metric=\"max_nlg_force_N\" upper=\"310 kN\"/>\n",
        "reduced");
    OptimizeOptions o;
    o.out = scratch("active_out").string();
    o.jobs = 2;
    const OptimizeResult res = runOptimization(readOptimization(file), o);
    EXPECT_TRUE(res.nlp.success) << res.nlp.status_name;
    const nlohmann::json j = nlohmann::json::parse(readFile(o.out + "/result.json"));
    const double force = j["constraints"][0]["value"];
    EXPECT_LE(force, 310e3 * (1 + 1e-4)) << "the study's constraint tolerance, 1e-4 of the limit";
    EXPECT_GE(force, 310e3 * 0.999) << "the limit binds (result.json calls it active within 1e-3 of it)";
    // 301 kN at 31 deg, 317 kN at 32 deg: 310 kN in between.
    const double angle = j["variables"][0]["optimum"];
    EXPECT_GT(angle, 31.0);
    EXPECT_LT(angle, 32.0);
    EXPECT_TRUE(j["constraints"][0]["active"].get<bool>());
    EXPECT_TRUE(res.verified);  // verify="reduced"
    EXPECT_TRUE(fs::exists(o.out + "/verify/summary.json"));
}

TEST(OptimizeLaunch, AnInfeasibleStudySaysSo) {
    // No bar angle keeps the nose gear's peak under 50 kN: the static load alone is 29 kN and the holdback's pull adds more.
    const std::string file = studyFile(
        "infeasible",
        "  <set path=\"simulation@t_end\" value=\"1.0 s\"/>\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"40 deg\" start=\"35 deg\" scale=\"2 deg\"/>\n"
        "  <objective><minimize metric=\"max_nlg_stroke_m\" scale=\"0.1 m\"/></objective>\n"
        "  <constraint metric=\"max_nlg_force_N\" upper=\"50 kN\"/>\n");
    OptimizeOptions o;
    o.out = scratch("infeasible_out").string();
    o.jobs = 2;
    const OptimizeResult res = runOptimization(readOptimization(file), o);
    EXPECT_FALSE(res.nlp.success);
    EXPECT_TRUE(res.nlp.infeasible) << res.nlp.status_name;
    EXPECT_EQ(res.nlp.status_name, "Infeasible_Problem_Detected");
    const nlohmann::json j = nlohmann::json::parse(readFile(o.out + "/result.json"));
    EXPECT_EQ(j["status"], "Infeasible_Problem_Detected");
    EXPECT_FALSE(j["success"].get<bool>());
}

}  // namespace
}  // namespace catapult
