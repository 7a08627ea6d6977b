// mpsflume: parse the options, run the case, report. Everything else lives in the library.

#include <petscsys.h>

#include <strings.h>

#include <string>
#include <vector>

#include "core/error_report.hpp"
#include "core/stop_signal.hpp"
#include "io/hdf5_particles.hpp"
#include "simulation.hpp"

static const char help[] =
    "mpsflume: MPS simulation of wave breaking and swash on impermeable and permeable slopes.\n"
    "Usage: mpirun -n N mpsflume -options_file_yaml input/CASE.yaml [-key value ...]\n"
    "Every key below can be set in the YAML case file or on the command line.\n\n";

namespace {

// Every options file, in the order PETSc reads them (PetscOptionsInsertArgs: names matched
// without regard to case, a file name never starts with '-'), so that an error can name the
// one that failed.
std::vector<mpsflume::CaseFile> case_files_from_args(int argc, char **argv) {
  std::vector<mpsflume::CaseFile> files;
  for (int a = 1; a + 1 < argc; ++a) {
    const bool yaml = strcasecmp(argv[a], "-options_file_yaml") == 0;
    if (!yaml && strcasecmp(argv[a], "-options_file") != 0) continue;
    if (argv[a + 1][0] == '-') continue;
    files.push_back({argv[a + 1], yaml});
    ++a;
  }
  return files;
}

// The case name (output directory default) is the stem of the first case file: later ones
// layer presets (input/solver/) on it.
std::string case_name_from_args(int argc, char **argv) {
  const auto files = case_files_from_args(argc, argv);
  if (files.empty()) return "";
  std::string path = files.front().path;
  const auto slash = path.find_last_of('/');
  if (slash != std::string::npos) path = path.substr(slash + 1);
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos ? path : path.substr(0, dot);
}

// Collective. Any key nobody read is a typo or a key of another version: stop before work.
PetscErrorCode check_unused_options(MPI_Comm comm) {
  PetscFunctionBeginUser;
  PetscInt n_left = 0;
  char **names = nullptr, **values = nullptr;
  PetscCall(PetscOptionsLeftGet(nullptr, &n_left, &names, &values));
  std::string list;
  for (PetscInt k = 0; k < n_left; ++k) {
    if (!list.empty()) list += ", ";
    list += "-";
    list += names[k];
  }
  const PetscInt n_unknown = n_left;  // LeftRestore zeroes its count
  PetscCall(PetscOptionsLeftRestore(nullptr, &n_left, &names, &values));
  PetscCheck(n_unknown == 0, comm, PETSC_ERR_ARG_WRONG,
             "Unknown option(s): %s. Run with -help to list every key; case files must use these names.",
             list.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode run_main(int argc, char **argv, bool *stopped_on_signal) {
  PetscFunctionBeginUser;
  const MPI_Comm comm = PETSC_COMM_WORLD;
  PetscBool help_requested = PETSC_FALSE;
  PetscCall(PetscOptionsHasHelp(nullptr, &help_requested));
  // Per-phase seconds for summary.json come from PETSc's log even without -log_view.
  PetscCall(PetscLogDefaultBegin());
  mpsflume::Simulation sim;
  PetscCall(sim.read_options(comm, case_name_from_args(argc, argv)));
  if (help_requested) PetscFunctionReturn(0);
  PetscCall(check_unused_options(comm));
  // Installed before the set-up, so that a signal during it is not lost: it is acted on at the
  // end of the first step.
  PetscCall(mpsflume::install_stop_signal_handlers());
  PetscCall(sim.initialize());
  PetscCall(sim.run());
  *stopped_on_signal = sim.stopped_on_signal();
  PetscFunctionReturn(0);
}

}  // namespace

// PETSc error codes share the range of exit statuses: a failure must never read as 75.
int exit_status_of_error(PetscErrorCode ierr) {
  return ierr > 0 && ierr < 256 && ierr != mpsflume::kExitCheckpointedOnSignal ? static_cast<int>(ierr) : 1;
}

int main(int argc, char **argv) {
  // Before PetscInitialize, which reads the case file: its errors are reported compactly too.
  if (mpsflume::push_compact_error_handler(case_files_from_args(argc, argv))) return 1;
  const PetscErrorCode init = PetscInitialize(&argc, &argv, nullptr, help);
  if (init) return exit_status_of_error(init);
  bool stopped_on_signal = false;
  const PetscErrorCode ierr = run_main(argc, argv, &stopped_on_signal);
  if (ierr) mpsflume::shut_down_hdf5();
  // A failed run exits non-zero through PETSc's error path; finalize either way.
  const PetscErrorCode fin = PetscFinalize();
  if (ierr) return exit_status_of_error(ierr);
  if (fin) return 1;
  // The job script's cue to resubmit with -restart (README.md, docs/restart.md).
  return stopped_on_signal ? mpsflume::kExitCheckpointedOnSignal : 0;
}
