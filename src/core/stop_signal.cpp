#include "core/stop_signal.hpp"

#include <csignal>

namespace mpsflume {
namespace {

// The one piece of global mutable state in the code, because a POSIX signal handler can
// do nothing else safely: it may only store to a volatile sig_atomic_t. Written only by
// on_stop_signal(), read by the time loop through stop_requested_anywhere().
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal_number) {
  g_stop_signal = signal_number;
}

}  // namespace

PetscErrorCode install_stop_signal_handlers() {
  PetscFunctionBeginUser;
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // Restart interrupted system calls: a signal during a write must not turn into an I/O error.
  action.sa_flags = SA_RESTART;
  PetscCheck(sigaction(SIGTERM, &action, nullptr) == 0 && sigaction(SIGUSR1, &action, nullptr) == 0, PETSC_COMM_SELF,
             PETSC_ERR_SYS, "cannot install the SIGTERM/SIGUSR1 handlers");
  PetscFunctionReturn(0);
}

PetscErrorCode stop_requested_anywhere(MPI_Comm comm, bool *stop) {
  PetscFunctionBeginUser;
  int local = g_stop_signal != 0 ? 1 : 0, any = 0;
  PetscCallMPI(MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, comm));
  *stop = any != 0;
  PetscFunctionReturn(0);
}

int stop_signal_received() {
  return static_cast<int>(g_stop_signal);
}

}  // namespace mpsflume
