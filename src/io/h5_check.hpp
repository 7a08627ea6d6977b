#pragma once
// Error checking and handle ownership for the HDF5 calls of the I/O module.

#include <hdf5.h>
#include <petscsys.h>

// HDF5 signals failure with a negative herr_t / hid_t / htri_t. Turning it into a PETSc error
// lets the failure travel up the caller's PetscCall chain instead of being lost, and naming
// the call and the rank tells the user which of many ranks hit it. PETSC_ERR_LIB because the
// failing call may read, write or just query (PETSc 3.18 has only direction-specific file codes),
// and HDF5's own error stack, printed by default, names the file and the OS error.
// Use it on assignments too:
//   H5Call(space.id = H5Screate(H5S_SCALAR));
#define H5Call(...)                                                                                                 \
  do {                                                                                                              \
    if ((__VA_ARGS__) < 0)                                                                                          \
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed on rank %d: %s", static_cast<int>(PetscGlobalRank), \
              #__VA_ARGS__);                                                                                        \
  } while (0)

namespace mpsflume {

// Owns one HDF5 identifier so that an early error return does not leak it (a leaked file id
// keeps the file open, and the MPI-IO driver then refuses to reopen it). The success path
// calls close() so that the close itself is checked: closing a file is where HDF5 flushes.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  explicit H5Handle(Closer closer) : closer_(closer) {}
  ~H5Handle() {
    if (id >= 0) (void)closer_(id);
  }
  H5Handle(const H5Handle &) = delete;
  H5Handle &operator=(const H5Handle &) = delete;

  PetscErrorCode close() {
    PetscFunctionBeginUser;
    const hid_t owned = id;
    id = H5I_INVALID_HID;  // a failed close must not be retried by the destructor
    if (owned >= 0) H5Call(closer_(owned));
    PetscFunctionReturn(0);
  }

  hid_t id = H5I_INVALID_HID;

 private:
  Closer closer_;
};

}  // namespace mpsflume
