// ModelDocument: the model file's raw text and its parse; model paths; edits
// of the raw text that keep comments and layout (reader.h).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <tinyxml2.h>

#include "model/reader.h"
#include "model/strict_xml.h"
#include "model/schema.h"
#include "model/units.h"
#include "subsystems/common/atomic_file.h"

namespace catapult {
namespace {

using tinyxml2::XMLElement;

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::string xmlErrorText(const tinyxml2::XMLDocument& doc) {
    const std::string name = doc.ErrorName();
    std::string what = "malformed XML";
    if (name == "XML_ERROR_EMPTY_DOCUMENT") what = "the file is empty (no XML element)";
    else if (name == "XML_ERROR_MISMATCHED_ELEMENT") what = "malformed XML: an end tag does not match its start tag";
    else if (name == "XML_ERROR_PARSING_ELEMENT") what = "malformed XML: an element is not closed properly (missing '>', '/>' or a quote)";
    else if (name == "XML_ERROR_PARSING_ATTRIBUTE") what = "malformed XML: a bad or repeated attribute (write name=\"value\" once)";
    else if (name == "XML_ERROR_PARSING_COMMENT") what = "malformed XML: a comment is not closed with -->";
    else if (name == "XML_ERROR_PARSING_TEXT") what = "malformed XML: bad text (an unescaped '<' or '&'?)";
    else if (name == "XML_ERROR_PARSING_DECLARATION") what = "malformed XML: bad <?xml ...?> declaration";
    // tinyxml2's own text ends with the element concerned, e.g. ": XMLElement name=aero".
    const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    const std::size_t colon = full.find(": ", full.find("Line number="));
    std::string where = colon == std::string::npos ? "" : ", " + full.substr(colon + 2);
    return what + " (" + name + where + ")";
}

// --- Model paths ----------------------------------------------------------

// One element along a model path; `element` is null where the file does not
// have it (its attributes then take their defaults).
struct Step {
    const schema::Element* spec = nullptr;
    const XMLElement* element = nullptr;
};

struct Resolved {
    std::vector<Step> steps;  // the root first
    const schema::Attribute* attribute = nullptr;

