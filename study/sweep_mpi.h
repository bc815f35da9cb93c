#pragma once
/// A sweep spread over MPI ranks (built with CATAPULT_WITH_MPI and OpenMPI):
/// the same command under `mpirun -np N catapult sweep STUDY.xml ...` writes
/// the same sweep folder as the threaded run.
///
/// Dynamic scheduling: rank 0 hands out cases one at a time, each to the
/// rank that asks first (a rank asks when it starts and whenever it has
/// finished its case, reporting how it went); rank 0 runs cases too, on a
/// thread of its own beside the dispatcher, so N ranks run N cases at once.
/// Every rank reads and checks the study itself (a bad study: rank 0 says
/// so, every rank exits 2); the case folders are written by the rank that
/// ran the case (a cluster's shared file system), summary.csv by rank 0 as
/// each case ends. Messages: a request (tag 1: the case just finished or −1,
/// and 1 if it ran, 0 if it failed) and an answer (tag 2: the next case or
/// −1, stop). A case stopped by SIGINT or SIGTERM (which mpirun forwards to
/// every rank) is reported as −signal and left unrecorded; rank 0 then
/// answers every request with stop, and each rank exits 128 + signal once
/// its case has stopped, the finished cases recorded for --resume.
#include <string>

#include "study/sweep.h"

namespace catapult {

/// Whether this process was started by an MPI launcher with more than one
/// rank (OpenMPI's, PMI's or PMIx's environment).
bool launchedUnderMpi();

/// The sweep command on MPI ranks: initialises and finalises MPI. Returns
/// the process's exit status (rank 0: 0, or 1 if a case failed; 2 for a bad
/// study on every rank).
int mpiSweep(const std::string& study_file, const SweepOptions& options, bool quiet);

}  // namespace catapult
