// Editing a model by path (catapult get / set / --set): every contract path
// of interfaces.md reads back as written, and a set changes only the value's
// characters, so comments, attribute order and layout survive byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "model/errors.h"
#include "model/reader.h"
#include "tests/model_input_errors.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

ModelDocument defaultDocument() { return ModelDocument::load(kModel); }

/// `text` with the first `from` replaced by `to` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// The message of the InputError that `f` throws ("" and a failure if none).
template <class F>
std::string inputError(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

TEST(ModelEditor, GetsEveryContractPathAsWritten) {
    const ModelDocument doc = defaultDocument();
    EXPECT_EQ(doc.get("aircraft@mass"), "20000 kg");
    EXPECT_EQ(doc.get("launch_bar@angle"), "35 deg");
    EXPECT_EQ(doc.get("holdback/release_element@fracture_strain"), "0.30");
    EXPECT_EQ(doc.get("gear[nose]/oleo@orifice_area"), "3.0e-4 m^2");
    EXPECT_EQ(doc.get("gear[main_left]/oleo@orifice_area"), "4.0e-4 m^2");
    EXPECT_EQ(doc.get("gear[main_right]/oleo@orifice_area"), "4.0e-4 m^2");
    EXPECT_EQ(doc.get("deck@wind_over_deck"), "0 kn");
    EXPECT_EQ(doc.get("simulation@t_end"), "5.0 s");
    EXPECT_EQ(doc.get("simulation@fidelity"), "full");
}

TEST(ModelEditor, PathSpellings) {
    const ModelDocument doc = defaultDocument();
    EXPECT_EQ(doc.get("/launch_bar@angle"), "35 deg");
    EXPECT_EQ(doc.get("catapult_model/launch_bar@angle"), "35 deg");
    EXPECT_EQ(doc.get(" gear[nose] / oleo @ orifice_area "), "3.0e-4 m^2");
    EXPECT_EQ(doc.get("@version"), "1");
    EXPECT_EQ(doc.get("aircraft/aero/point[6]@CL"), "0.0500");  // repeated, unnamed: 1-based index
    EXPECT_EQ(doc.get("gear[nose]@wheels"), "2");
}

TEST(ModelEditor, GetOfAnAbsentAttributeGivesItsDefault) {
    const ModelDocument doc = defaultDocument();
    EXPECT_EQ(doc.get("deck@gravity"), "9.80665 m/s^2");
    EXPECT_EQ(doc.get("gear[nose]/oleo@p_atm"), "101.325 kPa");
    EXPECT_EQ(doc.get("catapult/profile@hold_force"), "0 kN");
}

TEST(ModelEditor, ReleaseElementDefaultsFollowTheMaterial) {
    std::string text = defaultDocument().text();
    text = replaced(text, "material=\"steel\"", "material=\"seed_replica\"");
    text = replaced(text, " density=\"7850 kg/m^3\" E=\"205 GPa\"", "");
    const ModelDocument doc = ModelDocument::parse(text, "replica.xml");
    EXPECT_EQ(doc.get("holdback/release_element@density"), "2700 kg/m^3");
    EXPECT_EQ(doc.get("holdback/release_element@E"), "70 GPa");
}

TEST(ModelEditor, GetOfAnElementGivesItsXml) {
    const std::string xml = defaultDocument().get("launch_bar");
    EXPECT_EQ(xml.rfind("<launch_bar ", 0), 0u) << xml;
    EXPECT_NE(xml.find("angle=\"35 deg\""), std::string::npos) << xml;
}

TEST(ModelEditor, SetChangesOnlyTheValueCharacters) {
    ModelDocument doc = defaultDocument();
    const std::string before = doc.text();
    doc.set("gear[nose]/oleo@orifice_area", "2.1e-4 m^2");
    // The nose gear is the first gear in the file.
    const std::string expected = replaced(before, "orifice_area=\"3.0e-4 m^2\"", "orifice_area=\"2.1e-4 m^2\"");
    EXPECT_EQ(doc.text(), expected);
    EXPECT_EQ(doc.get("gear[nose]/oleo@orifice_area"), "2.1e-4 m^2");
    EXPECT_DOUBLE_EQ(readModel(doc).gear("nose").oleo.orifice_area, 2.1e-4);
}

TEST(ModelEditor, SetOfEveryContractPathKeepsEverythingElse) {
    ModelDocument doc = defaultDocument();
    std::string expected = doc.text();
    const struct {
        const char* path;
        const char* old_attribute;
        const char* value;
    } edits[] = {
        {"aircraft@mass", "mass=\"20000 kg\"", "21 t"},
        {"launch_bar@angle", "angle=\"35 deg\"", "45deg"},
        {"holdback/release_element@fracture_strain", "fracture_strain=\"0.30\"", "0.27"},
        {"deck@wind_over_deck", "wind_over_deck=\"0 kn\"", "15 kn"},
        {"simulation@t_end", "t_end=\"5.0 s\"", "4.5 s"},
        {"simulation@fidelity", "fidelity=\"full\"", "reduced"},
    };
    for (const auto& e : edits) {
        doc.set(e.path, e.value);
        const std::string name = std::string(e.old_attribute).substr(0, std::string(e.old_attribute).find('='));
        expected = replaced(expected, e.old_attribute, name + "=\"" + e.value + "\"");
        EXPECT_EQ(doc.get(e.path), e.value);
    }
    doc.set("gear[main_right]/oleo@orifice_area", "5e-4 m^2");
    // The right main gear's orifice is the third in the file.
    const std::string needle = "orifice_area=\"4.0e-4 m^2\"";
    const std::size_t second = expected.find(needle, expected.find(needle) + 1);
    expected.replace(second, needle.size(), "orifice_area=\"5e-4 m^2\"");
    EXPECT_EQ(doc.text(), expected);

    const ModelSpec m = readModel(doc);
    EXPECT_DOUBLE_EQ(m.aircraft.mass, 21000.0);
    EXPECT_DOUBLE_EQ(m.holdback.element.fracture_strain, 0.27);
    EXPECT_EQ(m.simulation.fidelity, Fidelity::Reduced);
    EXPECT_DOUBLE_EQ(m.gear("main_left").oleo.orifice_area, 4.0e-4);
    EXPECT_DOUBLE_EQ(m.gear("main_right").oleo.orifice_area, 5.0e-4);
}

TEST(ModelEditor, SetOfAnAbsentAttributeAddsItAtTheEndOfTheStartTag) {
    ModelDocument doc = defaultDocument();
    const std::string before = doc.text();
    doc.set("deck@gravity", "9.81 m/s^2");
    EXPECT_EQ(doc.text(), replaced(before, "bow_radius=\"2 m\"/>", "bow_radius=\"2 m\" gravity=\"9.81 m/s^2\"/>"));
    EXPECT_DOUBLE_EQ(readModel(doc).deck.gravity, 9.81);

    // A start tag over several lines: the attribute goes after the last one.
    doc.set("gear[nose]/oleo@p_atm", "100 kPa");
    EXPECT_NE(doc.text().find("stop_damping=\"65 kN*s/m\" p_atm=\"100 kPa\"/>"), std::string::npos);
    EXPECT_DOUBLE_EQ(readModel(doc).gear("nose").oleo.p_atm, 1e5);
    EXPECT_DOUBLE_EQ(readModel(doc).gear("main_left").oleo.p_atm, 101325.0);
}

TEST(ModelEditor, SetCreatesAbsentElements) {
    const std::string base = defaultDocument().text();
    {
        ModelDocument doc = ModelDocument::parse(replaced(base, "    <brake force=\"1.0 MN\"/>\n", ""), "m.xml");
        doc.set("catapult/brake@force", "2 MN");
        EXPECT_NE(doc.text().find("rise_time=\"0.2 s\"/>\n    <brake force=\"2 MN\"/>\n  </catapult>"), std::string::npos)
            << doc.text();
        EXPECT_DOUBLE_EQ(readModel(doc).catapult.brake.force, 2e6);
    }
    {
        // A self-closing parent opens up.
        std::string text = base;
        const std::size_t begin = text.find("<holdback ");
        const std::size_t end = text.find("</holdback>") + std::string("</holdback>").size();
        text.replace(begin, end - begin, "<holdback length=\"1.2 m\"/>");
        ModelDocument doc = ModelDocument::parse(text, "m.xml");
        doc.set("holdback/release_element@fracture_strain", "0.33");
        EXPECT_NE(doc.text().find("  <holdback length=\"1.2 m\">\n    <release_element fracture_strain=\"0.33\"/>\n  </holdback>"),
                  std::string::npos)
            << doc.text();
        EXPECT_DOUBLE_EQ(readModel(doc).holdback.element.fracture_strain, 0.33);
    }
}

TEST(ModelEditor, SetKeepsQuotesAndEscapes) {
    ModelDocument doc = ModelDocument::parse(
        "<catapult_model>\n  <!-- keep me -->\n  <deck bow_x = '120 m'  bow_radius=\"2 m\" />\n</catapult_model>\n", "s.xml");
    doc.set("deck@bow_x", "115 m");
    EXPECT_EQ(doc.text(), "<catapult_model>\n  <!-- keep me -->\n  <deck bow_x = '115 m'  bow_radius=\"2 m\" />\n</catapult_model>\n");
    doc.set("deck@wind_over_deck", "10 kn");
    EXPECT_EQ(doc.text(),
              "<catapult_model>\n  <!-- keep me -->\n  <deck bow_x = '115 m'  bow_radius=\"2 m\" wind_over_deck=\"10 kn\" />\n"
              "</catapult_model>\n");
}

TEST(ModelEditor, BadPathsAreRejectedWithWhatIsAllowed) {
    ModelDocument doc = defaultDocument();
    const std::string before = doc.text();
    EXPECT_NE(inputError([&] { doc.get("gear[nose]/olo@orifice_area"); }).find("did you mean <oleo>?"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("launch_bar@angel"); }).find("did you mean 'angle'?"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("gear/oleo@orifice_area"); }).find("gear[nose], gear[main_left], gear[main_right]"),
              std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("gear[tail]/oleo@orifice_area"); }).find("allowed: nose, main_left, main_right"),
              std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("lanch_bar@angle"); }).find("did you mean <launch_bar>?"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("launch_bar[1]@angle"); }).find("occurs once"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.get("aircraft/aero/point[0]@CL"); }).find("N from 1 to 21"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("launch_bar", "1"); }).find("name an attribute"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("gear[nose]@name", "tail"); }).find("cannot be changed"), std::string::npos);
    const std::string m = inputError([&] { doc.set("gear[nose]/olo@orifice_area", "1e-4 m^2"); });
    EXPECT_EQ(m.rfind(kModel + ": error: path 'gear[nose]/olo@orifice_area': unknown element <olo> in <gear>", 0), 0u) << m;
    EXPECT_EQ(doc.text(), before);
}

