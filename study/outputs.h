#pragma once
/// Writing a run folder (interfaces.md): timeseries.csv, summary.json,
/// model.xml. Every file is written to a temporary name and renamed, and only
/// after the run succeeded, so a failed or killed run leaves nothing half
/// written.
#include <string>

#include "study/launch.h"
#include "subsystems/common/atomic_file.h"  // writeFileAtomic, for the study layer's writers

namespace catapult {

void writeRunFolder(const std::string& dir, const LaunchResult& result, const std::string& model_xml);

/// The summary as JSON text (keys of interfaces.md first).
std::string summaryJson(const LaunchResult& result);

/// A CSV field (RFC 4180): quoted when it holds a comma, a quote, a line
/// break or spaces at its ends.
std::string csvField(const std::string& s);

}  // namespace catapult
