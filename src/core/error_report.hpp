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

// Not collective. Installs the handler; `case_file` (may be empty) is named in errors that PETSc
// raises while it reads the case file. Callable before PetscInitialize, so that a missing or
// malformed case file, read inside PetscInitialize, is reported the same way.
PetscErrorCode push_compact_error_handler(const std::string &case_file);

// PETSc's own messages for a value of the wrong type ("Input string abc has no numeric value")
// name the value, not the key. Given the options as (key without '-', value) pairs, returns the
// message rewritten to name the key(s) holding that value and the expected type, or "" when
// the message is not such a type error. Pure, so it can be tested without a failing run.
std::string explain_option_type_error(const std::string &message,
                                      const std::vector<std::pair<std::string, std::string>> &options);

// Splits PETSc's options text ("-key value -flag -key2 value2") into (key, value) pairs.
std::vector<std::pair<std::string, std::string>> split_options_text(const std::string &text);

}  // namespace mpsflume
