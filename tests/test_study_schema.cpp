// The study layer's files and their schemas (study/study_schema.h): the
// shipped study and optimisation files validate against the XSDs that
// `catapult schema study|optimization` writes; a mistake is refused by the
// schema (xmllint, at its line) and by the reader alike; and every attribute
// of every table is read by its reader (files that use each one, with
// values that show they took effect), so a table cannot name what the
// reader ignores.
#include "study/study_schema.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "model/errors.h"
#include "study/optimization_file.h"
#include "study/study_file.h"
#include "tests/scratch_files.h"
#include "tests/shell_command.h"

namespace catapult {
namespace {

using test_files::Command;
using test_files::haveXmllint;
using test_files::shell;

std::string scratchFile(const std::string& name, const std::string& text) {
    const std::string path = test_files::scratch("study_schema", name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

const std::string kSource = CATAPULT_SOURCE_DIR;
const std::string kModel = test_files::kDefaultModelPath;

std::string xsdFile(const std::string& kind) {
    return scratchFile("catapult-" + kind + ".xsd",
                       kind == "study" ? study_schema::studyXsd() : study_schema::optimizationXsd());
}

TEST(StudySchema, ShippedFilesValidateAndTheReadersTakeAFileThatNamesItsSchema) {
    ASSERT_TRUE(haveXmllint()) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    const std::string study = xsdFile("study"), optimization = xsdFile("optimization");
    EXPECT_EQ(shell("xmllint --noout '" + study + "' '" + optimization + "'").status, 0);
    for (const char* f : {"table2.xml", "table2_seed_replica.xml"}) {
        const Command c = shell("xmllint --noout --schema '" + study + "' '" + kSource + "/data/studies/" + f + "'");
        EXPECT_EQ(c.status, 0) << f << ": " << c.output;
    }
    const Command c = shell("xmllint --noout --schema '" + optimization + "' '" + kSource + "/data/studies/pitch_rate.xml'");
    EXPECT_EQ(c.status, 0) << c.output;
    // Each file kind's schema refuses the other's root.
    EXPECT_NE(shell("xmllint --noout --schema '" + study + "' '" + kSource + "/data/studies/pitch_rate.xml'").status, 0);
    EXPECT_NE(shell("xmllint --noout --schema '" + optimization + "' '" + kSource + "/data/studies/table2.xml'").status, 0);

    // Named in the root as an editor would: valid, and the readers take it.
    const std::string named_study = scratchFile(
        "named.study.xml", "<?xml version=\"1.0\"?>\n<study xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
                           "xsi:noNamespaceSchemaLocation=\"catapult-study.xsd\" model=\"" + kModel + "\">\n"
                           "  <case name=\"a\"><set path=\"launch_bar@angle\" value=\"40 deg\"/></case>\n</study>\n");
    EXPECT_EQ(shell("xmllint --noout --schema '" + study + "' '" + named_study + "'").status, 0);
    EXPECT_NO_THROW(readStudy(named_study));
    const std::string named_optimization = scratchFile(
        "named.optimization.xml",
        "<?xml version=\"1.0\"?>\n<optimization xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
        "xsi:noNamespaceSchemaLocation=\"catapult-optimization.xsd\" model=\"" + kModel + "\">\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"50 deg\"/>\n"
        "  <objective><minimize metric=\"max_nlg_force_N\" scale=\"100 kN\"/></objective>\n</optimization>\n");
    EXPECT_EQ(shell("xmllint --noout --schema '" + optimization + "' '" + named_optimization + "'").status, 0);
    EXPECT_NO_THROW(readOptimization(named_optimization));
}

// A mistake in a small valid file: the schema refuses it at its line, and
// so does the reader.
struct Mistake {
    const char* kind;  // study | optimization
    const char* name;
    const char* from;
    const char* to;
    const char* schema_says;
    const char* reader_says;
};

TEST(StudySchema, AMistakeIsRefusedByTheSchemaAndTheReaderAlike) {
    ASSERT_TRUE(haveXmllint()) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    const std::string study_text = "<?xml version=\"1.0\"?>\n<study model=\"" + kModel + "\" fidelity=\"reduced\">\n"
                                   "  <latin_hypercube samples=\"4\" seed=\"7\">\n"
                                   "    <axis path=\"launch_bar@angle\" from=\"35 deg\" to=\"45 deg\"/>\n"
                                   "  </latin_hypercube>\n</study>\n";
    const std::string optimization_text =
        "<?xml version=\"1.0\"?>\n<optimization model=\"" + kModel + "\" verify=\"none\">\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"50 deg\"/>\n"
        "  <objective>\n"
        "    <target series=\"pitch_rate_dps\" event=\"stroke_end\" at=\"0.3 s\" value=\"12 deg/s\" tolerance=\"1 deg/s\"/>\n"
        "  </objective>\n"
        "  <constraint metric=\"max_nlg_force_N\" upper=\"360 kN\"/>\n"
        "  <ipopt max_iterations=\"20\"/>\n"
        "</optimization>\n";
    // Both readers take the files as they are.
    ASSERT_NO_THROW(readStudy(scratchFile("valid.study.xml", study_text)));
    ASSERT_NO_THROW(readOptimization(scratchFile("valid.optimization.xml", optimization_text)));
    const std::vector<Mistake> mistakes{
        {"study", "misspelled", "samples=", "sample=", "'sample' is not allowed", "has no attribute 'sample'"},
        {"study", "not_a_choice", "fidelity=\"reduced\"", "fidelity=\"low\"", "'low'", "'low' is not full or reduced"},
        {"study", "not_a_whole_number", "samples=\"4\"", "samples=\"4.5\"", "'4.5'", "'4.5' is not a whole number"},
        {"study", "misplaced", "<axis", "<case name=\"a\"/><axis", "case", "<case> is not allowed in <latin_hypercube>"},
        {"optimization", "unknown_metric", "max_nlg_force_N", "max_nose_force_N", "'max_nose_force_N'",
         "is not a numeric summary key"},
        {"optimization", "unknown_event", "stroke_end", "stroke_ends", "'stroke_ends'", "event 'stroke_ends'"},
        {"optimization", "not_a_number", "at=\"0.3 s\"", "at=\"soon\"", "'soon'", "attribute 'at'"},
        {"optimization", "fractional_iterations", "max_iterations=\"20\"", "max_iterations=\"2.5\"", "'2.5'",
         "'2.5' is not a whole number"},
        {"optimization", "ipopt_own_name", "max_iterations=", "max_iter=", "'max_iter' is not allowed",
         "did you mean 'max_iterations'"},
    };
    for (const Mistake& m : mistakes) {
        std::string text = m.kind == std::string("study") ? study_text : optimization_text;
        const std::size_t at = text.find(m.from);
        ASSERT_NE(at, std::string::npos) << m.name;
        text.replace(at, std::string(m.from).size(), m.to);
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
        const std::string path = scratchFile(std::string(m.name) + "." + m.kind + ".xml", text);
        const Command c = shell("xmllint --noout --schema '" + xsdFile(m.kind) + "' '" + path + "'");
        EXPECT_NE(c.status, 0) << m.name << ": the schema takes it";
        EXPECT_NE(c.output.find(":" + std::to_string(line) + ":"), std::string::npos) << m.name << ": " << c.output;
        EXPECT_NE(c.output.find(m.schema_says), std::string::npos) << m.name << ": " << c.output;
        try {
            if (m.kind == std::string("study"))
                readStudy(path);
            else
                readOptimization(path);
            ADD_FAILURE() << m.name << ": the reader takes it";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line, line) << m.name << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(m.reader_says), std::string::npos) << m.name << ": " << e.what();
        }
    }
}

// Which attributes each element name carries somewhere in the files.
std::map<std::string, std::set<std::string>> attributesUsed(const std::vector<std::string>& paths) {
    std::map<std::string, std::set<std::string>> used;
    for (const std::string& path : paths) {
        tinyxml2::XMLDocument doc;
        EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS) << path;
        const std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
            std::set<std::string>& names = used[e->Name()];
            for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) names.insert(a->Name());
            for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c);
        };
        if (doc.RootElement()) walk(doc.RootElement());
    }
    return used;
}

