#pragma once
// A design sweep spread over the processes of an MPI job (issue 17): `mpirun -np N bhadyn sweep
// STUDY.json ...`. OpenMPI is private to src/study/distributed.cpp (build option BHADYN_MPI);
// nothing here names an MPI type, and without BHADYN_MPI every function runs the local sweep.
//
// Partition: static and deterministic, variant i runs on rank i mod N (rank 0 included), each
// rank on its own threads (SweepOptions::threads; by default every core the rank may use, which
// is the cores mpirun / Slurm bind it to). Each finished outcome is sent to rank 0 as bytes
// (encode_outcome: every double by its bits), so rank 0 holds exactly the outcomes a single
// process computes (the variants do not depend on each other, nor on the thread count), ranks them
// and alone writes files and prints.
//
// Cancel: cancel on rank 0 (Ctrl-C, SIGINT) is sent to every rank; each leaves its remaining
// variants cancelled and still delivers them. Failure: a variant that fails is an outcome like in
// a single process, with DesignOutcome::mpi_rank. A rank that ends without delivering (a crash,
// a kill) makes mpirun terminate the job with SIGTERM: rank 0 then stops at once, marks the
// variants not delivered as failed ("lost with rank k") and lists the ranks in
// DesignSweep::lost_ranks. What is not detected: a rank that hangs (rank 0 waits; the batch
// system's time limit ends the job).

#include <string>

#include "bhadyn/model/design_study.hpp"
#include "bhadyn/study/sweep.hpp"

namespace bhadyn::study {

// Whether this build has MPI (BHADYN_MPI).
bool mpi_built_in();

// Whether the process was started by an MPI launcher (mpirun / mpiexec / srun set
// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK). Only then is MPI initialised: a plain `bhadyn`
// never pays its start-up.
bool launched_by_mpi();

// The MPI job of one `bhadyn sweep`: MPI initialised in the constructor when built in and
// launched by mpirun, finalised in the destructor. Without MPI: one rank, rank 0.
class MpiJob {
 public:
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;
  bool active() const { return active_; }  // MPI initialised, ranks() may be 1
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  bool root() const { return rank_ == 0; }
  // The job is being torn down (SIGTERM from mpirun): skip MPI_Finalize, whose peers are gone.
  void abandon() { abandoned_ = true; }

 private:
  bool active_ = false;
  bool abandoned_ = false;
  int rank_ = 0;
  int ranks_ = 1;
};

// Set from the signal handler of the caller when the job is being terminated (SIGTERM): rank 0
// stops waiting for the others. Lock-free, so a signal handler may store into it.
void request_termination();
// Whether it was: the caller then ends the process without MPI_Finalize (MpiJob::abandon).
bool termination_requested();

// Runs the sweep over the ranks of `job` (run_sweep when the job is not active or has one rank).
// On rank 0: every outcome, ranked, and on_variant is called for every outcome as it arrives
// (from the calling thread, done / total over all ranks). On the other ranks: a sweep holding
// only their own outcomes (callers write nothing there). Throws InputError for bad options
// (every rank validates the same options).
model::DesignSweep run_sweep_distributed(const MpiJob& job, const model::DesignStudy& design,
                                         const SweepOptions& options, Progress& progress,
                                         const SweepProgress& on_variant = {});

// The bytes of an outcome and back, exactly (doubles by their bits, NaN included).
std::string encode_outcome(const model::DesignOutcome& outcome);
// Throws std::runtime_error on bytes that are not an encoded outcome.
model::DesignOutcome decode_outcome(const std::string& bytes);

}  // namespace bhadyn::study
