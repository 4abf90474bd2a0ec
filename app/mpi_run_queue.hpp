// `mpirun -np N fbvv validate ...`: the tier's runs shared among the MPI ranks as a
// dynamic work queue (docs/validation.md "Across cores and machines"). MPI is started
// only when the process was launched by an MPI launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE
// or PMIX_RANK in the environment), so the serial path and every other command never
// initialise MPI.
//
// The engine is MPI point-to-point messaging with rank 0 as dispatcher: a helper thread
// on rank 0 answers the other ranks' requests for the next run (validation::
// RunDispatcher holds the bookkeeping), while rank 0's main thread runs cases too and
// takes its own runs from the same dispatcher under a mutex. One-sided atomics
// (MPI_Fetch_and_op) were not used: between machines, over TCP, Open MPI's passive-
// target RMA advances only when the target enters MPI, and rank 0 is inside a case for
// minutes at a time. Every wait (a rank for its answer, rank 0's helper for requests,
// the ranks for rank 0's end) is an MPI_Test/MPI_Iprobe poll with a sleep between
// tries, since Open MPI's blocking calls spin a core at 100 %. With N > 1 every line a
// rank writes to stderr carries "[rank r/N] " (app/rank_stderr.hpp).
#pragma once
#include <memory>

#include "validation/run_queue.hpp"

namespace fbvv::app {

/// True if an MPI launcher (mpirun/mpiexec, srun) started this process.
bool launched_by_mpi_launcher();

/// MPI_Init and the queue when launched by an MPI launcher; null otherwise (no MPI
/// call is made). The queue's destructor ends the protocol (a rank that leaves
/// without having finished reports a failure, so rank 0 stops handing out runs and
/// does not wait for it), waits for rank 0 to finish, then calls MPI_Finalize.
std::unique_ptr<validation::RunQueue> make_mpi_run_queue_if_launched();

}  // namespace fbvv::app