void expectEveryTableAttributeUsed(const std::vector<const schema::Element*>& tables,
                                   const std::vector<std::string>& paths) {
    const auto used = attributesUsed(paths);
    for (const schema::Element* e : tables) {
        const auto it = used.find(e->name);
        ASSERT_NE(it, used.end()) << "<" << e->name << "> is in no file of the test";
        for (const std::string& a : e->attributeNames())
            EXPECT_TRUE(it->second.count(a)) << "<" << e->name << "> attribute '" << a << "' is in no file of the test";
    }
}

TEST(StudySchema, EveryAttributeOfTheStudyTablesIsRead) {
    const std::string head = "<?xml version=\"1.0\"?>\n<study model=\"" + kModel + "\"";
    const std::string listed = scratchFile(
        "every.cases.xml", head + " fidelity=\"reduced\" name=\"coverage\">\n"
                                  "  <set path=\"aircraft@mass\" value=\"21 t\"/>\n"
                                  "  <case name=\"a\"><set path=\"launch_bar@angle\" value=\"40 deg\"/></case>\n"
                                  "</study>\n");
    const std::string grid = scratchFile(
        "every.grid.xml", head + ">\n  <grid>\n"
                                 "    <axis path=\"launch_bar@angle\" values=\"35 deg; 40 deg\"/>\n"
                                 "    <axis path=\"aircraft@mass\" from=\"18 t\" to=\"22 t\" points=\"3\"/>\n"
                                 "  </grid>\n</study>\n");
    const auto hypercube = [&](const std::string& seed) {
        return scratchFile("every.lhs" + seed + ".xml",
                           head + ">\n  <latin_hypercube samples=\"5\"" + (seed.empty() ? "" : " seed=\"" + seed + "\"") +
                               ">\n    <axis path=\"launch_bar@angle\" from=\"35 deg\" to=\"45 deg\"/>\n"
                               "  </latin_hypercube>\n</study>\n");
    };
    const std::string lhs = hypercube("11");
    const std::string mc = scratchFile(
        "every.mc.xml", head + ">\n  <monte_carlo samples=\"6\" seed=\"5\" sampling=\"random\">\n"
                               "    <vary path=\"aircraft@mass\" distribution=\"normal\" mean=\"21 t\" sigma=\"300 kg\" "
                               "min=\"20.5 t\" max=\"21.5 t\"/>\n"
                               "    <vary path=\"launch_bar@angle\" distribution=\"triangular\" lower=\"38 deg\" "
                               "mode=\"40 deg\" upper=\"44 deg\"/>\n"
                               "    <limit metric=\"max_nlg_force_N\" lower=\"1 kN\" upper=\"360 kN\" reason=\"a reason\"/>\n"
                               "  </monte_carlo>\n</study>\n");
    const std::string envelope = scratchFile(
        "every.envelope.xml",
        head + ">\n  <envelope speed_path=\"catapult@end_speed\" from=\"40 m/s\" to=\"90 m/s\" tolerance=\"0.2 m/s\" "
               "scan=\"5\" verify=\"none\">\n"
               "    <axis path=\"aircraft@mass\" values=\"16 t; 24 t\"/>\n"
               "    <axis path=\"deck@wind_over_deck\" from=\"0 kn\" to=\"30 kn\" points=\"4\"/>\n"
               "    <limit metric=\"sink_off_bow_m\" upper=\"3 m\"/>\n"
               "  </envelope>\n</study>\n");
    expectEveryTableAttributeUsed(study_schema::studyTables(), {listed, grid, lhs, mc, envelope});
    const Study e = readStudy(envelope);
    ASSERT_TRUE(e.envelope);
    EXPECT_TRUE(e.cases.empty());
    EXPECT_EQ(e.envelope->speed_path, "catapult@end_speed");
    EXPECT_DOUBLE_EQ(e.envelope->from, 40);
    EXPECT_DOUBLE_EQ(e.envelope->to, 90);
    EXPECT_DOUBLE_EQ(e.envelope->tolerance, 0.2);
    EXPECT_EQ(e.envelope->scan, 5);
    EXPECT_EQ(e.envelope->verify, "none");
    ASSERT_EQ(e.envelope->axes.size(), 2u);
    EXPECT_EQ(e.envelope->axes[1].values.size(), 4u);
    ASSERT_EQ(e.envelope->limits.size(), 1u);
    const Study m = readStudy(mc);
    ASSERT_TRUE(m.monte_carlo);
    EXPECT_EQ(m.monte_carlo->seed, 5u);
    EXPECT_EQ(m.monte_carlo->sampling, "random");
    ASSERT_EQ(m.cases.size(), 6u);
    for (const StudyCase& c : m.cases) {
        EXPECT_GE(c.sample[0], 20500);  // the truncation
        EXPECT_LE(c.sample[0], 21500);
        EXPECT_GE(c.sample[1], 38 * M_PI / 180 - 1e-12);
        EXPECT_LE(c.sample[1], 44 * M_PI / 180 + 1e-12);
    }
    EXPECT_EQ(m.monte_carlo->vary[0].parameters, "mean 21000 kg, sigma 300 kg, min 20500 kg, max 21500 kg");
    EXPECT_EQ(m.monte_carlo->vary[1].parameters, "lower 38 deg, mode 40 deg, upper 44 deg");
    EXPECT_DOUBLE_EQ(m.monte_carlo->limits[0].lower, 1e3);
    EXPECT_DOUBLE_EQ(m.monte_carlo->limits[0].upper, 360e3);
    EXPECT_EQ(m.monte_carlo->limits[0].reason, "a reason");

    const Study s = readStudy(listed);
    EXPECT_EQ(s.fidelity, "reduced");
    ASSERT_EQ(s.cases.size(), 1u);
    EXPECT_EQ(s.cases[0].name, "a");
    EXPECT_EQ(s.cases[0].overrides, (std::vector<std::string>{"aircraft@mass=21 t", "launch_bar@angle=40 deg"}));
    const Study g = readStudy(grid);
    ASSERT_EQ(g.cases.size(), 6u);  // 2 values × 3 points
    EXPECT_EQ(g.cases[5].overrides, (std::vector<std::string>{"launch_bar@angle=40 deg", "aircraft@mass=22 t"}));
    const Study h = readStudy(lhs), h_default = readStudy(hypercube("")), h_one = readStudy(hypercube("1"));
    ASSERT_EQ(h.cases.size(), 5u);
    EXPECT_NE(h.cases[0].overrides, h_default.cases[0].overrides);  // the seed is read
    EXPECT_EQ(h_one.cases[0].overrides, h_default.cases[0].overrides);  // and 1 is its default
}

