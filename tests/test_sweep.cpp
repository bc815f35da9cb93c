// Studies and sweeps (study/study_file.h, study/sweep.h): the study file's
// case lists, grids and Latin hypercubes, its bad input (file, line, case),
// and sweeps of short reduced launches: the folder, summary.csv, resume, a
// failing case among good ones, and the same results on one or two threads.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/errors.h"
#include "study/study_file.h"
#include "study/sweep.h"
#include "tests/scratch_files.h"

namespace catapult {
namespace {

namespace fs = std::filesystem;

const std::string& kModel = test_files::kDefaultModelPath;

fs::path scratch(const std::string& name) { return test_files::scratch("sweep", name); }
using test_files::readFile;

// A study file with the given body below <study model=... fidelity=...>.
std::string studyFile(const std::string& name, const std::string& body, const std::string& fidelity = "reduced") {
    const std::string path = scratch(name + ".xml").string();
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<study model=\"" << kModel << "\" fidelity=\"" << fidelity
                        << "\">\n" << body << "</study>\n";
    return path;
}


// summary.csv as rows of fields (no quoted commas in these tests' values
// except the failure message, which is quoted).
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    std::ifstream f(path);
    std::string line;
    auto split = [](const std::string& l) {
        std::vector<std::string> out;
        std::string cur;
        bool quoted = false;
        for (std::size_t i = 0; i < l.size(); ++i) {
            const char c = l[i];
            if (quoted) {
                if (c == '"' && i + 1 < l.size() && l[i + 1] == '"') cur += '"', ++i;
                else if (c == '"') quoted = false;
                else cur += c;
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                out.push_back(cur);
                cur.clear();
            } else {
                cur += c;
            }
        }
        out.push_back(cur);
        return out;
    };
    std::getline(f, line);
    const std::vector<std::string> header = split(line);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(f, line)) {
        const std::vector<std::string> v = split(line);
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < v.size(); ++i) row[header[i]] = v[i];
        rows.push_back(row);
    }
    return rows;
}

int lineOf(const std::string& path, const std::string& needle) {
    std::ifstream f(path);
    std::string line;
    for (int n = 1; std::getline(f, line); ++n)
        if (line.find(needle) != std::string::npos) return n;
    return -1;
}

void expectStudyError(const std::string& name, const std::string& body, const std::string& at,
                      const std::vector<std::string>& mentions) {
    const std::string path = studyFile(name, body);
    try {
        readStudy(path);
        ADD_FAILURE() << name << ": no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file, path) << e.what();
        EXPECT_EQ(e.line, lineOf(path, at)) << e.what();
        for (const std::string& m : mentions) EXPECT_NE(std::string(e.what()).find(m), std::string::npos) << e.what();
    }
}

