#pragma once
/// An XML Schema (XSD 1.0) of the model file, generated from the schema
/// tables that drive the reader (model/schema.h): every element with its
/// allowed children (in any order, as the reader takes them) and its
/// attributes, each documented with its meaning, unit, allowed range and
/// default; a choice's words as an enumeration, numbers as a number with an
/// optional unit expression. For XML editors' validation and completion
/// (`catapult schema model > catapult-model.xsd`; README, "The model file").
/// The reader's checks go further (units' dimensions, ranges, cross-checks);
/// the schema never refuses what the reader accepts.
#include <string>
#include <vector>

namespace catapult::schema {

struct Element;

/// The XSD of a file kind whose element tables are `tables`, the root
/// first; element names must be unique among them (each is its own type,
/// `NAME_type`). `kind` names the file kind in the header comment
/// ("model", for `catapult schema model`).
std::string xsd(const std::vector<const Element*>& tables, const std::string& kind);

/// The model file's XSD, a well-formed XML document.
std::string modelXsd();

}  // namespace catapult::schema
