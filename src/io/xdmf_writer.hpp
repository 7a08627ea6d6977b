#pragma once
// XDMF index over the per-time HDF5 particle files, so ParaView/VisIt open the whole run as
// one time series. The document holds no data, only references into the HDF5 files.

#include <cstdint>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

namespace mpsflume {

class XdmfWriter {
 public:
  // The document is written to directory/file_name (e.g. "output", "particles.xmf"). HDF5 file
  // names given to add() are relative to `directory`, as XDMF resolves them against the
  // location of the document.
  XdmfWriter(std::string directory, std::string file_name);

  // Collective on comm; call after the HDF5 file is complete (after write_particles_h5).
  // Appends one time step and rewrites the whole document on rank 0, through a temporary file
  // and a rename, so the document on disk is always complete and lists only existing outputs.
  PetscErrorCode add(MPI_Comm comm, const std::string &h5_file_name_relative, double time, std::int64_t n_global);

  struct Step {
    std::string h5_file;
    double time;
    std::int64_t n_global;
  };

  // Collective on comm. Replaces the list (a restart continues the series of the run it
  // continues) and rewrites the document, dropping entries the list no longer has.
  PetscErrorCode restore(MPI_Comm comm, std::vector<Step> steps);

  // Full path of the document.
  std::string path() const;
  std::size_t size() const { return steps_.size(); }
  const std::vector<Step> &steps() const { return steps_; }

 private:
  std::string document() const;
  PetscErrorCode write_document(MPI_Comm comm, int *err) const;

  std::string directory_;
  std::string file_name_;
  std::vector<Step> steps_;
};

}  // namespace mpsflume
