#pragma once
// The run's files in -output_dir as the driver writes them: the folder prepared before anything
// is written, step_log.csv and every module's CSV series (open on rank 0 only: the other
// ranks' tables take rows as no-ops), the particle snapshots and their index particles.xmf.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "core/checkpointed_module.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"
#include "io/checkpoint.hpp"
#include "io/step_log.hpp"
#include "io/xdmf_writer.hpp"

namespace mpsflume {

class RunOutput {
 public:
  // Collective. Prepares out.output_dir (io/output_dir.hpp; `series_files`: the monitors'
  // files, which -output_overwrite removes too), opens step_log.csv and every module's series
  // on rank 0 (modules.open_series), continued at the sizes the checkpoint `restart` recorded
  // when the run continues in place from it (`in_place`), else afresh, and creates
  // particles.xmf's writer. A series rank 0 cannot open is every rank's error, before any step.
  PetscErrorCode prepare(MPI_Comm comm, const OutputParams &out, bool in_place, const RunState &restart,
                         const std::vector<std::string> &series_files, const CheckpointedModules &modules,
                         CheckpointContext ctx);
  // Collective. With -output_interval, the snapshot of `p` at progress.t (counted in
  // progress.outputs, and progress.next_output moves on past t), timed under `event`; without,
  // nothing.
  PetscErrorCode write_snapshot(MPI_Comm comm, const Particles &p, const std::string &options_text, double end_time,
                                PetscLogEvent event, RunProgress &progress);

  // step_log.csv and every module's series to disk as they stand (rank 0 holds them; elsewhere
  // a no-op): before summary.json is written, and before a failing run stops.
  void flush_series(const CheckpointedModules &modules);

  StepLog &step_log() { return step_log_; }
  XdmfWriter &xdmf() { return *xdmf_; }

 private:
  OutputParams out_;
  StepLog step_log_;
  std::unique_ptr<XdmfWriter> xdmf_;
};

}  // namespace mpsflume
