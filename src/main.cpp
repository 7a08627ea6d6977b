// mpsflume: parse the options, run the case, report. Everything else lives in the library.

#include <petscsys.h>

#include <fcntl.h>
#include <strings.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <set>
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

// The text -help prints, caught while the options are read again. PETSc prints help only
// through one hook, the global function pointer PetscHelpPrintf, whose arguments (a
// communicator and the format) carry no context of ours: the catcher installs the hook for
// its own lifetime only, and the hook finds the live catcher through the one pointer kept here.
class HelpTextCatcher {
 public:
  HelpTextCatcher() : saved_(PetscHelpPrintf) {
    live() = this;
    PetscHelpPrintf = append;
  }
  ~HelpTextCatcher() {
    PetscHelpPrintf = saved_;
    live() = nullptr;
  }
  HelpTextCatcher(const HelpTextCatcher &) = delete;
  HelpTextCatcher &operator=(const HelpTextCatcher &) = delete;
  const std::string &text() const { return text_; }

 private:
  static HelpTextCatcher *&live() {
    static HelpTextCatcher *catcher = nullptr;
    return catcher;
  }
  static PetscErrorCode append(MPI_Comm, const char format[], ...) {
    if (!live()) return 0;
    va_list args;
    va_start(args, format);
    char buf[4096];
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    live()->text_ += buf;
    return 0;
  }

  PetscErrorCode (*saved_)(MPI_Comm, const char[], ...);
  std::string text_;
};

// Collective. Every key this executable reads with these options: read them again as under
// -help, with its text caught, and take the names it lists.
PetscErrorCode known_keys(MPI_Comm comm, const std::string &case_name, std::set<std::string> &keys) {
  PetscFunctionBeginUser;
  std::string text;
  {
    const HelpTextCatcher catcher;
    PetscCall(PetscOptionsSetValue(nullptr, "-help", nullptr));
    // PETSc notes each section as printed when it is first read, with or without -help; a
    // fresh record lets this second reading print them.
    PetscCall(PetscOptionsHelpPrintedDestroy(&PetscOptionsHelpPrintedSingleton));
    // The lists of solver types bypass the hook and go to stdout: hide them meanwhile.
    std::fflush(stdout);
    const int out = dup(STDOUT_FILENO), null = open("/dev/null", O_WRONLY);
    if (out >= 0 && null >= 0) dup2(null, STDOUT_FILENO);
    PetscErrorCode ierr = 0;
    {
      mpsflume::Simulation probe;
      ierr = probe.read_options(comm, case_name);
    }
    std::fflush(stdout);
    if (out >= 0 && null >= 0) dup2(out, STDOUT_FILENO);
    if (out >= 0) close(out);
    if (null >= 0) close(null);
    text = catcher.text();
    PetscCall(PetscOptionsClearValue(nullptr, "-help"));
    PetscCall(ierr);
  }
  // A key is "-name" after a blank, "(" or ","; "-ds_*" in a help line is a family, not a key.
  for (std::size_t k = 0; k + 1 < text.size(); ++k) {
    const bool starts = text[k] == '-' && (k == 0 || std::isspace(static_cast<unsigned char>(text[k - 1])) ||
                                           text[k - 1] == '(' || text[k - 1] == ',');
    if (!starts || !std::islower(static_cast<unsigned char>(text[k + 1]))) continue;
    std::size_t e = k + 1;
    while (e < text.size() && (std::islower(static_cast<unsigned char>(text[e])) ||
                               std::isdigit(static_cast<unsigned char>(text[e])) || text[e] == '_'))
      ++e;
    if (text[e - 1] != '_') keys.insert(text.substr(k + 1, e - k - 1));
    k = e - 1;
  }
  PetscFunctionReturn(0);
}

std::size_t edit_distance(const std::string &a, const std::string &b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Up to three valid keys close to `name`: a few edits away (a third of its length, at least
// two), nearest first.
std::string nearest_keys(const std::string &name, const std::set<std::string> &keys) {
  std::vector<std::pair<std::size_t, std::string>> close;
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  for (const auto &k : keys) {
    const std::size_t d = edit_distance(name, k);
    if (d <= limit) close.emplace_back(d, k);
  }
  std::sort(close.begin(), close.end());
  std::string out;
  for (std::size_t n = 0; n < close.size() && n < 3; ++n) out += (n ? " or -" : "-") + close[n].second;
  return out;
}

// Collective. Any key nobody read is a typo or a key of another version: stop before work,
// naming the nearest valid keys.
PetscErrorCode check_unused_options(MPI_Comm comm, const std::string &case_name) {
  PetscFunctionBeginUser;
  // PETSc reads these two only in PetscFinalize: asking for them here marks them as read.
  for (const char *late : {"-options_view", "-options_left"}) {
    PetscBool given = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, late, &given));
  }
  PetscInt n_left = 0;
  char **names = nullptr, **values = nullptr;
  PetscCall(PetscOptionsLeftGet(nullptr, &n_left, &names, &values));
  std::vector<std::string> unknown(names, names + n_left);
  PetscCall(PetscOptionsLeftRestore(nullptr, &n_left, &names, &values));
  if (unknown.empty()) PetscFunctionReturn(0);
  std::set<std::string> keys;
  PetscCall(known_keys(comm, case_name, keys));
  std::string list;
  for (const auto &name : unknown) {
    if (!list.empty()) list += "; ";
    list += "-" + name;
    const std::string hint = nearest_keys(name, keys);
    if (!hint.empty()) list += " (did you mean " + hint + "?)";
  }
  SETERRQ(comm, PETSC_ERR_ARG_WRONG,
          "Unknown option(s): %s. Run with -help to list every key; case files must use these names.", list.c_str());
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
  PetscCall(check_unused_options(comm, case_name_from_args(argc, argv)));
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