    const Step& last() const { return steps.back(); }
};

Resolved resolve(const tinyxml2::XMLDocument& doc, const std::string& file, const std::string& path,
                 const std::string& context) {
    const auto fail = [&](const std::string& what) -> InputError {
        return InputError(file, 0, context + ": " + what);
    };
    std::string_view p = trim(path);
    std::string_view attribute;
    if (const std::size_t at = p.find('@'); at != std::string_view::npos) {
        attribute = trim(p.substr(at + 1));
        p = trim(p.substr(0, at));
        if (attribute.empty()) throw fail("no attribute name after '@'");
        if (attribute.find_first_of("@/[]") != std::string_view::npos)
            throw fail("'" + std::string(attribute) + "' is not an attribute name");
    }
    if (!p.empty() && p.front() == '/') p.remove_prefix(1);

    Resolved r;
    r.steps.push_back({&schema::root(), doc.RootElement()});
    bool first = true;
    while (!p.empty()) {
        const std::size_t slash = p.find('/');
        std::string_view segment = trim(p.substr(0, slash));
        p = slash == std::string_view::npos ? std::string_view() : p.substr(slash + 1);
        if (segment.empty()) throw fail("empty element name (two '/' in a row?)");
        std::string_view key;
        bool has_key = false;
        if (const std::size_t open = segment.find('['); open != std::string_view::npos) {
            if (segment.back() != ']') throw fail("'" + std::string(segment) + "': missing ']'");
            key = trim(segment.substr(open + 1, segment.size() - open - 2));
            segment = trim(segment.substr(0, open));
            has_key = true;
        }
        if (first && segment == schema::root().name && !has_key) {
            first = false;
            continue;
        }
        first = false;
        const std::string name(segment);
        const Step& parent = r.steps.back();
        if (!parent.spec->allowsChild(name)) {
            throw fail("unknown element <" + name + "> in <" + parent.spec->name + ">" +
                       schema::suggest(name, parent.spec->children, true));
        }
        const schema::Element* spec = schema::find(name);
        const XMLElement* found = nullptr;
        if (spec->keyed) {
            const std::vector<std::string>& keys = spec->attribute("name")->choices;
            if (!has_key || key.empty()) {
                std::string forms;
                for (const std::string& k : keys) forms += (forms.empty() ? "" : ", ") + name + "[" + k + "]";
                throw fail("which <" + name + ">? write " + forms);
            }
            const std::string k(key);
            if (std::find(keys.begin(), keys.end(), k) == keys.end())
                throw fail("no <" + name + " name=\"" + k + "\">" + schema::suggest(k, keys));
            for (const XMLElement* c = parent.element ? parent.element->FirstChildElement(name.c_str()) : nullptr; c;
                 c = c->NextSiblingElement(name.c_str())) {
                const char* n = c->Attribute("name");
                if (n && k == n) {
                    found = c;
                    break;
                }
            }
            if (!found) throw fail("the model has no <" + name + " name=\"" + k + "\">");
        } else if (spec->repeated) {
            int count = 0;
            for (const XMLElement* c = parent.element ? parent.element->FirstChildElement(name.c_str()) : nullptr; c;
                 c = c->NextSiblingElement(name.c_str()))
                ++count;
            int index = 0;
            const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
            if (!has_key || ec != std::errc() || end != key.data() + key.size() || index < 1 || index > count) {
                throw fail("which <" + name + ">? write " + name + "[N] with N from 1 to " + std::to_string(count));
            }
            found = parent.element->FirstChildElement(name.c_str());
            for (int i = 1; i < index; ++i) found = found->NextSiblingElement(name.c_str());
        } else {
            if (has_key) throw fail("<" + name + "> occurs once: write '" + name + "' without [" + std::string(key) + "]");
            found = parent.element ? parent.element->FirstChildElement(name.c_str()) : nullptr;
        }
        r.steps.push_back({spec, found});
    }
    if (!attribute.empty()) {
        const std::string a(attribute);
        r.attribute = r.last().spec->attribute(a);
        if (!r.attribute) {
            throw fail("unknown attribute '" + a + "' of <" + r.last().spec->name + ">" +
                       schema::suggest(a, r.last().spec->attributeNames()));
        }
    }
    return r;
}

// The default of an attribute that is not written, as the user would write it.
std::string defaultText(const Resolved& r) {
    const schema::Attribute& a = *r.attribute;
    if (r.last().spec->name == "release_element" && a.kind == schema::Kind::Real) {
        const char* material = r.last().element ? r.last().element->Attribute("material") : nullptr;
        try {
            const std::string m = material ? std::string(trim(material)) : r.last().spec->attribute("material")->default_choice;
            return units::format(schema::releaseElementDefault(m, a.name), a.unit);
        } catch (const units::ValueError&) {
            // An unknown material is reported when the model is read; show the table default.
        }
    }
    return a.defaultText();
}

// --- The raw text: start tags located byte by byte ----------------------

struct AttributeSpan {
    std::string name;
    std::size_t value_begin = 0, value_end = 0;  // the characters between the quotes
    char quote = '"';
};

struct TagSpan {
    std::string name;
    std::size_t begin = 0;                  // '<'
    std::size_t name_end = 0;               // just past the element name
    std::size_t close = 0;                  // '>' or the '/' of "/>"
    bool self_closing = false;
    std::size_t end_tag = std::string::npos;  // '<' of "</name>"
    int line = 1;
    std::vector<AttributeSpan> attributes;
};

// Every element's start tag in document order (the order of a pre-order walk
// of the parse). The text has been parsed by tinyxml2, so it is well formed.
std::vector<TagSpan> scanTags(const std::string& text) {
    std::vector<TagSpan> tags;
    std::vector<std::size_t> open;
    std::size_t i = 0;
    int line = 1;
    const auto advance = [&](std::size_t to) {
        for (; i < to && i < text.size(); ++i)
            if (text[i] == '\n') ++line;
    };
    const auto skipPast = [&](std::string_view terminator) {
        const std::size_t k = text.find(terminator, i);
        if (k == std::string::npos) throw std::logic_error("model text: unterminated markup");
        advance(k + terminator.size());
    };
    const auto space = [&](std::size_t k) { return std::isspace(static_cast<unsigned char>(text[k])) != 0; };
    while (true) {
        const std::size_t lt = text.find('<', i);
        if (lt == std::string::npos) break;
        advance(lt);
        if (text.compare(i, 4, "<!--") == 0) {
            skipPast("-->");
        } else if (text.compare(i, 9, "<![CDATA[") == 0) {
            skipPast("]]>");
        } else if (text.compare(i, 2, "<?") == 0) {
            skipPast("?>");
        } else if (text.compare(i, 2, "<!") == 0) {  // DOCTYPE, with an optional [internal subset]
            std::size_t k = i + 2;
            int depth = 0;
            for (; k < text.size(); ++k) {
                if (text[k] == '[') ++depth;
                else if (text[k] == ']') --depth;
                else if (text[k] == '>' && depth <= 0) break;
            }
            advance(k + 1);
        } else if (text.compare(i, 2, "</") == 0) {
            if (!open.empty()) {
                tags[open.back()].end_tag = i;
                open.pop_back();
            }
            skipPast(">");
        } else {
            TagSpan t;
            t.begin = i;
            t.line = line;
            std::size_t p = i + 1;
            while (p < text.size() && !space(p) && text[p] != '/' && text[p] != '>') ++p;
            t.name = text.substr(i + 1, p - i - 1);
            t.name_end = p;
            for (;;) {
                while (p < text.size() && space(p)) ++p;
                if (p >= text.size()) throw std::logic_error("model text: unterminated start tag");
                if (text[p] == '>') {
                    t.close = p++;
                    break;
                }
                if (text[p] == '/') {
                    t.close = p;
                    t.self_closing = true;
                    p += 2;
                    break;
                }
                AttributeSpan a;
                const std::size_t name_begin = p;
                while (p < text.size() && !space(p) && text[p] != '=' && text[p] != '/' && text[p] != '>') ++p;
                a.name = text.substr(name_begin, p - name_begin);
                while (p < text.size() && space(p)) ++p;
                if (p >= text.size() || text[p] != '=') throw std::logic_error("model text: attribute without '='");
                ++p;
                while (p < text.size() && space(p)) ++p;
                a.quote = text[p];
                a.value_begin = p + 1;
                a.value_end = text.find(a.quote, a.value_begin);
                if (a.value_end == std::string::npos) throw std::logic_error("model text: unterminated attribute value");
                p = a.value_end + 1;
                t.attributes.push_back(std::move(a));
            }
            tags.push_back(std::move(t));
            if (!tags.back().self_closing) open.push_back(tags.size() - 1);
            advance(p);
        }
    }
    return tags;
}

// Position of `target` in a pre-order walk of the document's elements.
std::size_t preorderIndex(const tinyxml2::XMLDocument& doc, const XMLElement* target) {
    std::size_t index = 0;
    bool found = false;
    const auto walk = [&](const auto& self, const XMLElement* e) -> void {
        for (; e && !found; e = e->NextSiblingElement()) {
            if (e == target) {
                found = true;
                return;
            }
            ++index;
            self(self, e->FirstChildElement());
        }
    };
    walk(walk, doc.FirstChildElement());
    if (!found) throw std::logic_error("model text: element not in its document");
    return index;
}

const TagSpan& tagOf(const std::vector<TagSpan>& tags, const tinyxml2::XMLDocument& doc, const XMLElement* e) {
    const std::size_t index = preorderIndex(doc, e);
    if (index >= tags.size() || tags[index].name != e->Name() || tags[index].line != e->GetLineNum())
        throw std::logic_error("model text: start tag of <" + std::string(e->Name()) + "> not found");
    return tags[index];
}

std::string escape(std::string_view value, char quote) {
    std::string out;
    for (const char c : value) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += quote == '"' ? "&quot;" : "\""; break;
            case '\'': out += quote == '\'' ? "&apos;" : "'"; break;
            default: out += c;
        }
    }
    return out;
}

