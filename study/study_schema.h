#pragma once
/// The element tables of the study layer's own files, the sweep study
/// (<study>) and the optimisation study (<optimization>): each element's
/// attributes with their meaning, unit and default, and its allowed
/// children. The readers (study_file.cpp, optimization_file.cpp) check every
/// element against its table before reading it, and `catapult schema study`
/// and `catapult schema optimization` write the tables as XML Schemas, so
/// the schema and the reader cannot drift apart. A table admits the union
/// of an element's forms (an <axis> of a grid or of a Latin hypercube; a
/// metric as a summary key or as a series at a time): the readers refuse
/// the mixtures, the schema never refuses what a reader takes.
#include <string>
#include <string_view>
#include <vector>

#include "model/schema.h"

namespace catapult::study_schema {

/// The sweep study's tables, <study> first.
const std::vector<const schema::Element*>& studyTables();
/// The optimisation study's tables, <optimization> first.
const std::vector<const schema::Element*>& optimizationTables();

/// The table of element `name` in a sweep study; throws std::logic_error
/// for a name that has none (a reader's mistake, not the user's).
const schema::Element& studyElement(std::string_view name);
/// The same for an optimisation study.
const schema::Element& optimizationElement(std::string_view name);

/// The files' XML Schemas (XSD 1.0), well-formed XML documents.
std::string studyXsd();
std::string optimizationXsd();

}  // namespace catapult::study_schema