TEST(ModelEditor, BadValuesAreRejectedAndNothingChanges) {
    ModelDocument doc = defaultDocument();
    const std::string before = doc.text();
    const std::string unit = inputError([&] { doc.set("deck@wind_over_deck", "15 kN"); });
    EXPECT_NE(unit.find("force (N)"), std::string::npos) << unit;
    EXPECT_NE(unit.find("speed (m/s)"), std::string::npos) << unit;
    EXPECT_NE(inputError([&] { doc.set("gear[nose]/oleo@orifice_area", "-3e-4 m^2"); }).find("-3e-4 m^2 is not > 0"),
              std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("launch_bar@angle", "20deg"); }).find("20deg is not >= 30 deg; allowed [30, 55] deg"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("simulation@fidelity", "ful"); }).find("did you mean 'full'?"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("gear[nose]@wheels", "3"); }).find("3 is not in [1, 2]"), std::string::npos);
    EXPECT_NE(inputError([&] { doc.set("aircraft@mass", "heavy"); }).find("does not start with a number"), std::string::npos);
    EXPECT_EQ(doc.text(), before);
}

TEST(ModelEditor, CopiesAreIndependent) {
    const ModelDocument original = defaultDocument();
    ModelDocument copy = original;
    copy.set("launch_bar@angle", "50 deg");
    EXPECT_EQ(original.get("launch_bar@angle"), "35 deg");
    EXPECT_EQ(copy.get("launch_bar@angle"), "50 deg");
    EXPECT_EQ(copy.name(), original.name());
}