// Whether only white space precedes `pos` on its line.
bool startsLine(const std::string& text, std::size_t pos) {
    const std::size_t newline = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    const std::size_t from = newline == std::string::npos || pos == 0 ? 0 : newline + 1;
    return text.find_first_not_of(" \t", from) >= pos;
}

// Leading white space of the line that holds `pos`.
std::string indentAt(const std::string& text, std::size_t pos) {
    const std::size_t newline = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    const std::size_t from = newline == std::string::npos || pos == 0 ? 0 : newline + 1;
    const std::size_t end = text.find_first_not_of(" \t", from);
    return text.substr(from, std::min(end, pos) - from);
}

// Adds an empty `<child/>` as the last child of the element whose start tag
// is `parent`, on its own line, two spaces deeper than the parent.
void insertChild(std::string& text, const TagSpan& parent, const std::string& child) {
    const std::string nl = text.find("\r\n") != std::string::npos ? "\r\n" : "\n";  // keep the file's line ends
    const std::string indent = indentAt(text, parent.begin);
    const std::string element = "<" + child + "/>";
    if (parent.self_closing) {
        text.replace(parent.close, 2, ">" + nl + indent + "  " + element + nl + indent + "</" + parent.name + ">");
    } else if (startsLine(text, parent.end_tag)) {
        text.insert(parent.end_tag - indentAt(text, parent.end_tag).size(), indent + "  " + element + nl);
    } else {
        text.insert(parent.end_tag, element);
    }
}

}  // namespace