TEST(StudySchema, EveryAttributeOfTheOptimizationTablesIsRead) {
    const std::string path = scratchFile(
        "every.optimization.xml",
        "<?xml version=\"1.0\"?>\n<optimization model=\"" + kModel + "\" fidelity=\"reduced\" verify=\"reduced\" name=\"coverage\">\n"
        "  <set path=\"simulation@t_end\" value=\"3.2 s\"/>\n"
        "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"50 deg\" start=\"36 deg\" scale=\"4 deg\"/>\n"
        "  <objective>\n"
        "    <target series=\"pitch_rate_dps\" event=\"stroke_end\" at=\"0.3 s\" value=\"12 deg/s\" tolerance=\"0.5 deg/s\"/>\n"
        "    <target metric=\"end_speed_mps\" value=\"70 m/s\" tolerance=\"2 m/s\"/>\n"
        "    <profile series=\"pitch_deg\" event=\"release\" tolerance=\"1 deg\">\n"
        "      <point at=\"0.5 s\" value=\"2 deg\"/>\n"
        "    </profile>\n"
        "    <minimize metric=\"max_nlg_force_N\" scale=\"100 kN\"/>\n"
        "    <maximize series=\"h_m\" event=\"liftoff\" at=\"0.1 s\" scale=\"1 m\"/>\n"
        "    <minimize series=\"pitch_rate_dps\" event=\"separation\" at=\"0.2 s\" scale=\"5 deg/s\"/>\n"
        "    <maximize metric=\"end_speed_mps\" scale=\"10 m/s\"/>\n"
        "  </objective>\n"
        "  <constraint metric=\"max_nlg_force_N\" lower=\"1 kN\" upper=\"360 kN\" scale=\"50 kN\"/>\n"
        "  <constraint series=\"pitch_deg\" event=\"start\" at=\"0.8 s\" lower=\"-3 deg\"/>\n"
        "  <finite_differences scheme=\"forward\" relative_step=\"0.02\"/>\n"
        "  <ipopt tolerance=\"2e-4\" acceptable_tolerance=\"3e-3\" acceptable_iterations=\"4\" "
        "acceptable_objective_change=\"5e-5\" constraint_tolerance=\"6e-4\" max_iterations=\"17\" print_level=\"2\"/>\n"
        "</optimization>\n");
    expectEveryTableAttributeUsed(study_schema::optimizationTables(), {path});

    const OptimizationStudy s = readOptimization(path);
    EXPECT_EQ(s.fidelity, "reduced");
    EXPECT_EQ(s.verify, "reduced");
    EXPECT_EQ(s.overrides, std::vector<std::string>{"simulation@t_end=3.2 s"});
    ASSERT_EQ(s.variables.size(), 1u);
    EXPECT_NEAR(s.variables[0].start, 36 * M_PI / 180, 1e-12);
    EXPECT_NEAR(s.variables[0].scale, 4 * M_PI / 180, 1e-12);
    ASSERT_EQ(s.objective.size(), 7u);
    EXPECT_EQ(s.objective[0].metrics[0].event, "stroke_end");
    EXPECT_DOUBLE_EQ(s.objective[0].metrics[0].at, 0.3);
    EXPECT_DOUBLE_EQ(s.objective[0].scale, 0.5);
    EXPECT_EQ(s.objective[1].metrics[0].key, "end_speed_mps");
    EXPECT_DOUBLE_EQ(s.objective[1].values[0], 70);
    EXPECT_EQ(s.objective[2].kind, ObjectiveTerm::Kind::Profile);
    EXPECT_EQ(s.objective[2].metrics[0].event, "release");
    EXPECT_DOUBLE_EQ(s.objective[2].metrics[0].at, 0.5);
    EXPECT_DOUBLE_EQ(s.objective[2].values[0], 2);
    EXPECT_DOUBLE_EQ(s.objective[3].scale, 100e3);
    EXPECT_EQ(s.objective[4].kind, ObjectiveTerm::Kind::Maximize);
    EXPECT_EQ(s.objective[4].metrics[0].event, "liftoff");
    EXPECT_EQ(s.objective[5].kind, ObjectiveTerm::Kind::Minimize);
    EXPECT_EQ(s.objective[5].metrics[0].event, "separation");
    EXPECT_DOUBLE_EQ(s.objective[5].metrics[0].at, 0.2);
    EXPECT_EQ(s.objective[6].metrics[0].key, "end_speed_mps");
    EXPECT_DOUBLE_EQ(s.objective[6].scale, 10);
    ASSERT_EQ(s.constraints.size(), 2u);
    EXPECT_DOUBLE_EQ(s.constraints[0].lower, 1e3);
    EXPECT_DOUBLE_EQ(s.constraints[0].upper, 360e3);
    EXPECT_DOUBLE_EQ(s.constraints[0].scale, 50e3);
    EXPECT_DOUBLE_EQ(s.constraints[1].metric.at, 0.8);
    EXPECT_EQ(s.settings.scheme, DifferenceScheme::Forward);
    EXPECT_DOUBLE_EQ(s.settings.relative_step, 0.02);
    EXPECT_DOUBLE_EQ(s.settings.tolerance, 2e-4);
    EXPECT_DOUBLE_EQ(s.settings.acceptable_tolerance, 3e-3);
    EXPECT_EQ(s.settings.acceptable_iterations, 4);
    EXPECT_DOUBLE_EQ(s.settings.acceptable_objective_change, 5e-5);
    EXPECT_DOUBLE_EQ(s.settings.constraint_tolerance, 6e-4);
    EXPECT_EQ(s.settings.max_iterations, 17);
    EXPECT_EQ(s.settings.print_level, 2);
}

