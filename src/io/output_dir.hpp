#pragma once
// -output_dir before the run writes anything: checked, created, probed for writability and
// cleared of what an earlier run left that this one would not replace.

#include <cstdint>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

namespace mpsflume {

// Collective. Rank 0 inspects and creates `dir`; every rank then raises the same error: not a
// directory, holding an earlier run's output (neither `overwrite` nor `restart_in_place`),
// not creatable or not writable. Then on rank 0: a run continuing in place from the
// checkpoint of `restart_step` removes the outputs after it (an abandoned continuation's);
// with `overwrite`, the earlier run's snapshots, checkpoints, particles.xmf, summary.json,
// step_log.csv, diagnostic_final.h5, paddle.csv and `series_files` go, so that they never mix
// with this run's.
PetscErrorCode prepare_output_directory(MPI_Comm comm, const std::string &dir, bool overwrite, bool restart_in_place,
                                        std::int64_t restart_step, const std::vector<std::string> &series_files);

}  // namespace mpsflume
