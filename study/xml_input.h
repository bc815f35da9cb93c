#pragma once
/// Reading the study layer's own XML files (study files, optimisation
/// studies): every message names the file and the element's line
/// (InputError, exit status 2), an element takes only the attributes and
/// children it allows (an unknown one is an error with a "did you mean"
/// hint), and required attributes say what they are for.
#include <set>
#include <string>

namespace tinyxml2 {
class XMLElement;
}

namespace catapult {

namespace schema {
struct Element;
}

class XmlInput {
public:
    explicit XmlInput(std::string file) : file_(std::move(file)) {}

    /// Throws InputError(file, e's line, detail); e may be null (no line).
    [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& detail) const;
    /// Fails on an attribute or child element of e that is not allowed.
    void allow(const tinyxml2::XMLElement* e, const std::set<std::string>& attributes,
               const std::set<std::string>& children) const;
    /// The same with the attributes and children of e's table
    /// (study/study_schema.h). Namespace declarations and the schema
    /// instance's attributes (xmlns, xsi:noNamespaceSchemaLocation) are
    /// XML's and always allowed.
    void allow(const tinyxml2::XMLElement* e, const schema::Element& table) const;
    /// `attribute` of e read as the whole number its table's entry allows;
    /// fails, naming the range, on anything else. The attribute must be present.
    int integer(const tinyxml2::XMLElement* e, const schema::Element& table, const char* attribute,
                const std::string& why = {}) const;
    /// `attribute` of e read as the dimensionless number its table allows.
    double plainNumber(const tinyxml2::XMLElement* e, const schema::Element& table, const char* attribute) const;
    /// The attribute's text, trimmed; fails when absent or blank, saying `meaning`.
    std::string required(const tinyxml2::XMLElement* e, const char* attribute, const std::string& meaning) const;
    /// `path` as written in the file, resolved against the file's folder.
    std::string besideFile(const std::string& path) const;
    const std::string& file() const { return file_; }

protected:
    std::string file_;
};

/// s without leading and trailing white space.
std::string trimmed(const std::string& s);

/// The name of the root element of the XML file at `path`; empty when it
/// cannot be read or parsed.
std::string xmlRootName(const std::string& path);

}  // namespace catapult
