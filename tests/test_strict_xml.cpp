// Strict XML (model/strict_xml.h): what the readers accept, every strict
// parser accepts. Each breach of well-formedness that tinyxml2 lets through
// is refused with its line and what to write instead, and libxml2's xmllint
// refuses the same file (so the rules are XML's, not ours); the valid corner
// cases pass both. Every XML file the repository ships passes xmllint and
// the readers' check, and a model edited with values full of markup
// characters stays well-formed.
#include "model/errors.h"
#include "model/reader.h"
#include "model/schema.h"
#include "model/schema_xsd.h"
#include "model/strict_xml.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scratch_files.h"
#include "tests/shell_command.h"

namespace catapult {
namespace {

using test_files::Command;
using test_files::haveXmllint;
using test_files::shell;

// xmllint's verdict on a text, through a scratch file.
Command xmllint(const std::string& text, const std::string& name) {
    const std::string path = test_files::scratch("strict_xml", name).string();
    std::ofstream(path, std::ios::binary) << text;
    return shell("xmllint --noout '" + path + "'");
}

constexpr const char* kDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

struct Breach {
    const char* name;
    std::string text;
    int line;
    const char* says;  // a fragment of the message
    bool xml_rule = true;  // a rule of XML (else the readers': UTF-8 only, what tinyxml2 reads)
};

std::vector<Breach> breaches() {
    const std::string d = kDeclaration;
    return {
        {"double hyphen in a comment", d + "<a>\n<!-- see --pin-only -->\n</a>\n", 3, "holds \"--\""},
        {"comment ending in a hyphen", d + "<a>\n<!-- a note --->\n</a>\n", 3, "--"},
        {"unknown entity in text", d + "<a>\nR&D\n</a>\n", 3, "'&' begins no reference"},
        {"unknown entity in an attribute", d + "<a\n b=\"&nbsp;\"/>\n", 3, "'&' begins no reference"},
        {"bare ampersand in an attribute", d + "<a b=\"x & y\"/>\n", 2, "'&' begins no reference"},
        {"'<' in an attribute", d + "<a b=\"1 < 2\"/>\n", 2, "unescaped '<' inside an attribute value"},
        {"control character", d + "<a>\n\x01\n</a>\n", 3, "U+0001"},
        {"declaration not first", "\n\n" + d + "<a/>\n", 3, "very first characters"},
        {"not UTF-8", d + "<a>\n<!-- caf\xE9 -->\n</a>\n", 3, "not UTF-8"},
        {"a binary file", std::string("\x7f" "ELF\x02\x01\x01\x00\x00\x00", 10) + std::string(20, '\0'), 1,
         "not an XML file"},
        {"text, not XML", "mass = 20000 kg\n", 1, "not an XML file"},
        {"another encoding declared", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<a/>\n", 1, "UTF-8 only",
         false},
    };
}

TEST(StrictXml, RefusesWhatStrictParsersRefuseWithLineAndRemedy) {
    for (const Breach& b : breaches()) {
        SCOPED_TRACE(b.name);
        try {
            requireStrictXml(b.text, "m.xml");
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file, "m.xml");
            EXPECT_EQ(e.line, b.line) << e.what();
            EXPECT_NE(e.detail.find(b.says), std::string::npos) << e.what();
        }
    }
}

TEST(StrictXml, XmllintRefusesTheSameFiles) {
    ASSERT_TRUE(haveXmllint()) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    int k = 0;
    for (const Breach& b : breaches()) {
        if (!b.xml_rule) continue;
        const Command c = xmllint(b.text, "strict_breach_" + std::to_string(k++) + ".xml");
        EXPECT_NE(c.status, 0) << b.name << ": xmllint accepts it, so our reader need not refuse it";
    }
}

// Valid corner cases: both accept them.
std::vector<std::pair<const char*, std::string>> validCases() {
    const std::string d = kDeclaration;
    return {
        {"byte order mark", "\xEF\xBB\xBF" + d + "<a/>\n"},
        {"no declaration", "<a/>\n"},
        {"references", d + "<a b=\"&amp;&lt;&gt;&quot;&apos;&#65;&#x42;\">&amp; &#10;</a>\n"},
        {"single hyphens and an empty comment", d + "<a><!-- a - b -x- --><!----></a>\n"},
        {"'>' in an attribute", d + "<a b=\"x > y\" c='\"q\"'/>\n"},
        {"markup characters in CDATA", d + "<a><![CDATA[ x & y < z -- ]]></a>\n"},
        {"UTF-8 text", d + "<a b=\"20 \xC2\xB0\">\xCE\xB2 = 4 \xC2\xB5s</a>\n"},
        {"carriage returns and tabs", d + "<a>\r\n\t<b/>\r\n</a>\r\n"},
        {"processing instruction after the declaration", d + "<?editor hint?>\n<a/>\n"},
    };
}

TEST(StrictXml, AcceptsValidCornerCasesAsXmllintDoes) {
    const bool lint = haveXmllint();
    EXPECT_TRUE(lint) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    int k = 0;
    for (const auto& [name, text] : validCases()) {
        SCOPED_TRACE(name);
        EXPECT_NO_THROW(requireStrictXml(text, "m.xml"));
        if (lint) {
            EXPECT_EQ(xmllint(text, "strict_valid_" + std::to_string(k++) + ".xml").status, 0);
        }
    }
}

TEST(StrictXml, TheModelReaderRefusesADoubleHyphenInAComment) {
    std::string model = test_files::readFile(test_files::kDefaultModelPath);
    const std::size_t root = model.find("<catapult_model");
    const std::size_t at = model.find('>', root) + 1;
    const int line = 1 + static_cast<int>(std::count(model.begin(), model.begin() + at, '\n')) + 1;
    model.insert(at, "\n<!-- calibrated with catapult calibrate --pin-only -->");
    try {
        ModelDocument::parse(model, "edited.xml");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, line) << e.what();
        EXPECT_NE(e.detail.find("\"--\""), std::string::npos) << e.what();
    }
}

