#include "io/run_output.hpp"

#include "core/collective_status.hpp"
#include "core/log_events.hpp"
#include "core/schedule.hpp"
#include "io/output_dir.hpp"
#include "io/snapshot.hpp"

namespace mpsflume {

PetscErrorCode RunOutput::prepare(MPI_Comm comm, const OutputParams &out, bool in_place, const RunState &restart,
                                  const std::vector<std::string> &series_files, const CheckpointedModules &modules,
                                  CheckpointContext ctx) {
  PetscFunctionBeginUser;
  out_ = out;
  PetscCall(prepare_output_directory(comm, out.output_dir, out.overwrite, in_place, restart.step, series_files));
  const auto open_on_root = [&]() -> PetscErrorCode {
    PetscFunctionBeginUser;
    // The size each series had at the checkpoint when this run continues one, else -1: afresh.
    PetscCall(step_log_.open(out.output_dir, in_place ? restart.step_log_bytes : -1));
    ctx.output_dir = out.output_dir;
    ctx.continued = in_place ? &restart.modules : nullptr;
    PetscCall(modules.open_series(ctx));
    PetscFunctionReturn(0);
  };
  const PetscErrorCode opened = ctx.rank == 0 ? open_on_root() : 0;
  int failed = -1;
  PetscCall(first_failed_rank(comm, opened, &failed));
  PetscCheck(failed < 0, comm, PETSC_ERR_FILE_OPEN,
             "The CSV series (step_log.csv, ...) in -output_dir %s cannot be %s (the reason is above); no step was run",
             out.output_dir.c_str(), in_place ? "continued" : "started");
  xdmf_ = std::make_unique<XdmfWriter>(out.output_dir, "particles.xmf");
  PetscFunctionReturn(0);
}

PetscErrorCode RunOutput::write_snapshot(MPI_Comm comm, const Particles &p, const std::string &options_text,
                                         double end_time, PetscLogEvent event, RunProgress &progress) {
  PetscFunctionBeginUser;
  if (out_.output_interval <= 0) PetscFunctionReturn(0);
  PetscCall(timed(event, [&] {
    return mpsflume::write_snapshot(comm, out_.output_dir, p, progress.t, progress.step, progress.dt, options_text,
                                    *xdmf_);
  }));
  ++progress.outputs;
  progress.next_output = advance_schedule(progress.next_output, out_.output_interval, progress.t + 1e-12 * end_time);
  PetscFunctionReturn(0);
}

void RunOutput::flush_series(const CheckpointedModules &modules) {
  step_log_.flush();
  modules.flush_series();
}

}  // namespace mpsflume
