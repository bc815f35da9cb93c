// CLI: the commands, their exit statuses and their error messages.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/model_input_errors.h"
#include "subsystems/fe/simd_target.h"
#include "tests/scratch_files.h"

namespace {

namespace fs = std::filesystem;

const std::string& kModel = catapult::test_files::kDefaultModelPath;

struct Result {
    int status;
    std::string output;  // stdout and stderr together
};

// A shell command's exit status (−1 if it did not start or exit) and its
// standard output.
Result shell(const std::string& cmd) {
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
    const int rc = p ? pclose(p) : -1;
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

// The program with these arguments; env: "NAME=VALUE" settings before it.
Result run(const std::string& args, const std::string& env = "") {
    return shell((env.empty() ? "" : "env " + env + " ") + std::string(CATAPULT_BINARY) + " " + args + " 2>&1");
}

// The exit status a shell command echoes on its last line (−1 if none).
int echoedStatus(const std::string& cmd) {
    const std::string out = shell(cmd).output;
    return out.empty() ? -1 : std::stoi(out);
}



fs::path scratch(const std::string& name) { return catapult::test_files::scratch("cli", name); }
using catapult::test_files::readFile;

// A study of 30 short reduced cases (the launch bar angle from 30°).
std::string thirtyCaseStudy(const std::string& name) {
    const std::string study = scratch(name).string();
    std::ofstream f(study);
    f << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<study model=\"" << kModel << "\" fidelity=\"reduced\">\n";
    for (int i = 0; i < 30; ++i)
        f << "  <case name=\"c" << i << "\"><set path=\"launch_bar@angle\" value=\"" << 30 + 0.5 * i << " deg\"/></case>\n";
    f << "</study>\n";
    return study;
}

// The default model without its tyres' calibration rows, written once: its
// tyres on their analytic curves, which --set can soften.
std::string uncalibratedModel() {
    const std::string path = scratch("uncalibrated.xml").string();
    if (!fs::exists(path)) std::ofstream(path) << catapult::test_models::uncalibratedText();
    return path;
}

// The default model with one line replaced; returns the file and the line number.
std::pair<std::string, int> badModel(const std::string& name, const std::string& find, const std::string& replace) {
    std::string text = readFile(kModel);
    const auto pos = text.find(find);
    EXPECT_NE(pos, std::string::npos) << find;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    text.replace(pos, find.size(), replace);
    const std::string path = scratch(name + ".xml").string();
    std::ofstream(path) << text;
    return {path, line};
}

void expectInputError(const std::string& name, const std::string& find, const std::string& replace,
                      const std::string& mention) {
    const auto [path, line] = badModel(name, find, replace);
    const Result r = run("check " + path);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(path + ":" + std::to_string(line)), std::string::npos)
        << "expected " << path << ":" << line << " in: " << r.output;
    EXPECT_NE(r.output.find(mention), std::string::npos) << r.output;
}

TEST(Cli, CheckDescribesTheDefaultModel) {
    const Result r = run("check " + kModel);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("nose"), std::string::npos);
}

TEST(Cli, MalformedXmlIsRejectedWithFileAndLine) {
    expectInputError("malformed", "<launch_bar angle=\"35 deg\"", "<launch_bar angle=\"35 deg", "error");
}

TEST(Cli, UnknownElementIsRejected) {
    expectInputError("unknown_element", "<deck wind_over_deck", "<dekc wind_over_deck", "dekc");
}

TEST(Cli, MisspelledAttributeIsRejectedWithAHint) {
    expectInputError("misspelled", "orifice_area=\"3.0e-4 m^2\"", "orifice_aera=\"3.0e-4 m^2\"", "orifice_area");
}

TEST(Cli, WrongUnitIsRejected) {
    expectInputError("wrong_unit", "<launch_bar angle=\"35 deg\"", "<launch_bar angle=\"35 kg\"", "angle");
}

TEST(Cli, OutOfRangeIsRejected) {
    expectInputError("out_of_range", "orifice_area=\"3.0e-4 m^2\"", "orifice_area=\"-3.0e-4 m^2\"", "orifice_area");
}

// The FE pin's bad input: exit 2 at the attribute's line, naming it; a run
// writes nothing.
TEST(Cli, BadBreakingPinIsRejected) {
    expectInputError("pin_wide_neck", "neck_diameter=\"20 mm\"", "neck_diameter=\"40 mm\"",
                     "neck_diameter = 0.04 m is not < bar_diameter (0.032 m)");
    expectInputError("pin_coarse", "along_neck=\"8\"", "along_neck=\"1\"", "along_neck");
    expectInputError("pin_yield", "yield=\"450 MPa\" ultimate=\"585 MPa\"", "yield=\"600 MPa\" ultimate=\"585 MPa\"",
                     "ultimate must be >= yield");
    const fs::path dir = scratch("pin_bad_run");
    const Result r = run("run " + kModel + " --quiet --out " + dir.string() +
                         " --set holdback/release_element@fracture_strain=1.5");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("fracture_strain"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir));
}