// --- ModelDocument ----------------------------------------------------------

ModelDocument::ModelDocument(std::string text, std::string name)
    : text_(std::move(text)), name_(std::move(name)), xml_(std::make_unique<tinyxml2::XMLDocument>()) {
    requireStrictXml(text_, name_);
    if (xml_->Parse(text_.data(), text_.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(name_, xml_->ErrorLineNum(), xmlErrorText(*xml_));
    const XMLElement* root = xml_->RootElement();
    if (!root) throw InputError(name_, 0, "the file has no XML element; expected <catapult_model>");
    if (root->Name() != schema::root().name) {
        throw InputError(name_, root->GetLineNum(),
                         "the root element is <" + std::string(root->Name()) + ">; expected <" + schema::root().name + ">");
    }
    if (const XMLElement* extra = root->NextSiblingElement()) {
        throw InputError(name_, extra->GetLineNum(),
                         "element <" + std::string(extra->Name()) + "> after the end of <" + schema::root().name +
                             ">; a model file has one root element");
    }
}

ModelDocument ModelDocument::load(const std::string& path) { return ModelDocument(readXmlFile(path, "model file"), path); }

ModelDocument ModelDocument::parse(const std::string& text, const std::string& name) {
    return ModelDocument(text, name);
}

ModelDocument::ModelDocument(const ModelDocument& other) : ModelDocument(other.text_, other.name_) {}

ModelDocument& ModelDocument::operator=(const ModelDocument& other) {
    if (this != &other) *this = ModelDocument(other);
    return *this;
}

ModelDocument::ModelDocument(ModelDocument&&) noexcept = default;
ModelDocument& ModelDocument::operator=(ModelDocument&&) noexcept = default;
ModelDocument::~ModelDocument() = default;

std::string ModelDocument::get(const std::string& path) const {
    const Resolved r = resolve(*xml_, name_, path, "path '" + path + "'");
    const XMLElement* e = r.last().element;
    if (!r.attribute) {
        if (!e) throw InputError(name_, 0, "path '" + path + "': the model has no <" + r.last().spec->name + ">");
        tinyxml2::XMLPrinter printer;
        e->Accept(&printer);
        return std::string(trim(printer.CStr()));
    }
    if (const char* v = e ? e->Attribute(r.attribute->name.c_str()) : nullptr) return v;
    if (r.attribute->required)
        throw InputError(name_, e ? e->GetLineNum() : 0, "path '" + path + "': the required attribute is not written");
    return defaultText(r);
}

const schema::Attribute& ModelDocument::attribute(const std::string& path) const {
    const Resolved r = resolve(*xml_, name_, path, "path '" + path + "'");
    if (!r.attribute) throw InputError(name_, 0, "path '" + path + "' names an element, not an attribute (write ELEMENT@ATTRIBUTE)");
    return *r.attribute;
}

void ModelDocument::set(const std::string& path, const std::string& value) {
    edit(path, value, "path '" + path + "'");
}

void ModelDocument::edit(const std::string& path, const std::string& value, const std::string& context) {
    // Work on a copy so that a failure leaves this document as it was.
    ModelDocument next(*this);
    Resolved r = resolve(*next.xml_, name_, path, context);
    if (!r.attribute) throw InputError(name_, 0, context + ": name an attribute to set (ELEMENT/...@ATTRIBUTE)");
    if (r.attribute->kind == schema::Kind::Key)
        throw InputError(name_, 0, context + ": the key attribute 'name' cannot be changed");
    const std::string v(trim(value));
    for (const char ch : v) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c < 0x20 && c != '\t') {
            std::ostringstream m;
            m << context << ": the value holds character U+" << std::hex << std::uppercase << std::setw(4)
              << std::setfill('0') << int(c) << ", which XML does not allow in a file";
            throw InputError(name_, 0, m.str());
        }
    }
    try {
        schema::validate(*r.attribute, v);
    } catch (const units::ValueError& err) {
        throw InputError(name_, 0, context + ": " + err.what());
    }

    // Elements on the path that the file lacks are added, empty, one by one.
    for (std::size_t i = 1; i < r.steps.size(); ++i) {
        if (r.steps[i].element) continue;
        const std::vector<TagSpan> tags = scanTags(next.text_);
        insertChild(next.text_, tagOf(tags, *next.xml_, r.steps[i - 1].element), r.steps[i].spec->name);
        next = ModelDocument(next.text_, next.name_);
        r = resolve(*next.xml_, name_, path, context);
    }
    const XMLElement* e = r.last().element;
    const std::vector<TagSpan> tags = scanTags(next.text_);
    const TagSpan& t = tagOf(tags, *next.xml_, e);
    const auto a = std::find_if(t.attributes.begin(), t.attributes.end(),
                                [&](const AttributeSpan& s) { return s.name == r.attribute->name; });
    if (a != t.attributes.end()) {
        next.text_.replace(a->value_begin, a->value_end - a->value_begin, escape(v, a->quote));
    } else {
        const std::size_t at = t.attributes.empty() ? t.name_end : t.attributes.back().value_end + 1;
        next.text_.insert(at, " " + r.attribute->name + "=\"" + escape(v, '"') + "\"");
    }
    *this = ModelDocument(next.text_, next.name_);
}

