#pragma once
// The one range check of every option reader, so that every range error reads the same way:
//   Option -KEY = VALUE is out of range: allowed RANGE
// The value goes through PETSc's printf (users and tests see "0." for 0, as in PETSc's own
// messages); the range is a printf format of its own, formatted with std::snprintf first,
// because ranges that depend on other values (2 d0 = 0.01 m) need their numbers written as
// people write them, and PETSc's %g writes 1 as "1.".

#include <cstdio>

#include <petscsys.h>

// Collective on comm when the condition is the same on every rank (it is for option values).
// A NaN fails every condition written as "value is in the range", so write them that way.
#define MPSFLUME_CHECK_RANGE(comm, cond, key, value, ...)                                                         \
  do {                                                                                                            \
    if (!(cond)) {                                                                                                \
      char mpsflume_range_[320];                                                                                  \
      std::snprintf(mpsflume_range_, sizeof(mpsflume_range_), __VA_ARGS__);                                       \
      SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Option %s = %g is out of range: allowed %s", key, (double)(value), \
              mpsflume_range_);                                                                                   \
    }                                                                                                             \
  } while (0)