TEST(ModelEditor, SaveWritesTheTextAndReloads) {
    ModelDocument doc = defaultDocument();
    doc.set("launch_bar@angle", "40 deg");
    const std::string path = ::testing::TempDir() + "catapult_editor_test.xml";
    doc.save(path);
    const ModelDocument back = ModelDocument::load(path);
    EXPECT_EQ(back.text(), doc.text());
    EXPECT_EQ(back.get("launch_bar@angle"), "40 deg");
    std::remove(path.c_str());
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

TEST(ModelEditor, SetRowsReplacesTheRowsAndKeepsEverythingElse) {
    // On the default model without its calibration rows.
    ModelDocument doc = ModelDocument::parse(test_models::uncalibratedText(), kModel);
    const std::string before = doc.text();
    doc.setRows("gear[nose]/tyre", "load_point",
                {"deflection=\"0 mm\" load=\"0 kN\"", "deflection=\"20 mm\" load=\"30 kN\"", "deflection=\"50 mm\" load=\"90 kN\""});
    ModelSpec m = readModel(doc);
    ASSERT_EQ(m.gear("nose").tyre.table_load.size(), 3u);
    EXPECT_DOUBLE_EQ(m.gear("nose").tyre.table_load[2], 90e3);
    EXPECT_TRUE(m.gear("main_left").tyre.table_load.empty());
    // Again, with other rows: the old ones go, nothing else moves.
    doc.setRows("gear[nose]/tyre", "load_point", {"deflection=\"0 mm\" load=\"0 kN\"", "deflection=\"30 mm\" load=\"50 kN\""});
    m = readModel(doc);
    ASSERT_EQ(m.gear("nose").tyre.table_load.size(), 2u);
    EXPECT_DOUBLE_EQ(m.gear("nose").tyre.table_deflection[1], 0.030);
    doc.setRows("gear[nose]/tyre", "load_point", {});
    EXPECT_EQ(doc.text(), before) << "removing every row gives the file back byte for byte";
}

TEST(ModelEditor, SetRowsRefusesRowsTheSchemaRejects) {
    ModelDocument doc = defaultDocument();
    const std::string before = doc.text();
    EXPECT_THROW(doc.setRows("gear[nose]/tyre", "load_point", {"deflection=\"20 mm\" load=\"-5 kN\"", "deflection=\"30 mm\" load=\"9 kN\""}),
                 InputError);
    EXPECT_EQ(doc.text(), before);
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// Rows valid only together (the release element's backbone and fracture
// rows) are replaced in one edit, in the order given, before <fe_pin>.
TEST(ModelEditor, SetRowsOfSeveralKindsAtOnce) {
    ModelDocument doc = ModelDocument::load(std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml");
    const std::string path = "holdback/release_element";
    doc.setRows(path, {{"pull_point", {"elongation=\"0 mm\" force=\"0 kN\"", "elongation=\"0.5 mm\" force=\"100 kN\""}},
                       {"fracture_point", {"fracture_strain=\"0.3\" elongation=\"0.4 mm\""}}});
    const ModelSpec m = readModel(doc);
    ASSERT_EQ(m.holdback.element.pull_force.size(), 2u);
    EXPECT_DOUBLE_EQ(m.holdback.element.pull_force[1], 100e3);
    ASSERT_EQ(m.holdback.element.fracture_elongation_row.size(), 1u);
    const std::string& t = doc.text();
    const std::size_t pull = t.find("<pull_point elongation=\"0.5 mm\""), frac = t.find("<fracture_point fracture_strain"),
                      pin = t.find("<fe_pin ");
    EXPECT_LT(pull, frac);
    EXPECT_LT(frac, pin);
    EXPECT_NE(t.find("<!-- Holdback: nose gear fitting"), std::string::npos) << "comments stay";
    // Each kind alone is checked with the rest of the file: backbone rows
    // without fracture rows are refused, and nothing changes.
    const std::string before = doc.text();
    EXPECT_THROW(doc.setRows(path, "fracture_point", {}), InputError);
    EXPECT_EQ(doc.text(), before);
}

}  // namespace
}  // namespace catapult