// catapult sweep: a malformed study is exit 2 with file and line before
// anything runs; a sweep with a failing case finishes the others and exits 1;
// check describes a study.
TEST(Cli, SweepExitStatus) {
    const std::string bad = scratch("bad_study.xml").string();
    std::ofstream(bad) << "<study model=\"" << kModel << "\">\n  <case name=\"a\">\n    <set path=\"launch_bar@angle\" value=\"40 kg\"/>\n  </case>\n</study>\n";
    const fs::path none = scratch("bad_sweep");
    Result r = run("sweep " + bad + " --quiet --out " + none.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(bad + ":3:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("case 'a'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(none));

    // Malformed XML: the parser's line.
    const std::string broken = scratch("broken_study.xml").string();
    std::ofstream(broken) << "<study model=\"" << kModel << "\">\n  <case name=\"a\">\n</study>\n";
    r = run("sweep " + broken + " --quiet --out " + none.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(broken + ":"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(none));

    const std::string mixed = scratch("mixed_study.xml").string();
    std::ofstream(mixed) << "<study model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                         << "  <set path=\"simulation@t_end\" value=\"0.2 s\"/>\n"
                         << "  <case name=\"ok\"><set path=\"launch_bar@angle\" value=\"40 deg\"/></case>\n"
                         << "  <case name=\"steep\"><set path=\"launch_bar@pivot_z\" value=\"0.1 m\"/>"
                            "<set path=\"launch_bar@angle\" value=\"55 deg\"/></case>\n</study>\n";
    const fs::path out = scratch("mixed_sweep");
    r = run("sweep " + mixed + " --quiet --jobs 2 --out " + out.string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(fs::exists(out / "cases" / "ok" / "summary.json"));
    EXPECT_TRUE(fs::exists(out / "cases" / "steep" / "failed.json"));
    EXPECT_TRUE(fs::exists(out / "summary.csv"));

    r = run("check " + mixed);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("2 cases"), std::string::npos) << r.output;
}

#ifdef CATAPULT_TEST_MPIEXEC
// The same sweep on two MPI ranks and on two threads: the same summary.csv
// but for the wall times (as root mpirun needs --allow-run-as-root; two
// ranks on a machine with fewer slots, --oversubscribe).
TEST(Cli, OptimizeExitStatus) {
    // Malformed: a start outside its bounds, named by file, line and variable; nothing written.
    const std::string bad = scratch("bad_optimization.xml").string();
    std::ofstream(bad) << "<optimization model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                       << "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"40 deg\" start=\"45 deg\"/>\n"
                       << "  <objective><minimize metric=\"max_nlg_force_N\" scale=\"100 kN\"/></objective>\n</optimization>\n";
    const fs::path none = scratch("bad_optimization_out");
    Result r = run("optimize " + bad + " --quiet --out " + none.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(bad + ":2:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("variable 'launch_bar@angle'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(none));
    r = run("check " + bad);
    EXPECT_EQ(r.status, 2) << r.output;

    // Infeasible: no angle keeps the nose gear under 50 kN; Ipopt's status on
    // stderr, exit 1, result.json written.
    const std::string infeasible = scratch("infeasible_optimization.xml").string();
    std::ofstream(infeasible) << "<optimization model=\"" << kModel << "\" fidelity=\"reduced\" verify=\"none\">\n"
                              << "  <set path=\"simulation@t_end\" value=\"0.6 s\"/>\n"
                              << "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"40 deg\" start=\"35 deg\" scale=\"2 deg\"/>\n"
                              << "  <objective><minimize metric=\"max_nlg_stroke_m\" scale=\"0.1 m\"/></objective>\n"
                              << "  <constraint metric=\"max_nlg_force_N\" upper=\"50 kN\"/>\n</optimization>\n";
    r = run("check " + infeasible);
    EXPECT_EQ(r.status, 0) << r.output;
    const fs::path out = scratch("infeasible_optimization_out");
    r = run("optimize " + infeasible + " --quiet --jobs 2 --out " + out.string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("Infeasible_Problem_Detected"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out / "result.json"));
    EXPECT_TRUE(fs::exists(out / "history.csv"));
    EXPECT_TRUE(fs::exists(out / "optimum.xml"));
}

TEST(Cli, MpiSweepWritesWhatTheThreadedOneDoes) {
    const std::string study = scratch("mpi_study.xml").string();
    std::ofstream(study) << "<study model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                         << "  <set path=\"simulation@t_end\" value=\"0.4 s\"/>\n"
                         << "  <case name=\"bar35\"><set path=\"launch_bar@angle\" value=\"35 deg\"/></case>\n"
                         << "  <case name=\"bar45\"><set path=\"launch_bar@angle\" value=\"45 deg\"/></case>\n"
                         << "  <case name=\"eps028\"><set path=\"holdback/release_element@fracture_strain\" value=\"0.28\"/></case>\n"
                         << "</study>\n";
    const fs::path mpi = scratch("mpi_sweep"), threads = scratch("threaded_sweep");
    const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
    // popen's shell runs the launcher; its output comes back as run()'s does.
    // Three 0.4 s cases take a second or two: 120 s means the ranks are stuck
    // (as when every rank took itself for rank 0 and waited for the others).
    const Result m = shell("timeout 120 " + std::string(CATAPULT_TEST_MPIEXEC) + " -np 2 --oversubscribe" + root + " " +
                           CATAPULT_BINARY + " sweep " + study + " --quiet --out " + mpi.string() + " 2>&1");
    ASSERT_EQ(m.status, 0) << m.output;
    ASSERT_EQ(run("sweep " + study + " --quiet --jobs 2 --out " + threads.string()).status, 0);
    // Column by column, leaving out the wall times.
    auto table = [](const std::string& path) {
        std::vector<std::vector<std::string>> rows;
        std::ifstream f(path);
        std::string line;
        while (std::getline(f, line)) {
            std::vector<std::string> cells;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) cells.push_back(cell);
            rows.push_back(cells);
        }
        std::vector<std::size_t> wall;
        for (std::size_t i = 0; !rows.empty() && i < rows[0].size(); ++i)
            if (rows[0][i].find("wall_time") != std::string::npos) wall.push_back(i);
        for (auto& r : rows)
            for (auto it = wall.rbegin(); it != wall.rend(); ++it)
                if (*it < r.size()) r.erase(r.begin() + static_cast<long>(*it));
        return rows;
    };
    const auto a = table((mpi / "summary.csv").string()), b = table((threads / "summary.csv").string());
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a, b);
    for (const char* c : {"bar35", "bar45", "eps028"}) EXPECT_TRUE(fs::exists(mpi / "cases" / c / "summary.json")) << c;
}

// A sweep over MPI ranks signalled mid-run keeps its finished cases, leaves
// no half-written case, says so and resumes: signalled as a batch system
// signals a job (every rank: exit 143) and as a user signals mpirun (which
// passes SIGTERM on to the ranks a second later and kills them a second
// after that: the ranks end within that second, exit status mpirun's own).
TEST(Cli, MpiSweepSignalledMidRunKeepsItsFinishedCasesAndResumes) {
    const std::string study = thirtyCaseStudy("mpi_many_cases.xml");
    const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
    const std::string launcher = std::string(CATAPULT_TEST_MPIEXEC) + " -np 2 --oversubscribe" + root + " ";
    const auto rows = [](const fs::path& csv) {
        std::istringstream in(readFile(csv.string()));
        std::string line;
        int n = -1, ok = 0;
        while (std::getline(in, line)) n += line.empty() ? 0 : 1, ok += line.find(",ok,") != std::string::npos;
        return std::make_pair(n, ok);
    };
    // `kill` names what is signalled once summary.csv holds three cases;
    // the output and the exit status come back, the latter on the last line.
    const auto signalled = [&](const fs::path& out, const std::string& kill) {
        const std::string cmd = "timeout 120 " + launcher + CATAPULT_BINARY + " sweep " + study + " --quiet --out " +
                                out.string() + " > " + out.string() + ".log 2>&1 & pid=$!; n=0; while [ \"$(cat '" +
                                (out / "summary.csv").string() + "' 2> /dev/null | wc -l)\" -lt 4 ] && [ $n -lt 3000 ]; do " +
                                "sleep 0.02; n=$((n + 1)); done; " + kill + "; wait $pid; echo $?";
        const int status = echoedStatus(cmd);
        return std::make_pair(status, readFile(out.string() + ".log"));
    };
    for (const bool through_mpirun : {false, true}) {
        const fs::path out = scratch(through_mpirun ? "mpi_signalled_mpirun" : "mpi_signalled_ranks");
        const auto [status, output] = signalled(
            out, through_mpirun ? std::string("kill -TERM $pid")
                                : "pkill -TERM -f '^" + std::string(CATAPULT_BINARY) + " sweep " + study + "'");
        if (through_mpirun)
            EXPECT_NE(status, 0) << output;
        else
            EXPECT_EQ(status, 143) << output;
        EXPECT_NE(output.find("interrupted by SIGTERM; the finished cases are in " + out.string() + "/summary.csv"),
                  std::string::npos)
            << output;
        int recorded = 0;
        for (const auto& e : fs::directory_iterator(out / "cases")) {
            EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
            EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << e.path() << ": a recorded case is a finished one";
            ++recorded;
        }
        EXPECT_GE(recorded, 3);
        EXPECT_LT(recorded, 30) << "the signal came before the sweep's end";
        EXPECT_EQ(rows(out / "summary.csv").first, recorded);
        const std::string cmd = "timeout 120 " + launcher + CATAPULT_BINARY + " sweep " + study + " --quiet --resume --out " +
                                out.string() + " > /dev/null 2>&1";
        EXPECT_EQ(std::system(cmd.c_str()), 0);
        EXPECT_EQ(rows(out / "summary.csv"), std::make_pair(30, 30));
    }
}
#endif

TEST(Cli, MissingGearIsRejected) {
    const auto [path, line] = badModel("missing_gear", "<gear name=\"main_right\"", "<gear name=\"main_left\"");
    const Result r = run("check " + path);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(path + ":"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("main_right"), std::string::npos) << r.output;
}

TEST(Cli, GetPrintsValueWithUnit) {
    const Result r = run("get " + kModel + " gear[nose]/oleo@orifice_area");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("3.0e-4 m^2"), std::string::npos) << r.output;
}