// The readers' refusals of a mixture of forms the tables admit together.
TEST(StudySchema, TheReadersRefuseMixturesOfFormsTheTablesAdmitTogether) {
    const auto optimization = [&](const std::string& name, const std::string& term) {
        return scratchFile(name + ".xml", "<?xml version=\"1.0\"?>\n<optimization model=\"" + kModel + "\">\n"
                                          "  <variable path=\"launch_bar@angle\" lower=\"30 deg\" upper=\"50 deg\"/>\n"
                                          "  <objective>\n" + term + "\n  </objective>\n</optimization>\n");
    };
    const auto study = [&](const std::string& name, const std::string& body) {
        return scratchFile(name + ".xml", "<?xml version=\"1.0\"?>\n<study model=\"" + kModel + "\">\n" + body +
                                              "\n</study>\n");
    };
    const auto says = [](const std::function<void()>& read, const std::string& fragment, int line) {
        try {
            read();
            ADD_FAILURE() << "taken; expected '" << fragment << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line, line) << e.what();
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    const std::string both = optimization(
        "both_forms", "    <minimize metric=\"max_nlg_force_N\" series=\"pitch_deg\" at=\"1 s\" scale=\"1 kN\"/>");
    says([&] { readOptimization(both); }, "takes metric=\"...\", or series=\"...\" with event and at, not both", 5);
    const std::string timed_key = optimization("timed_key", "    <minimize metric=\"max_nlg_force_N\" at=\"1 s\" scale=\"1 kN\"/>");
    says([&] { readOptimization(timed_key); }, "attribute 'at' goes with series=", 5);
    const std::string values_and_range = study(
        "values_and_range", "  <grid>\n    <axis path=\"launch_bar@angle\" values=\"35 deg\" from=\"35 deg\"/>\n  </grid>");
    says([&] { readStudy(values_and_range); }, "takes values, or from, to and points, not both (drop 'from')", 4);
    const std::string lhs_points = study("lhs_points", "  <latin_hypercube samples=\"3\">\n"
                                                       "    <axis path=\"launch_bar@angle\" from=\"35 deg\" to=\"45 deg\" points=\"3\"/>\n"
                                                       "  </latin_hypercube>");
    says([&] { readStudy(lhs_points); }, "takes from and to, not points", 4);
}

}  // namespace
}  // namespace catapult