TEST(StudyFile, CaseListGridAndLatinHypercube) {
    const Study list = readStudy(studyFile("list", R"(  <set path="simulation@t_end" value="0.3 s"/>
  <case name="a"><set path="launch_bar@angle" value="40 deg"/></case>
  <case name="b"><set path="launch_bar@angle" value="45 deg"/><set path="aircraft@mass" value="21 t"/></case>
)"));
    ASSERT_EQ(list.cases.size(), 2u);
    EXPECT_EQ(list.cases[1].overrides,
              (std::vector<std::string>{"simulation@t_end=0.3 s", "launch_bar@angle=45 deg", "aircraft@mass=21 t"}));
    EXPECT_EQ(list.paths, (std::vector<std::string>{"simulation@t_end", "launch_bar@angle", "aircraft@mass"}));
    EXPECT_EQ(list.fidelity, "reduced");

    // 3 × 2 grid, the last axis fastest; from/to/points evenly spaced.
    const Study grid = readStudy(studyFile("grid", R"(  <grid>
    <axis path="launch_bar@angle" values="35 deg; 40 deg; 45 deg"/>
    <axis path="holdback/release_element@fracture_strain" from="0.28" to="0.32" points="2"/>
  </grid>
)"));
    ASSERT_EQ(grid.cases.size(), 6u);
    EXPECT_EQ(grid.cases[0].name, "grid_001");
    EXPECT_EQ(grid.cases[0].overrides,
              (std::vector<std::string>{"launch_bar@angle=35 deg", "holdback/release_element@fracture_strain=0.28"}));
    EXPECT_EQ(grid.cases[5].overrides,
              (std::vector<std::string>{"launch_bar@angle=45 deg", "holdback/release_element@fracture_strain=0.32"}));

    // Latin hypercube: one sample in each of the N strata of each axis, the
    // same for the same seed, another for another seed.
    auto lhs = [](unsigned seed) {
        return readStudy(studyFile("lhs" + std::to_string(seed), R"(  <latin_hypercube samples="8" seed=")" +
                                                                     std::to_string(seed) + R"(">
    <axis path="aircraft@mass" from="18 t" to="22 t"/>
    <axis path="launch_bar@angle" from="35 deg" to="45 deg"/>
  </latin_hypercube>
)"));
    };
    const Study h1 = lhs(7), h1b = lhs(7), h2 = lhs(8);
    ASSERT_EQ(h1.cases.size(), 8u);
    std::set<int> strata_mass, strata_angle;
    for (const StudyCase& c : h1.cases) {
        const double m = std::stod(c.overrides[0].substr(c.overrides[0].find('=') + 1));
        const double a = std::stod(c.overrides[1].substr(c.overrides[1].find('=') + 1));
        EXPECT_NE(c.overrides[0].find(" t"), std::string::npos);
        strata_mass.insert(static_cast<int>((m - 18) / 4 * 8));
        strata_angle.insert(static_cast<int>((a - 35) / 10 * 8));
    }
    EXPECT_EQ(strata_mass.size(), 8u);
    EXPECT_EQ(strata_angle.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(h1.cases[k].overrides, h1b.cases[k].overrides);
    bool differs = false;
    for (std::size_t k = 0; k < 8; ++k) differs = differs || h1.cases[k].overrides != h2.cases[k].overrides;
    EXPECT_TRUE(differs);
}

// Bad input: exit status 2 before any case runs, naming the file, the line
// and the case.
TEST(StudyFile, BadInputNamesFileLineAndCase) {
    expectStudyError("unknown_path", R"(  <case name="a"><set path="launch_bar@angel" value="40 deg"/></case>
)", "angel", {"case 'a'", "angel"});
    expectStudyError("wrong_unit", R"(  <case name="a"><set path="launch_bar@angle" value="40 kg"/></case>
)", "40 kg", {"case 'a'", "angle"});
    expectStudyError("empty", "", "<study", {"exactly one of"});
    expectStudyError("zero_points", R"(  <grid><axis path="launch_bar@angle" from="35 deg" to="45 deg" points="0"/></grid>
)", "points=\"0\"", {"attribute 'points': 0 is not in [1, 10000] (a grid of no points runs nothing)"});
    expectStudyError("no_axis", R"(  <grid>
  </grid>
)", "<grid>", {"no <axis>"});
    expectStudyError("duplicate", R"(  <case name="a"><set path="launch_bar@angle" value="40 deg"/></case>
  <case name="a"><set path="launch_bar@angle" value="45 deg"/></case>
)", "45 deg", {"case 'a' is defined twice (first at line"});
    expectStudyError("bad_model", R"(  <case name="weak"><set path="holdback/release_element@yield" value="600 MPa"/></case>
)", "<case name=\"weak\"", {"case 'weak'", "ultimate"});
    expectStudyError("stray", R"(  <case name="a" angle="40 deg"/>
)", "<case", {"<case> has no attribute 'angle'"});
    // Malformed XML: the parser's line.
    const std::string path = scratch("malformed.xml").string();
    std::ofstream(path) << "<study model=\"x.xml\">\n  <case name=\"a\">\n</study>\n";
    try {
        readStudy(path);
        ADD_FAILURE() << "malformed: no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file, path);
        EXPECT_GT(e.line, 0) << e.what();
    }
}

const char* kThreeCases = R"(  <set path="simulation@t_end" value="0.4 s"/>
  <case name="bar35"><set path="launch_bar@angle" value="35 deg"/></case>
  <case name="bar45"><set path="launch_bar@angle" value="45 deg"/></case>
  <case name="eps028"><set path="holdback/release_element@fracture_strain" value="0.28"/></case>
)";

TEST(Sweep, ThreeShortReducedCasesThenResumeRunsOnlyTheMissingOne) {
    const Study st = readStudy(studyFile("three", kThreeCases));
    SweepOptions o;
    o.out = scratch("three_out").string();
    o.jobs = 2;
    const SweepResult r = runSweep(st, o);
    EXPECT_EQ(r.ran, 3);
    EXPECT_EQ(r.failed, 0);
    for (const char* c : {"bar35", "bar45", "eps028"})
        for (const char* f : {"timeseries.csv", "summary.json", "model.xml"})
            EXPECT_TRUE(fs::exists(o.out + "/cases/" + c + "/" + f)) << c << "/" << f;
    const auto rows = readCsv(o.out + "/summary.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].at("case"), "bar35");  // the study's order, whatever finished first
    EXPECT_EQ(rows[0].at("launch_bar@angle"), "35 deg");
    EXPECT_EQ(rows[2].at("holdback/release_element@fracture_strain"), "0.28");
    EXPECT_EQ(rows[2].at("launch_bar@angle"), "");
    for (const auto& row : rows) {
        EXPECT_EQ(row.at("status"), "ok");
        EXPECT_FALSE(row.at("release_time_s").empty());
        EXPECT_EQ(row.at("fidelity"), "reduced");
    }
    // The case's model.xml holds its overrides.
    EXPECT_NE(readFile(o.out + "/cases/bar45/model.xml").find("angle=\"45 deg\""), std::string::npos);
    // Without resume an existing sweep folder is refused.
    EXPECT_THROW(runSweep(st, o), InputError);

    // One case's folder deleted, and a half-finished one left over: resume
    // runs that case only.
    fs::remove_all(o.out + "/cases/bar45");
    fs::create_directories(o.out + "/cases/bar45.partial");
    const auto before = fs::last_write_time(o.out + "/cases/bar35/summary.json");
    o.resume = true;
    std::vector<std::string> log;
    o.progress = [&](const std::string& name, const std::string& status, int) { log.push_back(name + " " + status); };
    const SweepResult again = runSweep(st, o);
    EXPECT_EQ(again.ran, 1);
    EXPECT_EQ(again.kept, 2);
    EXPECT_NE(std::find(log.begin(), log.end(), "bar45 ok"), log.end());
    EXPECT_EQ(fs::last_write_time(o.out + "/cases/bar35/summary.json"), before);
    EXPECT_FALSE(fs::exists(o.out + "/cases/bar45.partial"));
    EXPECT_EQ(readCsv(o.out + "/summary.csv").size(), 3u);
}

// An impossible case (a launch bar too steep to assemble) is recorded as
// failed with its message; the others finish.
TEST(Sweep, AFailingCaseIsRecordedAndTheOthersFinish) {
    const Study st = readStudy(studyFile("failing", R"(  <set path="simulation@t_end" value="0.3 s"/>
  <case name="good"><set path="launch_bar@angle" value="40 deg"/></case>
  <case name="impossible"><set path="launch_bar@pivot_z" value="0.1 m"/><set path="launch_bar@angle" value="55 deg"/></case>
  <case name="also_good"><set path="launch_bar@angle" value="45 deg"/></case>
)"));
    SweepOptions o;
    o.out = scratch("failing_out").string();
    o.jobs = 2;
    const SweepResult r = runSweep(st, o);
    EXPECT_EQ(r.ran, 3);
    EXPECT_EQ(r.failed, 1);
    const auto rows = readCsv(o.out + "/summary.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].at("status"), "ok");
    EXPECT_EQ(rows[1].at("status"), "failed");
    EXPECT_NE(rows[1].at("message").find("cannot be assembled"), std::string::npos) << rows[1].at("message");
    EXPECT_EQ(rows[2].at("status"), "ok");
    EXPECT_TRUE(fs::exists(o.out + "/cases/impossible/failed.json"));
    EXPECT_FALSE(fs::exists(o.out + "/cases/impossible/summary.json"));
}

// The same cases on one thread and on two: the same summary.csv, but for
// the wall times.
TEST(Sweep, OneAndTwoThreadsGiveTheSameSummary) {
    const Study st = readStudy(studyFile("threads", kThreeCases));
    auto sweep = [&](int jobs) {
        SweepOptions o;
        o.out = scratch("threads_" + std::to_string(jobs)).string();
        o.jobs = jobs;
        runSweep(st, o);
        auto rows = readCsv(o.out + "/summary.csv");
        for (auto& row : rows)
            for (auto it = row.begin(); it != row.end();)
                it = it->first.find("wall_time") != std::string::npos ? row.erase(it) : std::next(it);
        return rows;
    };
    EXPECT_EQ(sweep(1), sweep(2));
}

}  // namespace
}  // namespace catapult