TEST(Cli, SetKeepsCommentsAndLayout) {
    const std::string out = scratch("edited.xml").string();
    const Result r = run("set " + kModel + " launch_bar@angle=45deg -o " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    std::string original = readFile(kModel), edited = readFile(out);
    const auto pos = original.find("angle=\"35 deg\"");
    original.replace(pos, std::string("angle=\"35 deg\"").size(), "angle=\"45deg\"");
    EXPECT_EQ(edited, original);
    EXPECT_NE(run("get " + out + " launch_bar@angle").output.find("45"), std::string::npos);
}

TEST(Cli, BadOverrideWritesNothing) {
    const fs::path dir = scratch("no_run");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + dir.string() + " --set launch_bar@angle=45kg");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir));
}

// The rows of a run folder's timeseries.csv (header excluded) and the last row's time.
struct Rows {
    int count = 0;
    double last_t = -1;
};
Rows timeseriesRows(const fs::path& dir) {
    std::istringstream in(readFile((dir / "timeseries.csv").string()));
    std::string line;
    Rows r;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        ++r.count;
        r.last_t = std::stod(line.substr(0, line.find(',')));
    }
    return r;
}

// The program with these arguments sent SIGTERM after `seconds`: its exit
// status (−1 if it could not be started).
int statusWhenSignalled(const std::string& args, double seconds) {
    return echoedStatus(std::string(CATAPULT_BINARY) + " " + args + " > /dev/null 2>&1 & pid=$!; sleep " +
                        std::to_string(seconds) + "; kill -TERM $pid; wait $pid; echo $?");
}

