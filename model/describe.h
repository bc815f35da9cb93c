#pragma once
/// Human-readable summaries for `catapult check`.
#include <string>

#include "model/spec.h"

namespace catapult {

/// A short description of a validated model: mass, gears with strut and
/// tyre data, launch bar, release element with its fracture load estimate,
/// catapult, deck and run settings. Values are shown in the schema's display
/// units. Ends with a newline.
std::string describeModel(const ModelSpec& spec);

/// The schema as a reference: every element with its attributes, display
/// unit, default, allowed range and meaning (for help text and docs).
std::string describeSchema();

}  // namespace catapult
