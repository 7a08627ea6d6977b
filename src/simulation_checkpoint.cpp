// The Simulation's side of checkpoint and restart: handing its state and its modules' to
// io/checkpoint and taking them back. docs/restart.md gives the whole picture.

#include "core/stop_signal.hpp"
#include "simulation.hpp"

namespace mpsflume {

CheckpointContext Simulation::module_context(double t) const {
  return {comm_, rank_, t, opt_.out.output_dir, opt_.checkpoint.restart};
}

PetscErrorCode Simulation::restore_from_checkpoint(Particles &&restored, bool same_layout) {
  PetscFunctionBeginUser;
  const RunState &r = restart_state_;
  // The escaped total, global and held by every rank, is back already (initialize()).
  PetscCall(check_restart_count(comm_, opt_.checkpoint.restart, r, escapes_.record().removed, p_));
  p_ = std::move(restored);
  restore_progress(r, run_);
  // Before the particles are binned or partitioned: a NaN coordinate would index no cell.
  PetscCall(check_state(opt_.checkpoint.restart));
  PetscCall(restore_decomposition(r, same_layout, p_, decomp_));
  last_checkpoint_ = opt_.checkpoint.restart;
  PetscCall(restore_xdmf_index(comm_, r, opt_.out.output_dir, output_.xdmf()));
  restarted_ = true;
  PetscCall(PetscPrintf(comm_, "  restarted from %s: step %" PetscInt_FMT ", t = %.9g s, written on %lld rank(s)%s\n",
                        opt_.checkpoint.restart.c_str(), run_.step, run_.t, static_cast<long long>(r.ranks),
                        same_layout ? ", same decomposition" : ", repartitioned"));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::write_checkpoint_now() {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(ev_.output, 0, 0, 0, 0));
  ckpt_schedule_.written(run_.t);  // first, so that the checkpoint holds the next time, not this one
  RunState s;
  const std::int64_t step_log_bytes = rank_ == 0 ? output_.step_log().bytes() : -1;  // agreed below
  save_run_state(run_, ckpt_schedule_.next_time(), decomp_, output_.xdmf(), step_log_bytes, s);
  std::vector<std::string> series_keys;
  CheckpointContext ctx = module_context(run_.t);
  ctx.series_keys = &series_keys;
  PetscCall(modules_.save_state(ctx, s.modules));  // collective: the put-backs are summed
  PetscCall(agree_with_rank_0(comm_, series_keys, s));
  PetscCall(write_checkpoint(comm_, opt_.out.output_dir, p_, s, options_text_, 2, &last_checkpoint_));
  PetscCall(PetscLogEventEnd(ev_.output, 0, 0, 0, 0));
  PetscCall(PetscPrintf(comm_, "  step %" PetscInt_FMT ", t = %.6f s: checkpoint %s\n", run_.step, run_.t,
                        last_checkpoint_.c_str()));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::checkpoint_if_due(bool *stop) {
  PetscFunctionBeginUser;
  *stop = false;
  bool signalled = false, due = false;
  PetscCall(stop_requested_anywhere(comm_, &signalled));
  PetscCall(ckpt_schedule_.due(comm_, run_.t, &due));
  if (!due && !signalled) PetscFunctionReturn(0);
  // With -ppe_pc_reuse_steps k a checkpoint waits for a step after which the Poisson
  // preconditioner is rebuilt (a multiple of k): the restarted run, which starts with a
  // fresh set-up, then repeats the uninterrupted run bit for bit.
  if (!ppe_.at_rebuild_step(run_.step)) PetscFunctionReturn(0);
  PetscCall(PetscLogStagePush(ev_.stage_output));
  PetscCall(write_checkpoint_now());
  PetscCall(PetscLogStagePop());
  if (signalled) {
    stopped_on_signal_ = true;
    *stop = true;
    PetscCall(PetscPrintf(comm_, "  stop requested by a signal: continue with -restart %s (exit status %d)\n",
                          last_checkpoint_.c_str(), kExitCheckpointedOnSignal));
  }
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