// No file of the folder is a temporary left half-written.
void expectNoTemporaries(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Cli, RunThatGoesWrongExitsOneNamingComponentAndTimeAndKeepsItsRows) {
    // Nose tyres a thirteenth as stiff hold the hook-up but are pressed down to
    // their rims by the launch bar's pull after release (on the analytic
    // curve: the default model without its calibration rows).
    const fs::path dir = scratch("run_failed");
    const Result r = run("run " + uncalibratedModel() + " --fidelity reduced --quiet --out " + dir.string() +
                         " --set \"gear[nose]/tyre@stiffness=0.19 MN/m\"");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("gear nose tyre"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pressed down to its rim"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" at t = 0.4"), std::string::npos) << r.output;
    // What it computed up to the failure, marked failed.
    ASSERT_TRUE(fs::exists(dir / "summary.json")) << r.output;
    const nlohmann::json j = nlohmann::json::parse(readFile((dir / "summary.json").string()));
    EXPECT_EQ(j["status"], "failed");
    EXPECT_NE(j["message"].get<std::string>().find("pressed down to its rim"), std::string::npos) << j["message"];
    const double stopped = j["stopped_at_s"].get<double>();
    EXPECT_GT(stopped, 0.4);
    EXPECT_LT(stopped, 0.5);
    EXPECT_TRUE(j["liftoff_time_s"].is_null());
    const Rows rows = timeseriesRows(dir);
    EXPECT_GT(rows.count, 300) << "a row per millisecond up to the failure";
    EXPECT_LE(rows.last_t, stopped);
    EXPECT_GT(rows.last_t, stopped - 0.002);
    EXPECT_TRUE(fs::exists(dir / "model.xml"));
    expectNoTemporaries(dir);
}

// A full-fidelity launch sent SIGTERM mid-run (as kill or a batch scheduler
// at its time limit does) stops at its next step with exit status 143 and
// keeps its rows, marked interrupted; a completed run says ok.
TEST(Cli, RunSignalledMidRunKeepsItsRowsMarkedInterrupted) {
    // The signal must come once the launch is stepping, after the FE tyres'
    // set-up: as long as a run of two steps takes here (7 s on an idle
    // 2-core machine, twice that loaded), and half as long again.
    const auto t0 = std::chrono::steady_clock::now();
    const Result setup = run("run " + kModel + " --quiet --out " + scratch("run_setup_only").string() +
                             " --set 'simulation@t_end=0.002 s'");
    ASSERT_EQ(setup.status, 0) << setup.output;
    const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const fs::path dir = scratch("run_interrupted");
    EXPECT_EQ(statusWhenSignalled("run " + kModel + " --quiet --out " + dir.string(), 1.5 * setup_s + 3.0), 143);
    ASSERT_TRUE(fs::exists(dir / "summary.json"));
    const nlohmann::json j = nlohmann::json::parse(readFile((dir / "summary.json").string()));
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_EQ(j["fidelity"], "full");
    EXPECT_NE(j["message"].get<std::string>().find("interrupted by SIGTERM at t = "), std::string::npos) << j["message"];
    const Rows rows = timeseriesRows(dir);
    EXPECT_GT(rows.count, 10) << "the launch had begun";
    EXPECT_LE(rows.last_t, j["stopped_at_s"].get<double>());
    expectNoTemporaries(dir);

    const fs::path ok = scratch("run_ok");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + ok.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json k = nlohmann::json::parse(readFile((ok / "summary.json").string()));
    EXPECT_EQ(k["status"], "ok");
    EXPECT_FALSE(k.contains("message"));
}

// A press depth for catapult calibrate outside (0, 1) of the section
// height: exit 2 naming the option and what is allowed, the model untouched.
TEST(Cli, CalibrateRefusesAPressDepthOutsideTheSection) {
    const fs::path out = scratch("depth") / "out.xml";
    for (const char* depth : {"1.2", "0", "-0.5", "deep"}) {
        const Result r = run("calibrate " + kModel + " --quiet --depth " + depth + " -o " + out.string());
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find(std::string("--depth ") + depth + " is not inside (0, 1)"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out)) << depth;
    }
}