void ModelDocument::setRows(const std::string& element_path, const std::string& row,
                            const std::vector<std::string>& rows) {
    setRows(element_path, {{row, rows}});
}

void ModelDocument::setRows(const std::string& element_path,
                            const std::vector<std::pair<std::string, std::vector<std::string>>>& groups) {
    const std::string context = "path '" + element_path + "'";
    ModelDocument next(*this);
    {
        const Resolved r = resolve(*next.xml_, name_, element_path, context);
        if (r.attribute || !r.last().element)
            throw InputError(name_, 0, context + ": name an element the file has, without @ATTRIBUTE");
    }
    const std::string nl = next.text_.find("\r\n") != std::string::npos ? "\r\n" : "\n";
    // Each kind in turn; the kinds given later go first (each is inserted
    // right after the start tag), so they end in the order given.
    for (auto g = groups.rbegin(); g != groups.rend(); ++g) {
        const std::string& row = g->first;
        // Remove the old rows, last first so that earlier offsets stay valid.
        {
            const Resolved r = resolve(*next.xml_, name_, element_path, context);
            const XMLElement* parent = r.last().element;
            const std::vector<TagSpan> tags = scanTags(next.text_);
            std::vector<const TagSpan*> old;
            for (const XMLElement* e = parent->FirstChildElement(row.c_str()); e; e = e->NextSiblingElement(row.c_str()))
                old.push_back(&tagOf(tags, *next.xml_, e));
            for (auto it = old.rbegin(); it != old.rend(); ++it) {
                const TagSpan& t = **it;
                if (!t.self_closing) throw InputError(name_, t.line, context + ": <" + row + "> rows must be empty elements");
                std::size_t from = t.begin, to = t.close + 2;
                if (startsLine(next.text_, from)) {  // the whole line
                    from -= indentAt(next.text_, from).size();
                    if (next.text_.compare(to, nl.size(), nl) == 0) to += nl.size();
                }
                next.text_.erase(from, to - from);
            }
            next = ModelDocument(next.text_, next.name_);
        }
        // Insert the new ones right after the start tag.
        const Resolved again = resolve(*next.xml_, name_, element_path, context);
        const std::vector<TagSpan> tags = scanTags(next.text_);
        const TagSpan& t = tagOf(tags, *next.xml_, again.last().element);
        const std::string indent = indentAt(next.text_, t.begin) + "  ";
        std::string block;
        for (const std::string& attrs : g->second) block += nl + indent + "<" + row + " " + attrs + "/>";
        if (block.empty()) continue;
        if (t.self_closing) {
            next.text_.replace(t.close, 2, ">" + block + nl + indentAt(next.text_, t.begin) + "</" + t.name + ">");
        } else {
            next.text_.insert(t.close + 1, block);
        }
        next = ModelDocument(next.text_, next.name_);
    }
    readModel(next);  // the rows must read back
    *this = next;
}

void ModelDocument::save(const std::string& path) const { writeFileAtomic(path, text_); }

void applyOverrides(ModelDocument& document, const std::vector<std::string>& overrides) {
    for (const std::string& o : overrides) {
        const std::string context = "override '" + o + "'";
        const std::size_t eq = o.find('=');
        if (eq == std::string::npos || trim(o.substr(0, eq)).empty())
            throw InputError(document.name(), 0, context + ": expected PATH=VALUE, e.g. launch_bar@angle=45deg");
        document.edit(o.substr(0, eq), o.substr(eq + 1), context);
    }
}

}  // namespace catapult
