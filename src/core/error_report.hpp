#pragma once
// mpsflume's PETSc error handler. PETSc's default one prints, with every error, a banner, the
// list of unused options, the library's whole configure line (some 3 kB) and the stack; the
// user's message drowns in it. This one prints the message, the error class and the stack of
// function names, one short line each, on one rank only where the error is collective
// (README.md and docs/user-guide.md, "Errors").

#include <string>
#include <utility>
#include <vector>

#include <petscsys.h>

namespace mpsflume {

// An options file named on the command line by -options_file_yaml or -options_file.
struct CaseFile {
  std::string path;  // as given on the command line
  bool yaml = true;  // -options_file_yaml; PETSc reads an -options_file as YAML only by name or content
};

// Not collective. Installs the handler; `case_files` (all of them, in command-line order; may be
// empty) are the files it looks through to name the one PETSc's YAML reader stopped on: PETSc
// names neither the file nor the problem. Callable before PetscInitialize, so that a missing or
// malformed case file, read inside PetscInitialize, is reported the same way.
PetscErrorCode push_compact_error_handler(const std::vector<CaseFile> &case_files);

// The note the handler appends to a YAML error: the first of `case_files` read as YAML that
// cannot be opened or read or that libyaml rejects, with the reason; all of those files when
// each is fine (the error then lies elsewhere, e.g. in what PETSc makes of the YAML); "" when
// none is read as YAML. Reads the files, so it sees them as they are now, not as PETSc read them.
std::string case_file_note(const std::vector<CaseFile> &case_files);

// PETSc's own messages for a value of the wrong type ("Input string abc has no numeric value")
// name the value, not the key. Given the options as (key without '-', value) pairs, returns the
// message rewritten to name the key(s) holding that value and the expected type, or "" when
// the message is not such a type error. Pure, so it can be tested without a failing run.
std::string explain_option_type_error(const std::string &message,
                                      const std::vector<std::pair<std::string, std::string>> &options);

// Splits PETSc's options text ("-key value -flag -key2 value2") into (key, value) pairs.
std::vector<std::pair<std::string, std::string>> split_options_text(const std::string &text);

}  // namespace mpsflume
