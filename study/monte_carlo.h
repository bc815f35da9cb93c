#pragma once
/// A Monte Carlo study's statistics (study/study_file.h, <monte_carlo>),
/// written beside the sweep's summary.csv once every case has ended:
///
/// - statistics.json: the study's sampling; per varied path its
///   distribution, parameters and the mean and standard deviation of its
///   draws; per numeric summary key (wall times left out) the number of
///   cases that have it, mean, standard deviation, minimum, 5, 50 and 95 %
///   quantiles (study/statistics.h, definition 7) and maximum; per limit the
///   cases that exceed it, its exceedance probability k/n over the cases that
///   ran and give the key, and Wilson's 95 % interval of it; per varied path
///   and key Spearman's rank correlation (null where either is constant).
/// - statistics.md: the same as tables, the limits first.
///
/// A case that failed (its failed.json) counts in `failed` and in no
/// statistic; a case whose key is null (an event that did not happen) in
/// that key's `missing`.
#include <string>

#include "study/study_file.h"

namespace catapult {

/// Writes out/statistics.json and out/statistics.md (atomically) from the
/// recorded cases of out. Throws std::runtime_error when a record cannot be
/// read.
void writeMonteCarloStatistics(const Study& study, const std::string& out);

}  // namespace catapult
