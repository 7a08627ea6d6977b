#include "core/integer_options.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace mpsflume {

PetscErrorCode options_int(PetscOptionItems *PetscOptionsObject, const char key[], const char text[], const char man[],
                           PetscInt value, PetscInt *out, PetscBool *set) {
  PetscFunctionBeginUser;
  char given[256];
  PetscBool found = PETSC_FALSE;
  PetscCall(PetscOptionsGetString(nullptr, PetscOptionsObject->prefix, key, given, sizeof(given), &found));
  const char *digits = given + (given[0] == '+' || given[0] == '-');
  bool plain = found && *digits != '\0';
  for (const char *c = digits; plain && *c; ++c) plain = std::isdigit(static_cast<unsigned char>(*c));
  if (plain) {
    errno = 0;
    const long long v = std::strtoll(given, nullptr, 10);
    PetscCheck(errno != ERANGE && v >= PETSC_MIN_INT && v <= PETSC_MAX_INT, PetscOptionsObject->comm,
               PETSC_ERR_ARG_OUTOFRANGE,
               "Option %s = %s is out of range: allowed integers from %lld to %lld (the key's own range may be "
               "narrower: see -help)",
               key, given, (long long)PETSC_MIN_INT, (long long)PETSC_MAX_INT);
  }
  PetscCall(PetscOptionsInt(key, text, man, value, out, set));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