TEST(StrictXml, EveryShippedXmlFileIsWellFormed) {
    ASSERT_TRUE(haveXmllint()) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    const Command files = shell("git -C '" + std::string(CATAPULT_SOURCE_DIR) + "' ls-files '*.xml'");
    ASSERT_EQ(files.status, 0) << files.output;
    std::istringstream list(files.output);
    std::string file;
    int count = 0;
    while (std::getline(list, file)) {
        if (file.empty()) continue;
        ++count;
        const std::string path = std::string(CATAPULT_SOURCE_DIR) + "/" + file;
        const Command c = shell("xmllint --noout '" + path + "'");
        EXPECT_EQ(c.status, 0) << file << ": " << c.output;
        EXPECT_NO_THROW(requireStrictXml(test_files::readFile(path), file)) << file;
    }
    EXPECT_GE(count, 5) << "the repository ships models and studies";
}

TEST(StrictXml, EditedValuesFullOfMarkupCharactersKeepTheModelWellFormed) {
    ModelDocument doc = ModelDocument::load(test_files::kDefaultModelPath);
    const std::string value = "a&b<c>d\"e'f--g";
    doc.set("holdback/release_element@pin_calibration", value);
    EXPECT_EQ(doc.get("holdback/release_element@pin_calibration"), value);
    EXPECT_NO_THROW(requireStrictXml(doc.text(), "edited.xml"));
    if (haveXmllint()) {
        const Command c = xmllint(doc.text(), "strict_edited.xml");
        EXPECT_EQ(c.status, 0) << c.output;
    }
    // A value XML cannot hold at all is refused, naming the path.
    try {
        doc.set("holdback/release_element@pin_calibration", "a\x01" "b");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(e.detail.find("U+0001"), std::string::npos) << e.what();
        EXPECT_NE(e.detail.find("pin_calibration"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// The model file's XSD (catapult schema model): well-formed, every shipped
// model valid against it (and the reader taking a model that names it as an
// editor would), and what it is for, refusing a misspelled attribute, a word
// outside a choice and a number that is no number, each at its line.
TEST(ModelSchema, ShippedModelsValidateAndMistakesAreCaught) {
    ASSERT_TRUE(haveXmllint()) << "xmllint is missing: scripts/setup.sh installs it (libxml2-utils)";
    const std::string xsd = test_files::scratch("strict_xml", "catapult-model.xsd").string();
    std::ofstream(xsd) << schema::modelXsd();
    EXPECT_EQ(shell("xmllint --noout '" + xsd + "'").status, 0);
    for (const char* model : {"uav20t.xml", "uav20t_seed_replica.xml"}) {
        const std::string path = std::string(CATAPULT_SOURCE_DIR) + "/data/models/" + model;
        const Command c = shell("xmllint --noout --schema '" + xsd + "' '" + path + "'");
        EXPECT_EQ(c.status, 0) << model << ": " << c.output;
    }
    const std::string text = test_files::readFile(test_files::kDefaultModelPath);
    auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
        std::string t = text;
        const std::size_t at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        t.replace(at, from.size(), to);
        const std::string path = test_files::scratch("strict_xml", name).string();
        std::ofstream(path) << t;
        // xmllint names the line where the element's start tag ends.
        const std::size_t tag = t.find('>', at);
        const int line = 1 + static_cast<int>(std::count(t.begin(), t.begin() + tag, '\n'));
        return std::make_pair(path, line);
    };
    struct Mistake {
        const char* name;
        const char* from;
        const char* to;
        const char* says;
    };
    for (const Mistake& m : {Mistake{"misspelled.xml", "orifice_area=", "orifice_aera=", "'orifice_aera' is not allowed"},
                             Mistake{"not_a_choice.xml", "fidelity=\"full\"", "fidelity=\"fulll\"", "'fulll'"},
                             Mistake{"not_a_number.xml", "mass=\"20000 kg\"", "mass=\"heavy\"", "'heavy'"}}) {
        const auto [path, line] = variant(m.name, m.from, m.to);
        const Command c = shell("xmllint --noout --schema '" + xsd + "' '" + path + "'");
        EXPECT_NE(c.status, 0) << m.name;
        EXPECT_NE(c.output.find(":" + std::to_string(line) + ":"), std::string::npos) << c.output;
        EXPECT_NE(c.output.find(m.says), std::string::npos) << c.output;
    }
    // Named in the root as an editor would: valid, and the reader takes it.
    const auto [named, line] =
        variant("names_schema.xml", "<catapult_model version=\"1\"",
                "<catapult_model xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
                "xsi:noNamespaceSchemaLocation=\"catapult-model.xsd\" version=\"1\"");
    (void)line;
    EXPECT_EQ(shell("xmllint --noout --schema '" + xsd + "' '" + named + "'").status, 0);
    EXPECT_NO_THROW(loadModel(named));
    // Every element table has its type, with its meaning as documentation.
    for (const schema::Element* e : schema::elements()) {
        EXPECT_NE(schema::modelXsd().find("<xs:complexType name=\"" + e->name + "_type\">"), std::string::npos)
            << e->name;
    }
}

}  // namespace
}  // namespace catapult

namespace catapult {
namespace {

// A folder or a device named as a model or study is refused at once (a
// device such as /dev/zero would otherwise be read without end).
TEST(StrictXml, AFolderOrADeviceIsNoModelFile) {
    for (const std::string& path : {std::string("/dev/zero"), std::string(CATAPULT_SOURCE_DIR) + "/data"}) {
        try {
            ModelDocument::load(path);
            ADD_FAILURE() << path << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(e.detail.find("not a regular file"), std::string::npos) << e.what();
        }
        EXPECT_THROW(readStrictXmlFile(path, "study file"), InputError) << path;
    }
}

}  // namespace
}  // namespace catapult
