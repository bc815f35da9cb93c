#pragma once
/// Running a study's cases (interfaces.md "A sweep folder"): a run folder per
/// case, cases/NAME/, and summary.csv, a row per case: its name, status
/// (ok / failed), message, the value of each overridden path, then the
/// summary keys (the contract's first).
///
/// Cases run on `jobs` threads, each taking the next case as it finishes
/// one. A case is written into cases/NAME.partial/ and renamed to
/// cases/NAME/ when its run folder is complete, and summary.csv is rewritten
/// (to a temporary name, then renamed) each time a case ends, so a killed
/// sweep leaves finished cases whole and nothing half written. A case that
/// fails (bad run: exit status 1 of a single run) is recorded in
/// cases/NAME/failed.json and in summary.csv with its message; the others go
/// on. With resume, the cases already recorded (a run folder with its
/// summary.json, or failed.json) are kept and only the rest run; a
/// half-finished case (NAME.partial) is run again.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "study/study_file.h"

namespace catapult {

struct SweepOptions {
    std::string out;          ///< the sweep folder
    int jobs = 1;             ///< threads
    bool resume = false;
    std::string fidelity;     ///< overrides the study's and the model's when set
    /// Called after each case with its name, "ok", "failed" or "kept", and
    /// the number of cases done so far (from any thread, one at a time).
    std::function<void(const std::string&, const std::string&, int)> progress;
};

struct SweepResult {
    int ran = 0, kept = 0, failed = 0;
};

/// Runs the study's cases into options.out. Throws InputError for an out
/// folder that exists and is not a sweep of this study (without resume:
/// any existing cases/ folder).
SweepResult runSweep(const Study& study, const SweepOptions& options);

/// summary.csv of a sweep folder, kept in memory so that each case's record
/// (its summary.json or failed.json) is read once, when it ends, and not
/// again at every other case's end: the cases in the study's order, those not
/// run yet left out.
class SweepSummary {
public:
    /// Reads the records of the cases `out` already holds.
    SweepSummary(const Study& study, std::string out);
    ~SweepSummary();
    SweepSummary(const SweepSummary&) = delete;
    SweepSummary& operator=(const SweepSummary&) = delete;
    /// (Re)reads case `index`'s record, after it has ended.
    void record(std::size_t index);
    std::string csv() const;
    /// Writes out/summary.csv atomically (temporary name, then rename).
    void write() const;

private:
    struct Row;
    const Study& study_;
    std::string out_;
    std::vector<std::unique_ptr<Row>> rows_;
};

// The pieces runSweep is made of, for running the cases elsewhere (MPI ranks):
/// Prepares options.out (refusing an existing sweep without resume, as
/// runSweep) and returns the indices of the cases to run; the kept ones are
/// counted in `result` and reported through options.progress. (summary.csv
/// is the caller's: SweepSummary.)
std::vector<std::size_t> prepareSweep(const Study& study, const SweepOptions& options, SweepResult& result);
/// Runs case `index` into its folder: true if it ran, false if it failed
/// (recorded in its failed.json). Never throws for a case's own failure.
bool runSweepCase(const Study& study, std::size_t index, const SweepOptions& options);

}  // namespace catapult
