#include "study/xml_input.h"

#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "model/errors.h"
#include "model/schema.h"
#include "model/units.h"

namespace catapult {

void XmlInput::fail(const tinyxml2::XMLElement* e, const std::string& detail) const {
    throw InputError(file_, e ? e->GetLineNum() : 0, detail);
}

void XmlInput::allow(const tinyxml2::XMLElement* e, const std::set<std::string>& attributes,
                     const std::set<std::string>& children) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        if (!attributes.count(a->Name()))
            fail(e, fmt::format("<{}> has no attribute '{}'{}", e->Name(), a->Name(),
                                attributes.empty() ? std::string(" (it takes none)")
                                                   : schema::suggest(a->Name(), {attributes.begin(), attributes.end()})));
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!children.count(c->Name()))
            fail(c, fmt::format("<{}> is not allowed in <{}>{}", c->Name(), e->Name(),
                                children.empty() ? std::string(" (it has no children)")
                                                 : schema::suggest(c->Name(), {children.begin(), children.end()}, true)));
}

namespace {

bool xmlOwn(std::string_view name) { return name.substr(0, 5) == "xmlns" || name.substr(0, 4) == "xsi:"; }

// A reader asking its table for an attribute the table lacks is the
// reader's mistake, not the user's.
const schema::Attribute& entry(const schema::Element& table, const char* attribute) {
    const schema::Attribute* a = table.attribute(attribute);
    if (!a) throw std::logic_error(std::string("<") + table.name + "> has no table entry '" + attribute + "'");
    return *a;
}

}  // namespace

void XmlInput::allow(const tinyxml2::XMLElement* e, const schema::Element& table) const {
    std::set<std::string> attributes, children(table.children.begin(), table.children.end());
    for (const std::string& a : table.attributeNames()) attributes.insert(a);
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        if (xmlOwn(a->Name())) attributes.insert(a->Name());
    allow(e, attributes, children);
}

int XmlInput::integer(const tinyxml2::XMLElement* e, const schema::Element& table, const char* attribute,
                      const std::string& why) const {
    const schema::Attribute* a = &entry(table, attribute);
    const std::string text = required(e, attribute, a->meaning);
    try {
        return schema::readInteger(*a, text);
    } catch (const units::ValueError& err) {
        fail(e, fmt::format("<{}> attribute '{}': {}{}", e->Name(), attribute, err.what(), why.empty() ? "" : " (" + why + ")"));
    }
}

double XmlInput::plainNumber(const tinyxml2::XMLElement* e, const schema::Element& table, const char* attribute) const {
    const schema::Attribute* a = &entry(table, attribute);
    const std::string text = required(e, attribute, a->meaning);
    try {
        return schema::readReal(*a, text);
    } catch (const units::ValueError& err) {
        fail(e, fmt::format("<{}> attribute '{}': {}", e->Name(), attribute, err.what()));
    }
}

std::string XmlInput::required(const tinyxml2::XMLElement* e, const char* attribute, const std::string& meaning) const {
    const char* v = e->Attribute(attribute);
    if (!v || trimmed(v).empty()) fail(e, fmt::format("<{}> attribute '{}' is required ({})", e->Name(), attribute, meaning));
    return trimmed(v);
}

std::string XmlInput::besideFile(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.is_absolute()) return p.lexically_normal().string();
    return (std::filesystem::path(file_).parent_path() / p).lexically_normal().string();
}

std::string trimmed(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

std::string xmlRootName(const std::string& path) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return {};
    const tinyxml2::XMLElement* root = doc.RootElement();
    return root ? root->Name() : std::string();
}

}  // namespace catapult
