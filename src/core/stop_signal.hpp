#pragma once
// SIGTERM and SIGUSR1 as a request to checkpoint and stop: batch systems (Slurm, PBS) send
// one of them some time before they kill a job at its wall-time limit. The handler only
// records the request; the time loop acts on it at the end of a step, when the state is
// consistent, after all ranks have agreed (the signal may reach only some of them).

#include <mpi.h>
#include <petscsys.h>

namespace mpsflume {

// Exit status of a run that wrote a checkpoint because of one of these signals: EX_TEMPFAIL
// of sysexits.h, "try again later". Job scripts resubmit with -restart when they see it.
constexpr int kExitCheckpointedOnSignal = 75;

// Replaces the handlers of SIGTERM and SIGUSR1 in this process. Call once, after
// PetscInitialize (PETSc installs its own SIGTERM handler there unless -no_signal_handler).
PetscErrorCode install_stop_signal_handlers();

// Collective. Whether any rank has received one of the signals; the same answer on every rank.
PetscErrorCode stop_requested_anywhere(MPI_Comm comm, bool *stop);

// The signal number received on this rank, 0 if none (for the log).
int stop_signal_received();

}  // namespace mpsflume
