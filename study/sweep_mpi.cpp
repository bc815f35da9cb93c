#include "study/sweep_mpi.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "model/errors.h"
#include "study/interrupt.h"
#include "study/monte_carlo.h"

namespace catapult {
namespace {

constexpr int kRequest = 1, kAnswer = 2;

int envInt(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : 0;
}

// A report's outcome: 1 ran, 0 failed, −signal stopped by that signal (the
// case left unrecorded, as a threaded sweep leaves it).
int runReported(const Study& study, std::size_t index, const SweepOptions& o) {
    try {
        return runSweepCase(study, index, o) ? 1 : 0;
    } catch (const Interrupted& e) {
        return -e.signal;
    }
}

// A worker rank: ask, run, report, until told to stop. Returns the signal
// that stopped its case, or 0.
int work(const Study& study, const SweepOptions& o) {
    int report[2] = {-1, 0};
    int signal = 0;
    for (;;) {
        MPI_Send(report, 2, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
        int index = -1;
        MPI_Recv(&index, 1, MPI_INT, 0, kAnswer, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (index < 0) return signal;
        report[0] = index;
        report[1] = runReported(study, static_cast<std::size_t>(index), o);
        if (report[1] < 0) signal = -report[1];
    }
}

}  // namespace

bool launchedUnderMpi() {
    return std::max({envInt("OMPI_COMM_WORLD_SIZE"), envInt("PMI_SIZE"), envInt("PMIX_SIZE")}) > 1;
}

int mpiSweep(const std::string& study_file, const SweepOptions& options, bool quiet) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    // The launcher's own word for this process's rank: a rank that differs
    // from it means the MPI calls reach some other library's stubs (as the
    // sequential MUMPS's did when linked ahead of OpenMPI), and every
    // process would take itself for rank 0.
    const int launcher_rank = std::max({envInt("OMPI_COMM_WORLD_RANK"), envInt("PMI_RANK"), envInt("PMIX_RANK")});
    if (launcher_rank != rank) {
        std::cerr << fmt::format("catapult: MPI reports rank {} of {} where the launcher started rank {}: the MPI "
                                 "functions are not OpenMPI's (a library linked ahead of it defines them)\n",
                                 rank, size, launcher_rank);
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    int status = 0;
    std::optional<Study> study;
    try {
        study = readStudy(study_file);
    } catch (const InputError& e) {
        if (rank == 0) std::cerr << e.what() << "\n";
        status = 2;
    }
    // SIGINT and SIGTERM (mpirun forwards them to every rank) stop the cases
    // running at their next step; rank 0 then hands out no more, and every
    // rank ends once its case has stopped.
    installInterruptHandlers();
    if (study && study->envelope) {
        if (rank == 0)
            std::cerr << fmt::format("{}: an envelope's search runs on threads (catapult sweep --jobs N), not over MPI "
                                     "ranks\n",
                                     study_file);
        study.reset();
        status = 2;
    }
    if (rank != 0) {
        const int signal = study ? work(*study, options) : 0;
        if (signal) return 128 + signal;  // no MPI_Finalize: see below
        MPI_Finalize();
        return status;
    }

    // Rank 0: the folder, then the dispatcher (this thread: all of MPI) and
    // a local worker (its own thread, fed through `local_next`).
    SweepResult result;
    std::vector<std::size_t> todo;
    if (study) {
        try {
            todo = prepareSweep(*study, options, result);
        } catch (const InputError& e) {
            std::cerr << e.what() << "\n";
            status = 2;
        }
    }
    std::unique_ptr<SweepSummary> summary;
    if (study && status == 0) {
        summary = std::make_unique<SweepSummary>(*study, options.out);
        summary->write();
    }
    const std::size_t n_cases = study ? study->cases.size() : 0;
    std::size_t next = 0;
    int done = result.kept;
    int signal = 0;  // the signal that stopped a case, on any rank
    std::mutex mutex;
    auto finished = [&](std::size_t index, int outcome) {  // under `mutex`
        if (outcome < 0) {
            signal = -outcome;
            return;
        }
        const bool ok = outcome == 1;
        ++done;
        ++result.ran;
        if (!ok) ++result.failed;
        summary->record(index);
        summary->write();
        if (!quiet) std::cerr << fmt::format("  [{}/{}] {}: {}\n", done, n_cases, study->cases[index].name, ok ? "ok" : "failed");
    };
    auto take = [&]() -> int {  // under `mutex`
        if (signal == 0) signal = pendingInterrupt();
        return status == 0 && signal == 0 && next < todo.size() ? static_cast<int>(todo[next++]) : -1;
    };
    std::thread local([&] {
        for (;;) {
            int index;
            {
                std::lock_guard<std::mutex> lock(mutex);
                index = take();
            }
            if (index < 0) break;
            const int outcome = runReported(*study, static_cast<std::size_t>(index), options);
            std::lock_guard<std::mutex> lock(mutex);
            finished(static_cast<std::size_t>(index), outcome);
        }
    });
    // Answer every worker until each has been told to stop.
    int stopped = 0;
    while (stopped < size - 1) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, kRequest, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            continue;
        }
        int report[2];
        MPI_Recv(report, 2, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        int answer;
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (report[0] >= 0) finished(static_cast<std::size_t>(report[0]), report[1]);
            answer = take();
        }
        MPI_Send(&answer, 1, MPI_INT, st.MPI_SOURCE, kAnswer, MPI_COMM_WORLD);
        if (answer < 0) ++stopped;
    }
    local.join();
    if (signal != 0) {
        // Not MPI_Finalize: signalled through mpirun, the ranks get SIGTERM
        // while OpenMPI tears the job down (SIGCONT, SIGTERM a second later,
        // SIGKILL a second after that: odls_base_sigkill_timeout), and the
        // finalisation's fence would wait for that teardown until the kill.
        // Every case is recorded or left for --resume by now.
        std::cerr << fmt::format("sweep {}: interrupted by {}; the finished cases are in {}/summary.csv, and the same "
                                 "command with --resume runs the rest\n",
                                 study_file, signalName(signal), options.out);
        return 128 + signal;
    }
    MPI_Finalize();
    if (status != 0) return status;
    if (study->monte_carlo) writeMonteCarloStatistics(*study, options.out);
    if (!quiet)
        std::cout << fmt::format("sweep {} on {} ranks: {} cases ran, {} kept from before, {} failed; {}/summary.csv\n",
                                 study_file, size, result.ran, result.kept, result.failed, options.out);
    return result.failed > 0 ? 1 : 0;
}

}  // namespace catapult
