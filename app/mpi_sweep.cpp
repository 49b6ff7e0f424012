// `mpirun -np K uavplan sweep ... --mpi`: the sweep's trials over K ranks (built with
// UAVPLAN_MPI only; app/no_mpi_sweep.cpp otherwise).
//
// Static interleaving, not a work queue: rank r runs the jobs j ≡ r (mod K) of the sweep (or of
// its shard) on its --threads threads, then rank 0 gathers every outcome and writes exactly what a
// single process writes. Interleaving gives each rank every n in equal measure, so the ranks
// finish together on equal nodes (README "Sweeps on a cluster" gives the measured spread), and
// nothing is sent while trials run: no rank can block on another mid-sweep, which keeps the error
// handling to three collective check points. Only the main thread calls MPI (THREAD_FUNNELED).
//
// Errors: every rank reads and checks the mission and the arguments itself; at each check point
// the ranks agree on the worst exit code (MPI_Allreduce), the lowest rank with that code sends its
// one-line message to rank 0, rank 0 prints it, and every rank returns that code. So bad input on
// any rank ends all of them with exit 2 and one message, without MPI_Abort.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <iomanip>
#include <sstream>
#include <type_traits>

#include "app/commands.hpp"
#include "app/errors.hpp"
#include "app/plan_commands.hpp"
#include "app/sweep_run.hpp"

namespace uavplan::app {
namespace {

static_assert(std::is_trivially_copyable_v<coarse::TrialOutcome>,
              "outcomes travel between ranks as bytes (the same executable on every rank)");

/// MPI_Init_thread … MPI_Finalize around one command.
class MpiSession {
 public:
  MpiSession() {
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Type_contiguous(static_cast<int>(sizeof(coarse::TrialOutcome)), MPI_BYTE, &outcome_);
    MPI_Type_commit(&outcome_);
  }
  ~MpiSession() {
    MPI_Type_free(&outcome_);
    MPI_Finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  MPI_Datatype outcome_type() const { return outcome_; }

  /// The collective check point: every rank passes its exit code and message; all get the worst
  /// code, and rank 0 prints the message of the lowest rank that has it.
  int agree(int code, const std::string& message, std::ostream& err) const {
    int worst = code;
    MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (worst == kExitOk) return kExitOk;
    const int mine = code == worst ? rank_ : size_;
    int speaker = size_;
    MPI_Allreduce(&mine, &speaker, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (speaker == 0) {
      if (rank_ == 0) err << message << std::flush;
    } else if (rank_ == speaker) {
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, 0, MPI_COMM_WORLD);
    } else if (rank_ == 0) {
      MPI_Status status;
      MPI_Probe(speaker, 0, MPI_COMM_WORLD, &status);
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(static_cast<std::size_t>(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, speaker, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      err << text << std::flush;
    }
    return worst;
  }

 private:
  int rank_{0};
  int size_{1};
  MPI_Datatype outcome_{};
};

}  // namespace

int cmd_sweep_mpi(const SweepCliOptions& o, std::ostream& out, std::ostream& err) {
  const MpiSession mpi;
  const int rank = mpi.rank(), size = mpi.size();
  std::ostringstream message;
  int code = kExitOk;

  // 1. Every rank checks the inputs (on a cluster a rank may not see the mission file).
  std::optional<SweepSetup> setup;
  try {
    setup.emplace(prepare_sweep(o));
    if (rank == 0) std::filesystem::create_directories(setup->output_dir);
  } catch (...) {
    code = report_current_exception(message);
  }
  if (const int c = mpi.agree(code, message.str(), err); c != kExitOk) return c;

  // 2. This rank's trials: every size-th of the sweep's (or the shard's) jobs.
  std::vector<std::int64_t> jobs;
  for (std::size_t i = static_cast<std::size_t>(rank); i < setup->jobs.size();
       i += static_cast<std::size_t>(size)) {
    jobs.push_back(setup->jobs[i]);
  }
  std::vector<coarse::TrialOutcome> mine;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  try {
    const std::string label = "(rank 0 of " + std::to_string(size) + ")";
    mine = coarse::run_trials(setup->base, setup->params, jobs,
                              rank == 0 ? progress_bar(err, o.quiet, label) : nullptr);
  } catch (...) {
    code = report_current_exception(message);
  }
  // Wall and CPU seconds of this rank's trials: equal CPU with unequal wall means the node, not
  // the split of the work, made a rank late.
  const std::array<double, 2> busy_s = {
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC};
  if (const int c = mpi.agree(code, message.str(), err); c != kExitOk) return c;

  // 3. Gather on rank 0, which writes what a single process writes.
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  std::vector<double> busy(2 * static_cast<std::size_t>(size));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Gather(busy_s.data(), 2, MPI_DOUBLE, busy.data(), 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<coarse::TrialOutcome> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += counts[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), count, mpi.outcome_type(), all.data(), counts.data(), offsets.data(),
              mpi.outcome_type(), 0, MPI_COMM_WORLD);
  if (rank == 0) {
    try {
      if (!o.quiet) {
        // The spread of the ranks' busy times: what static interleaving leaves on the table.
        std::vector<double> wall, cpu;
        for (int r = 0; r < size; ++r) {
          wall.push_back(busy[2 * static_cast<std::size_t>(r)]);
          cpu.push_back(busy[2 * static_cast<std::size_t>(r) + 1]);
        }
        const auto [few, many] = std::minmax_element(counts.begin(), counts.end());
        err << "uavplan: " << size << " ranks, " << *few << "-" << *many << " trials a rank, "
            << std::fixed << std::setprecision(2) << "busy "
            << *std::min_element(wall.begin(), wall.end()) << "-"
            << *std::max_element(wall.begin(), wall.end()) << " s wall, "
            << *std::min_element(cpu.begin(), cpu.end()) << "-"
            << *std::max_element(cpu.begin(), cpu.end()) << " s CPU\n"
            << std::defaultfloat;
      }
      write_sweep_output(*setup, std::move(all), out, err, o.quiet);
    } catch (...) {
      code = report_current_exception(err);
    }
  }
  // Every rank leaves with rank 0's verdict on the outputs.
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return code;
}

}  // namespace uavplan::app
