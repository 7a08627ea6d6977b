#pragma once
// The parts of summary.json every run has that are reductions over the ranks, and the
// collective write of the file (io/run_summary lays it out).

#include <string>

#include <mpi.h>
#include <petscsys.h>

#include "core/log_events.hpp"
#include "core/particles.hpp"
#include "io/run_summary.hpp"

namespace mpsflume {

// Collective. Into rank 0's `s`: the owned particles by kind (summed), the seconds of each
// phase over set-up, time loop and output (max over ranks: the slowest rank sets the pace)
// and the peak resident memory of the ranks (sum and max).
PetscErrorCode gather_run_resources(MPI_Comm comm, const Particles &p, const LogEvents &ev, RunSummary &s);

// Collective. Rank 0 writes summary.json in `dir` from its `s`; every rank then leaves with
// its status, so that a failed write ends the run with the same error on every rank.
PetscErrorCode write_run_summary_collective(MPI_Comm comm, const std::string &dir, const RunSummary &s);

}  // namespace mpsflume
