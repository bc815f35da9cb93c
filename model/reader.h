#pragma once
/// The model file: reading it into a validated ModelSpec (SI), and editing it
/// by model path without disturbing anything else in the file.
///
/// Model paths (interfaces.md): `ELEMENT[/CHILD...][@ATTRIBUTE]` below the
/// root `catapult_model` (which is implicit); `NAME[KEY]` picks the child NAME
/// whose `name` attribute is KEY (`gear[nose]/oleo@orifice_area`); for
/// repeated elements without a name, `NAME[N]` picks the N-th (1-based,
/// `aircraft/aero/point[3]@CL`). `@version` is the root's attribute.
///
/// All errors in the file, a path or a value are InputError (exit status 2)
/// naming the file, the line, the element and what is allowed.
/// (ModelDocument is implemented in editor.cpp, readModel in reader.cpp.)
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/errors.h"
#include "model/spec.h"

namespace tinyxml2 {
class XMLDocument;
}

namespace catapult::schema {
struct Attribute;
}

namespace catapult {

/// A model file: its raw text and the XML parse of that text. Edits change
/// the raw text in place, so comments, attribute order, line breaks and
/// indentation survive byte for byte.
class ModelDocument;
void applyOverrides(ModelDocument& document, const std::vector<std::string>& overrides);

class ModelDocument {
public:
    /// Reads and parses `path`. Throws InputError when it cannot be read or is
    /// not well-formed XML (with the parser's line).
    static ModelDocument load(const std::string& path);
    /// Parses `text`; `name` stands for the file in messages.
    static ModelDocument parse(const std::string& text, const std::string& name);

    ModelDocument(const ModelDocument& other);
    ModelDocument& operator=(const ModelDocument& other);
    ModelDocument(ModelDocument&&) noexcept;
    ModelDocument& operator=(ModelDocument&&) noexcept;
    ~ModelDocument();

    /// The value at `path` as written in the file ("3.0e-4 m^2"); for an
    /// absent attribute its default in the display unit; for an element path
    /// the element as XML. Throws InputError for a path the schema does not
    /// know or the file does not have.
    std::string get(const std::string& path) const;

    /// The schema's entry for the attribute at `path` (its kind, display
    /// unit, dimension and range), for tools that work on a value by path.
    /// Throws InputError as get() does, and for a path that names an element.
    const schema::Attribute& attribute(const std::string& path) const;

    /// Writes `value` (as given, e.g. "45deg") to the attribute at `path`
    /// after checking it against the schema (unit dimension, range, choices).
    /// Only the value's characters change; an absent attribute is added at the
    /// end of the element's start tag. Throws InputError (nothing changed).
    void set(const std::string& path, const std::string& value);

    /// Replaces the rows `row` (repeated child elements such as load_point)
    /// of the element at `element_path` with `rows`, each the attributes of
    /// one row as written (`deflection="12 mm" load="40 kN"`), as the
    /// element's first children, one per line. Throws InputError for a path
    /// the file does not have or rows the schema rejects (nothing changed).
    void setRows(const std::string& element_path, const std::string& row, const std::vector<std::string>& rows);
    /// setRows for several kinds of row at once (each kind's rows replaced,
    /// the kinds in the order given), checked together: for rows that are
    /// valid only with each other (<pull_point> and <fracture_point>).
    void setRows(const std::string& element_path,
                 const std::vector<std::pair<std::string, std::vector<std::string>>>& groups);

    /// The file's text, edits included.
    const std::string& text() const { return text_; }
    /// The name used in messages (the path it was loaded from).
    const std::string& name() const { return name_; }
    /// The parse of text().
    const tinyxml2::XMLDocument& xml() const { return *xml_; }

    /// Writes text() to `path` through a temporary file and a rename, so the
    /// file is never half-written. Throws std::runtime_error on I/O failure.
    void save(const std::string& path) const;

private:
    ModelDocument(std::string text, std::string name);
    /// set(), with `context` ("path 'P'", "override 'P=V'") opening the messages.
    void edit(const std::string& path, const std::string& value, const std::string& context);
    friend void applyOverrides(ModelDocument& document, const std::vector<std::string>& overrides);

    std::string text_;
    std::string name_;
    std::unique_ptr<tinyxml2::XMLDocument> xml_;
};

/// The model in SI with every attribute, unit and range checked, and the
/// cross-field rules (ultimate >= yield, rim inside the tyre, track at least
/// the power stroke, ...). Throws InputError with file and line.
ModelSpec readModel(const ModelDocument& document);

/// Loads `path`, applies each override `PATH=VALUE` with set() in order, and
/// reads the result. A bad override throws InputError naming it.
ModelSpec loadModel(const std::string& path, const std::vector<std::string>& overrides = {});

/// Applies overrides `PATH=VALUE` to `document` (as loadModel does).
void applyOverrides(ModelDocument& document, const std::vector<std::string>& overrides);

}  // namespace catapult