// A sweep sent SIGTERM stops the cases running at their next step: exit
// status 143, the finished cases recorded (summary.csv, their folders), the
// interrupted ones not, and --resume runs the rest.
TEST(Cli, SweepSignalledMidRunKeepsItsFinishedCasesAndResumes) {
    const std::string study = thirtyCaseStudy("many_cases.xml");
    const fs::path out = scratch("many_cases_out");
    EXPECT_EQ(statusWhenSignalled("sweep " + study + " --jobs 2 --quiet --out " + out.string(), 1.5), 143);
    int recorded = 0;
    for (const auto& e : fs::directory_iterator(out / "cases")) {
        EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
        EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << e.path() << ": a recorded case is a finished one";
        ++recorded;
    }
    EXPECT_LT(recorded, 30) << "the signal came before the sweep's end";
    std::istringstream csv(readFile((out / "summary.csv").string()));
    std::string line;
    int rows = -1;
    while (std::getline(csv, line)) rows += line.empty() ? 0 : 1;
    EXPECT_EQ(rows, recorded);
    const Result r = run("sweep " + study + " --jobs 2 --quiet --resume --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.output;
    std::istringstream all(readFile((out / "summary.csv").string()));
    int ok = 0;
    while (std::getline(all, line)) ok += line.find(",ok,") != std::string::npos;
    EXPECT_EQ(ok, 30);
}

// The program with these arguments sent SIGTERM once `file` has `lines`
// lines (given up after 60 s): its exit status (−1 if it could not be started).
int statusWhenSignalledAtLines(const std::string& args, const fs::path& file, int lines) {
    const std::string cmd = std::string(CATAPULT_BINARY) + " " + args + " > /dev/null 2>&1 & pid=$!; n=0; " +
                            "while [ \"$(cat '" + file.string() + "' 2> /dev/null | wc -l)\" -lt " + std::to_string(lines) +
                            " ] && [ $n -lt 3000 ] && kill -0 $pid 2> /dev/null; do sleep 0.02; n=$((n + 1)); done; " +
                            "kill -TERM $pid; wait $pid; echo $?";
    return echoedStatus(cmd);
}

// An optimisation signalled mid-solve keeps the launches that ended
// (history.csv, launches.json), says "interrupted" in result.json with the
// way to go on, and exits 143; --resume serves the solver those launches
// and ends at the optimum an uninterrupted solve reaches, to the last bit.
// A changed study is not resumed (exit 2, naming launches.json).
TEST(Cli, OptimizeSignalledMidSolveKeepsItsLaunchesAndResumesToTheSameOptimum) {
    const std::string study = scratch("resumable_optimization.xml").string();
    const auto write = [&](const std::string& target) {
        std::ofstream(study) << "<?xml version=\"1.0\"?>\n<optimization model=\"" << kModel
                             << "\" fidelity=\"reduced\" verify=\"none\">\n"
                             << "  <set path=\"simulation@t_end\" value=\"0.6 s\"/>\n"
                             << "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"45 deg\" start=\"35 deg\" scale=\"2 deg\"/>\n"
                             << "  <variable path=\"gear[nose]/oleo@orifice_area\" lower=\"1.5e-4 m^2\" upper=\"6e-4 m^2\" start=\"3e-4 m^2\" scale=\"1e-4 m^2\"/>\n"
                             << "  <objective><target metric=\"max_nlg_force_N\" value=\"" << target
                             << "\" tolerance=\"5 kN\"/></objective>\n</optimization>\n";
    };
    write("265 kN");
    const fs::path whole = scratch("resumable_whole"), parted = scratch("resumable_parted");
    Result r = run("optimize " + study + " --jobs 2 --quiet --out " + whole.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json expected = nlohmann::json::parse(readFile((whole / "result.json").string()));
    ASSERT_GT(expected["evaluations"].get<int>(), 20) << "a solve long enough to be interrupted";

    EXPECT_EQ(statusWhenSignalledAtLines("optimize " + study + " --jobs 2 --quiet --out " + parted.string(),
                                         parted / "history.csv", 11),
              143);
    const nlohmann::json stopped = nlohmann::json::parse(readFile((parted / "result.json").string()));
    EXPECT_EQ(stopped["status"], "interrupted");
    EXPECT_FALSE(stopped["success"].get<bool>());
    EXPECT_NE(stopped["status_message"].get<std::string>().find("--resume --out " + parted.string()), std::string::npos)
        << stopped.dump(1);
    const int kept = stopped["evaluations"].get<int>();
    EXPECT_GE(kept, 10);
    EXPECT_LT(kept, expected["evaluations"].get<int>()) << "the signal came before the solve's end";
    const nlohmann::json book = nlohmann::json::parse(readFile((parted / "launches.json").string()));
    EXPECT_EQ(static_cast<int>(book["launches"].size()), kept) << "the start and every launch that ended, no other";
    EXPECT_FALSE(fs::exists(parted / "optimum.xml"));
    expectNoTemporaries(parted);

    r = run("optimize " + study + " --jobs 2 --quiet --resume --out " + parted.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json resumed = nlohmann::json::parse(readFile((parted / "result.json").string()));
    EXPECT_EQ(resumed["status"], expected["status"]);
    EXPECT_EQ(resumed["variables"], expected["variables"]) << "the same optimum, to the last bit";
    EXPECT_EQ(resumed["objective"], expected["objective"]);
    EXPECT_EQ(resumed["evaluations"], expected["evaluations"]);
    EXPECT_EQ(resumed["iterations"], expected["iterations"]);
    EXPECT_EQ(resumed["resumed_evaluations"].get<int>(), kept - 1) << "every kept launch but the start served from the book";
    EXPECT_EQ(readFile((parted / "optimum.xml").string()), readFile((whole / "optimum.xml").string()));

    // Another target: the launches answer another problem.
    write("270 kN");
    r = run("optimize " + study + " --jobs 2 --quiet --resume --out " + parted.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find((parted / "launches.json").string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("another problem"), std::string::npos) << r.output;
}

// A Monte Carlo sweep: its statistics the same on one thread and on two,
// its exceedances those of its summary.csv, its probability k/n with the
// Wilson interval, and statistics.md written beside them.
TEST(Cli, MonteCarloSweepIsIndependentOfJobsAndItsStatisticsAreItsCases) {
    const std::string study = scratch("monte_carlo.xml").string();
    std::ofstream(study) << "<?xml version=\"1.0\"?>\n<study model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                         << "  <set path=\"simulation@t_end\" value=\"0.6 s\"/>\n"
                         << "  <monte_carlo samples=\"8\" seed=\"11\">\n"
                         << "    <vary path=\"holdback/release_element@ultimate\" distribution=\"normal\" sigma=\"3 %\"/>\n"
                         << "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"2 %\"/>\n"
                         << "    <limit metric=\"release_load_N\" upper=\"190 kN\" reason=\"a test's\"/>\n"
                         << "  </monte_carlo>\n</study>\n";
    const fs::path one = scratch("monte_carlo_one"), two = scratch("monte_carlo_two");
    ASSERT_EQ(run("sweep " + study + " --quiet --jobs 1 --out " + one.string()).status, 0);
    ASSERT_EQ(run("sweep " + study + " --quiet --jobs 2 --out " + two.string()).status, 0);
    nlohmann::json a = nlohmann::json::parse(readFile((one / "statistics.json").string()));
    const nlohmann::json b = nlohmann::json::parse(readFile((two / "statistics.json").string()));
    EXPECT_EQ(a, b);
    EXPECT_TRUE(fs::exists(one / "statistics.md"));
    EXPECT_EQ(a["ran"], 8);
    EXPECT_EQ(a["failed"], 0);
    EXPECT_TRUE(a["keys"].contains("release_load_N"));
    EXPECT_FALSE(a["keys"].contains("wall_time_s"));
    // The exceedances, counted from summary.csv's column.
    std::istringstream csv(readFile((one / "summary.csv").string()));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> header;
    {
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) header.push_back(cell);
    }
    const auto column = std::find(header.begin(), header.end(), "release_load_N") - header.begin();
    ASSERT_LT(static_cast<std::size_t>(column), header.size());
    int over = 0, rows = 0;
    while (std::getline(csv, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        over += std::stod(cells.at(static_cast<std::size_t>(column))) > 190e3;
        ++rows;
    }
    EXPECT_EQ(rows, 8);
    const nlohmann::json& limit = a["limits"][0];
    EXPECT_EQ(limit["exceedances"], over);
    EXPECT_DOUBLE_EQ(limit["probability"].get<double>(), over / 8.0);
    const double z = 1.959963984540054, p = over / 8.0, z2 = z * z;
    const double centre = (p + z2 / 16) / (1 + z2 / 8), half = z * std::sqrt(p * (1 - p) / 8 + z2 / 256) / (1 + z2 / 8);
    EXPECT_NEAR(limit["wilson95"][0].get<double>(), over == 0 ? 0.0 : centre - half, 1e-12);
    EXPECT_NEAR(limit["wilson95"][1].get<double>(), over == 8 ? 1.0 : centre + half, 1e-12);
    // The element's fracture load is its strength times its neck (σ·A): a
    // rank correlation of 1 with the strength, of none with the mass.
    EXPECT_NEAR(a["spearman"]["holdback/release_element@ultimate"]["release_element_fracture_load_N"].get<double>(), 1.0,
                1e-12);
    EXPECT_LT(std::abs(a["spearman"]["aircraft@mass"]["release_element_fracture_load_N"].get<double>()), 0.9);
}

// A full-fidelity run is repeatable bit for bit: the same input twice, the
// same rows to the last digit and the same summary but for its wall times
// (the FE tyres and the pin on their threads, the mirror pairs integrated
// once: nothing depends on which thread ran first).
TEST(Cli, FullFidelityRunsAreBitForBitRepeatable) {
    std::string csv[2];
    nlohmann::json summary[2];
    for (int k = 0; k < 2; ++k) {
        const fs::path dir = scratch("repeat_" + std::to_string(k));
        const Result r = run("run " + kModel + " --quiet --out " + dir.string() + " --set 'simulation@t_end=0.08 s'");
        ASSERT_EQ(r.status, 0) << r.output;
        csv[k] = readFile((dir / "timeseries.csv").string());
        summary[k] = nlohmann::json::parse(readFile((dir / "summary.json").string()));
        for (auto it = summary[k].begin(); it != summary[k].end();) {
            if (it.key().find("wall_time") != std::string::npos) it = summary[k].erase(it);
            else ++it;
        }
    }
    EXPECT_GT(csv[0].size(), 1000u);
    EXPECT_EQ(summary[0]["fidelity"], "full");
    EXPECT_TRUE(csv[0] == csv[1]) << "the rows differ";
    EXPECT_EQ(summary[0], summary[1]);
}

// A full-fidelity sweep gives the same results on one thread and on two
// (each case's FE tyres on threads of their own): the summary.csv rows
// equal but for the wall times.
TEST(Cli, FullFidelitySweepIsIndependentOfJobs) {
    const std::string study = scratch("full_jobs.xml").string();
    std::ofstream(study) << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<study model=\"" << kModel
                         << "\" fidelity=\"full\">\n  <set path=\"simulation@t_end\" value=\"0.04 s\"/>\n"
                         << "  <case name=\"a\"><set path=\"launch_bar@angle\" value=\"35 deg\"/></case>\n"
                         << "  <case name=\"b\"><set path=\"launch_bar@angle\" value=\"42 deg\"/></case>\n</study>\n";
    std::vector<std::string> rows[2];
    for (int jobs = 1; jobs <= 2; ++jobs) {
        const fs::path out = scratch("full_jobs_" + std::to_string(jobs));
        const Result r = run("sweep " + study + " --quiet --jobs " + std::to_string(jobs) + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.output;
        std::istringstream csv(readFile((out / "summary.csv").string()));
        std::string header, line;
        std::getline(csv, header);
        // The wall-time columns out: every field whose header names a wall time.
        std::vector<bool> keep;
        {
            std::istringstream h(header);
            for (std::string field; std::getline(h, field, ',');) keep.push_back(field.find("wall_time") == std::string::npos);
        }
        while (std::getline(csv, line)) {
            std::istringstream l(line);
            std::string kept, field;
            for (std::size_t i = 0; std::getline(l, field, ','); ++i)
                if (i >= keep.size() || keep[i]) kept += field + ",";
            rows[jobs - 1].push_back(kept);
        }
    }
    ASSERT_EQ(rows[0].size(), 2u);
    EXPECT_EQ(rows[0], rows[1]);
    EXPECT_NE(rows[0][0].find(",ok,"), std::string::npos) << rows[0][0];
}

// What catapult set and catapult calibrate write is well-formed for strict
// parsers (xmllint), comments and layout kept; a model that is not
// (a double hyphen in a comment) is refused with its line, nothing written.
TEST(Cli, SetAndCalibrateWriteFilesXmllintAccepts) {
    ASSERT_EQ(std::system("command -v xmllint > /dev/null"), 0) << "scripts/setup.sh installs xmllint (libxml2-utils)";
    const fs::path set_out = scratch("strict_set.xml");
    Result r = run("set " + kModel + " 'aircraft@mass=21.5 t' 'holdback/release_element@neck_diameter=19 mm' -o " +
                   set_out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    r = run("check " + set_out.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(std::system(("xmllint --noout " + set_out.string()).c_str()), 0);
    const fs::path cal_out = scratch("strict_calibrated.xml");
    r = run("calibrate " + set_out.string() + " --pin-only --quiet -o " + cal_out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(std::system(("xmllint --noout " + cal_out.string()).c_str()), 0);
    EXPECT_NE(readFile(cal_out.string()).find("<!--"), std::string::npos) << "the comments are kept";

    std::string text = readFile(kModel);
    const std::size_t at = text.find('>', text.find("<catapult_model")) + 1;
    text.insert(at, "\n<!-- see catapult calibrate --pin-only -->");
    const fs::path bad = scratch("strict_double_hyphen.xml");
    std::ofstream(bad) << text;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n')) + 1;
    const fs::path run_dir = scratch("strict_run");
    r = run("run " + bad.string() + " --fidelity reduced --quiet --out " + run_dir.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ":" + std::to_string(line) + ": error: a comment holds \"--\""),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(run_dir));
    const fs::path never = scratch("strict_never.xml");
    r = run("set " + bad.string() + " 'aircraft@mass=21 t' -o " + never.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(never));

    // A binary file given as a model.
    const fs::path binary = scratch("strict_binary.xml");
    std::ofstream(binary, std::ios::binary) << std::string("\x7f" "ELF\x02\x01\x01", 7) << std::string(16, '\0');
    r = run("check " + binary.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(binary.string() + ":1: error: not an XML file"), std::string::npos) << r.output;
}

// `catapult schema KIND` prints each file kind's XSD, well-formed and
// validating the shipped files; an unknown kind is exit 2 naming the kinds.
TEST(Cli, SchemaPrintsEachFileKindsXsdAndTheShippedFilesValidate) {
    ASSERT_EQ(std::system("command -v xmllint > /dev/null"), 0) << "scripts/setup.sh installs xmllint (libxml2-utils)";
    const std::string studies = std::string(CATAPULT_SOURCE_DIR) + "/data/studies/";
    const std::vector<std::pair<std::string, std::string>> kinds{
        {"model", kModel}, {"study", studies + "table2.xml"}, {"optimization", studies + "pitch_rate.xml"}};
    for (const auto& [kind, file] : kinds) {
        const fs::path xsd = scratch("catapult-" + kind + ".xsd");
        const std::string cmd = std::string(CATAPULT_BINARY) + " schema " + kind + " > " + xsd.string();
        ASSERT_EQ(std::system(cmd.c_str()), 0) << kind;
        EXPECT_EQ(std::system(("xmllint --noout " + xsd.string()).c_str()), 0) << kind;
        EXPECT_EQ(std::system(("xmllint --noout --schema " + xsd.string() + " " + file + " 2> /dev/null").c_str()), 0)
            << kind << ": " << file;
    }
    const Result r = run("schema sweep");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("not in {model,study,optimization}"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("<xs:schema"), std::string::npos) << r.output;
}

TEST(Cli, TyreOnItsRimAtHookupIsAnInputError) {
    const fs::path dir = scratch("on_rims");
    const Result r = run("run " + uncalibratedModel() + " --fidelity reduced --quiet --out " + dir.string() +
                         " --set \"gear[nose]/tyre@stiffness=0.05 MN/m\"");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("pressed down to its rim in the tensioned hook-up"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, UnassemblableLaunchBarAngleIsAnInputError) {
    const fs::path dir = scratch("no_assembly");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + dir.string() +
                         " --set launch_bar@pivot_z=0.1m --set launch_bar@angle=55deg");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("cannot be assembled"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, ShortRunWritesTheRunFolder) {
    const fs::path dir = scratch("short_run");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + dir.string() + " --set simulation@t_end=0.3s");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* f : {"timeseries.csv", "summary.json", "model.xml"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    const std::string csv = readFile((dir / "timeseries.csv").string());
    EXPECT_EQ(csv.rfind("t_s,x_m,h_m,vx_mps,vz_mps,ax_mps2,pitch_deg", 0), 0u);
    const std::string model = readFile((dir / "model.xml").string());
    EXPECT_NE(model.find("t_end=\"0.3s\""), std::string::npos) << "model.xml holds the overrides";
    // The summary names the machine and the FE kernels' instruction set,
    // which this program was compiled for as the library was.
    std::ifstream sj(dir / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(sj);
    ASSERT_TRUE(j.contains("cpu") && j["cpu"].is_string());
    EXPECT_FALSE(j["cpu"].get<std::string>().empty());
    ASSERT_TRUE(j.contains("simd_target") && j["simd_target"].is_string());
    const char* forced = std::getenv("CATAPULT_SIMD");
    EXPECT_EQ(j["simd_target"], forced && *forced ? std::string(forced) : catapult::fe::simdTargets().front());
}

TEST(Cli, ForcedSimdTargetRunsAndIsNamedInTheSummary) {
    // The baseline every processor of the architecture runs, forced over the
    // widest: the same launch, the summary naming it.
    const std::string baseline = catapult::fe::simdTargets().back();
    const fs::path dir = scratch("forced_simd");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + dir.string() +
                         " --set simulation@t_end=0.1s", "CATAPULT_SIMD=" + baseline);
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sj(dir / "summary.json");
    EXPECT_EQ(nlohmann::json::parse(sj)["simd_target"], baseline);
}

TEST(Cli, UnknownSimdTargetIsAnInputErrorNamingTheTargets) {
    const fs::path dir = scratch("unknown_simd");
    const Result r = run("run " + kModel + " --fidelity reduced --quiet --out " + dir.string(), "CATAPULT_SIMD=avx1024");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("CATAPULT_SIMD = \"avx1024\""), std::string::npos) << r.output;
    for (const std::string& t : catapult::fe::simdTargets()) EXPECT_NE(r.output.find(t), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir));
}

}  // namespace

namespace catapult {
namespace {

// Full fidelity, briefly: four FE tyres pressed to the hook-up, the run
// folder with the ParaView series of the meshes, and nothing left over.
TEST(Cli, FullFidelityRunsWithFeTyresAndWritesTheirMeshes) {
    const fs::path dir = scratch("full_short");
    const Result r = run("run " + kModel + " --fidelity full --quiet --vtk --out " + dir.string() +
                         " --set simulation@t_end=0.02");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sj(dir / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(sj);
    EXPECT_EQ(s["fidelity"], "full");
    EXPECT_GT(s["fe_step_s"].get<double>(), 0.0);
    // Each gear's tyre jobs took time, and together no more than the
    // coupling's two threads had: every job is timed inside an exchange,
    // on one of the two threads, so the jobs' times fit in twice the
    // exchanges' (with their preparing and holding besides, strictly).
    const double nose = s["nlg_fe_stepping_wall_time_s"].get<double>();
    const double main = s["mlg_fe_stepping_wall_time_s"].get<double>();
    EXPECT_GT(nose, 0.0);
    EXPECT_GT(main, 0.0);
    EXPECT_LT(nose + main + s["pin_wall_time_s"].get<double>(), 2.0 * s["fe_wall_time_s"].get<double>());
    // The meshes: one .pvd listing the four tyres at every output.
    std::ifstream pvd(dir / "vtk" / "tyres.pvd");
    ASSERT_TRUE(pvd.good());
    const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
    for (const char* part : {"nose_1", "nose_2", "main_left_1", "main_right_1"})
        EXPECT_NE(text.find(part), std::string::npos) << part;
    EXPECT_FALSE(fs::exists(dir.string() + ".vtk-partial"));
    // The hook-up was calibrated from these FE tyres, so they carry the
    // aircraft at rest: the CG's vertical acceleration stays below 1 % of g.
    std::ifstream csv(dir / "timeseries.csv");
    const auto split = [](const std::string& line) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        return f;
    };
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> header = split(line);
    const std::size_t az = static_cast<std::size_t>(std::find(header.begin(), header.end(), "az_mps2") - header.begin());
    ASSERT_LT(az, header.size());
    int rows = 0;
    while (std::getline(csv, line)) {
        const std::vector<std::string> f = split(line);
        EXPECT_LT(std::abs(std::stod(f.at(az))), 0.098) << "t = " << f[0];
        ++rows;
    }
    EXPECT_EQ(rows, 21);  // 0 to 20 ms every 1 ms
}

}  // namespace
}  // namespace catapult
