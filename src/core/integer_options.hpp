#pragma once
// PETSc reads an integer option into a 32-bit PetscInt and keeps the low bits of a larger
// value: -wave_seed 4294967297 would run as seed 1, silently. Every integer key of the code is
// read through options_int, which refuses such a value with the same message as every other
// range error ("Option -KEY = VALUE is out of range: allowed ...") before PETSc reads it.

#include <petscsys.h>

namespace mpsflume {

// PetscOptionsInt with that check first; called inside PetscOptionsBegin/End as
//   PetscCall(options_int(PetscOptionsObject, "-key", "help", nullptr, value, &value, nullptr));
// Collective on the block's communicator. Only a value written as a plain decimal integer
// (an optional sign, then digits) is checked; other spellings (PETSc's "DEFAULT", ...) and
// the key's own range are left to PETSc and to the reader.
PetscErrorCode options_int(PetscOptionItems *PetscOptionsObject, const char key[], const char text[], const char man[],
                           PetscInt value, PetscInt *out, PetscBool *set);

}  // namespace mpsflume
