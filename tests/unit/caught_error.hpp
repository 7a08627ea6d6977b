#pragma once
// The message of the PETSc error raised while one of these lives, kept instead of printed:
// for tests whose point is the error raised. Each PetscCall it passes on the way out calls the
// handler again, with no message; the first one's is kept.
#include <string>

#include <petscsys.h>

namespace mpsflume::test {

class CaughtError {
 public:
  CaughtError() { PetscPushErrorHandler(keep, &message_); }
  ~CaughtError() { PetscPopErrorHandler(); }
  CaughtError(const CaughtError &) = delete;
  CaughtError &operator=(const CaughtError &) = delete;
  const std::string &message() const { return message_; }

 private:
  static PetscErrorCode keep(MPI_Comm, int, const char *, const char *, PetscErrorCode n, PetscErrorType p,
                             const char *mess, void *ctx) {
    if (p == PETSC_ERROR_INITIAL) *static_cast<std::string *>(ctx) = mess ? mess : "";
    return n;
  }
  std::string message_;
};

}  // namespace mpsflume::test
