#include "model/schema_xsd.h"

#include "model/schema.h"

#include <set>
#include <sstream>

namespace catapult::schema {
namespace {

// Text for XML: the five markup characters as references, and no "--"
// (which a comment would not hold; documentation is element text, but the
// files we write stay free of it either way).
std::string xmlText(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

const char* kindType(Kind k) {
    switch (k) {
        case Kind::Real: return "catapult_quantity";
        case Kind::Integer: return "catapult_integer";
        default: return "xs:string";
    }
}

std::string documentation(const Attribute& a) {
    std::string d = a.meaning;
    if (!a.unit_note.empty())
        d += ". Unit: " + a.unit_note;
    else if (a.kind == Kind::Real)
        d += ". Unit: " + (a.unit.empty() ? std::string("dimensionless") : a.unit);
    const std::string allowed = a.allowed();
    // A number's range only where the table has one ("any" says nothing).
    if (!allowed.empty() && allowed != "any" && allowed != "text") d += ". Allowed: " + allowed;
    d += a.required ? std::string(". Required.") : ". Default: " + a.defaultText() + ".";
    return d;
}

}  // namespace

std::string xsd(const std::vector<const Element*>& tables, const std::string& kind) {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- The catapult " << kind << " file's XML Schema, generated from the reader's own tables by\n"
         "     catapult schema " << kind << ". The reader checks more (units, ranges, cross-checks). -->\n"
         "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">\n"
         "  <xs:element name=\"" << tables.front()->name << "\" type=\"" << tables.front()->name << "_type\"/>\n"
         "  <!-- A number, optionally with a unit: 20000 kg, 3.0e-4 m^2, 35 deg, 0.30 -->\n"
         "  <xs:simpleType name=\"catapult_quantity\">\n"
         "    <xs:restriction base=\"xs:string\">\n"
         "      <xs:pattern value=\"\\s*[+\\-]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][+\\-]?[0-9]+)?(\\s*\\S.*)?\"/>\n"
         "    </xs:restriction>\n"
         "  </xs:simpleType>\n"
         "  <xs:simpleType name=\"catapult_integer\">\n"
         "    <xs:restriction base=\"xs:string\">\n"
         "      <xs:pattern value=\"\\s*[+\\-]?[0-9]+\\s*\"/>\n"
         "    </xs:restriction>\n"
         "  </xs:simpleType>\n";
    for (const Element* e : tables) {
        x << "  <xs:complexType name=\"" << e->name << "_type\">\n"
          << "    <xs:annotation><xs:documentation>" << xmlText(e->meaning) << "</xs:documentation></xs:annotation>\n";
        if (!e->children.empty()) {
            x << "    <xs:choice minOccurs=\"0\" maxOccurs=\"unbounded\">\n";
            for (const std::string& c : e->children)
                x << "      <xs:element name=\"" << c << "\" type=\"" << c << "_type\"/>\n";
            x << "    </xs:choice>\n";
        }
        for (const Attribute& a : e->attributes) {
            x << "    <xs:attribute name=\"" << a.name << "\" use=\"" << (a.required ? "required" : "optional") << "\"";
            const bool words = (a.kind == Kind::Choice || a.kind == Kind::Key) && !a.choices.empty();
            if (!words) x << " type=\"" << kindType(a.kind) << "\"";
            x << ">\n      <xs:annotation><xs:documentation>" << xmlText(documentation(a))
              << "</xs:documentation></xs:annotation>\n";
            if (words) {
                // The reader trims the value: so does the schema's token.
                x << "      <xs:simpleType>\n        <xs:restriction base=\"xs:token\">\n";
                std::set<std::string> seen;
                for (const std::string& c : a.choices)
                    if (seen.insert(c).second) x << "          <xs:enumeration value=\"" << xmlText(c) << "\"/>\n";
                x << "        </xs:restriction>\n      </xs:simpleType>\n";
            }
            x << "    </xs:attribute>\n";
        }
        x << "  </xs:complexType>\n";
    }
    x << "</xs:schema>\n";
    return x.str();
}

std::string modelXsd() { return xsd(elements(), "model"); }

}  // namespace catapult::schema
