// The Simulation's side of checkpoint and restart: which members make up the RunState,
// putting them back, and continuing the CSV series and the XDMF index of the earlier run.
// The file format is io/checkpoint's; docs/restart.md gives the whole picture.

#include <filesystem>

#include "core/collective_status.hpp"
#include "core/stop_signal.hpp"
#include "io/xdmf_writer.hpp"
#include "simulation.hpp"

namespace mpsflume {

namespace fs = std::filesystem;

PetscErrorCode Simulation::open_csv_series(bool continue_series) {
  PetscFunctionBeginUser;
  const PetscErrorCode opened = rank_ == 0 ? open_csv_series_on_root(continue_series) : 0;
  int failed = -1;
  PetscCall(first_failed_rank(comm_, opened, &failed));
  PetscCheck(failed < 0, comm_, PETSC_ERR_FILE_OPEN,
             "The CSV series (step_log.csv, ...) in -output_dir %s cannot be %s (the reason is above); no step was run",
             out_.output_dir.c_str(), continue_series ? "continued" : "started");
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::open_csv_series_on_root(bool continue_series) {
  PetscFunctionBeginUser;
  const fs::path dir(out_.output_dir);
  const RunState &r = restart_state_;
  // The size each series had at the checkpoint when this run continues one, else -1: afresh.
  const auto at = [continue_series](std::int64_t bytes) { return continue_series ? bytes : std::int64_t{-1}; };
  PetscCall(step_log_.open(out_.output_dir, at(r.step_log_bytes)));
  PetscCall(paddle_.open_csv(out_.output_dir, at(r.paddle_bytes)));
  // A monitor's series continues at the size its checkpoint holds, afresh without one.
  for (const auto &m : monitors_)
    for (MonitorSeries &series : m->series())
      PetscCall(series.table->open(dir / series.file, series.columns,
                                   at(state_value_or(r.monitors, series.state_key.c_str(), std::int64_t{-1}))));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::read_restart_file(Particles &restored, bool *same_layout) {
  PetscFunctionBeginUser;
  int flags[2] = {0, 0};  // the file exists; it lies in -output_dir
  if (rank_ == 0) {
    std::error_code ec;
    const fs::path file(ckpt_.restart);
    flags[0] = fs::is_regular_file(file, ec) ? 1 : 0;
    const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
    flags[1] = flags[0] && fs::exists(out_.output_dir, ec) && fs::equivalent(parent, out_.output_dir, ec) ? 1 : 0;
  }
  PetscCallMPI(MPI_Bcast(flags, 2, MPI_INT, 0, comm_));
  PetscCheck(flags[0], comm_, PETSC_ERR_FILE_OPEN, "Option -restart %s: no such checkpoint file",
             ckpt_.restart.c_str());
  restart_in_place_ = flags[1] != 0;
  std::string written_options;
  PetscCall(read_checkpoint(comm_, ckpt_.restart, restored, restart_state_, &written_options, same_layout));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::restore_from_checkpoint(Particles &&restored, bool same_layout) {
  PetscFunctionBeginUser;
  const RunState &r = restart_state_;
  // The case was built from the options only for its geometry; its particle count is a cheap
  // check that those options are the ones the checkpoint was written with.
  std::int64_t n_built_local = static_cast<std::int64_t>(p_.n_owned), n_built = 0, n_saved = 0;
  PetscCallMPI(MPI_Allreduce(&n_built_local, &n_built, 1, MPI_INT64_T, MPI_SUM, comm_));
  for (std::int64_t n : r.rank_rows) n_saved += n;
  // Particles removed as escaped water are no longer in the file but were built.
  PetscCheck(n_saved + r.escaped.removed == n_built, comm_, PETSC_ERR_ARG_INCOMP,
             "Checkpoint %s holds %lld particles (and %lld removed as escaped water), but the case options give %lld: "
             "restart with the options it was written with (stored in its /options attribute)",
             ckpt_.restart.c_str(), static_cast<long long>(n_saved), static_cast<long long>(r.escaped.removed),
             static_cast<long long>(n_built));
  p_ = std::move(restored);
  step_ = static_cast<PetscInt>(r.step);
  t_ = r.time;
  // Before the particles are binned or partitioned: a NaN coordinate would index no cell.
  PetscCall(check_state(ckpt_.restart));
  if (same_layout) {
    PetscCall(decomp_.restore(r.block_owner, r.decomposition));
  } else {
    decomp_.restore_stats(r.decomposition);
    PetscCall(decomp_.partition(p_));
  }
  dt_ = r.dt;
  next_output_ = r.next_output;
  next_probe_ = r.next_probe;
  // The absorber's state, with -paddle_absorption linear (else nothing).
  paddle_.restore({{r.paddle_error_filtered, r.paddle_error_mean, r.paddle_correction, r.paddle_correction_velocity},
                   r.paddle_eta_measured,
                   r.paddle_eta_target});
  wall_reflections_ = rank_ == 0 ? r.wall_reflections : 0;  // a global sum, counted once
  escapes_.restore(r.escaped);                              // global, held by every rank
  stats_.outputs = static_cast<PetscInt>(r.outputs);
  stats_.ppe_iterations_sum = static_cast<PetscInt>(r.ppe_iterations_sum);
  stats_.ppe_iterations_max = static_cast<PetscInt>(r.ppe_iterations_max);
  stats_.last_ppe_iterations = static_cast<PetscInt>(r.last_ppe_iterations);
  stats_.max_speed = r.max_speed;
  restarts_ = static_cast<PetscInt>(r.restarts + 1);
  last_checkpoint_ = ckpt_.restart;
  last_checkpoint_step_ = step_;
  PistonWavemaker *wavemaker = paddle_.wavemaker();
  if (wavemaker && wavemaker->position(t_) != r.wavemaker_position)
    PetscCall(PetscPrintf(comm_,
                          "  WARNING: the paddle position at t = %.9g s is %.17g m, the checkpoint has %.17g m: "
                          "the wave options differ from the run that wrote it\n",
                          t_, wavemaker->position(t_), r.wavemaker_position));

  // Outputs whose files are not here (a restart into another directory) are not indexed.
  std::vector<char> present(r.xdmf_steps.size(), 1);
  if (rank_ == 0) {
    std::error_code ec;
    for (std::size_t k = 0; k < present.size(); ++k)
      present[k] = fs::exists(fs::path(out_.output_dir) / r.xdmf_steps[k].h5_file, ec) ? 1 : 0;
  }
  if (!present.empty()) PetscCallMPI(MPI_Bcast(present.data(), static_cast<int>(present.size()), MPI_CHAR, 0, comm_));
  std::vector<XdmfWriter::Step> steps;
  for (std::size_t k = 0; k < present.size(); ++k)
    if (present[k]) steps.push_back(r.xdmf_steps[k]);
  PetscCall(xdmf_->restore(comm_, std::move(steps)));
  restarted_ = true;
  PetscCall(PetscPrintf(comm_, "  restarted from %s: step %" PetscInt_FMT ", t = %.9g s, written on %lld rank(s)%s\n",
                        ckpt_.restart.c_str(), step_, t_, static_cast<long long>(r.ranks),
                        same_layout ? ", same decomposition" : ", repartitioned"));
  PetscFunctionReturn(0);
}

RunState Simulation::make_run_state() {
  RunState s;
  s.step = step_;
  s.time = t_;
  s.dt = dt_;
  s.next_output = next_output_;
  s.next_probe = next_probe_;
  s.next_checkpoint = ckpt_schedule_.next_time();
  s.outputs = stats_.outputs;
  s.ppe_iterations_sum = stats_.ppe_iterations_sum;
  s.ppe_iterations_max = stats_.ppe_iterations_max;
  s.last_ppe_iterations = stats_.last_ppe_iterations;
  s.max_speed = stats_.max_speed;
  s.wall_elapsed = MPI_Wtime() - stats_.wall_start;
  s.restarts = restarts_;
  s.wavemaker_position = paddle_.moves() ? paddle_.wavemaker()->position(t_) : 0.0;
  if (paddle_.absorbs()) {
    const PaddleDriveState paddle = paddle_.state();
    s.paddle_error_filtered = paddle.absorber.error_filtered;
    s.paddle_error_mean = paddle.absorber.error_mean;
    s.paddle_correction = paddle.absorber.displacement;
    s.paddle_correction_velocity = paddle.absorber.velocity;
    s.paddle_eta_measured = paddle.eta_measured;
    s.paddle_eta_target = paddle.eta_target;
  }
  s.block_owner = decomp_.owner_map();
  s.decomposition = decomp_.stats();
  s.xdmf_steps = xdmf_->steps();
  if (rank_ == 0) {
    s.step_log_bytes = step_log_.bytes();
    s.paddle_bytes = paddle_.bytes();
  }
  s.escaped = escapes_.record();
  for (const auto &m : monitors_) {
    m->save_state(s.monitors);
    for (MonitorSeries &series : m->series())
      s.monitors.ints[series.state_key] = rank_ == 0 ? series.table->bytes() : -1;
  }
  return s;
}

PetscErrorCode Simulation::write_checkpoint_now() {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(ev_.output, 0, 0, 0, 0));
  ckpt_schedule_.written(t_);  // first, so that the checkpoint holds the next time, not this one
  RunState s = make_run_state();
  // Attributes must be written with the same value on every rank: rank 0's clock and file
  // sizes are the ones that count.
  double wall = s.wall_elapsed;
  std::vector<std::int64_t *> sizes{&s.step_log_bytes, &s.paddle_bytes};
  for (const auto &m : monitors_)
    for (const MonitorSeries &series : m->series()) sizes.push_back(&s.monitors.ints[series.state_key]);
  std::vector<std::int64_t> bytes;
  for (std::int64_t *size : sizes) bytes.push_back(*size);
  PetscCallMPI(MPI_Bcast(&wall, 1, MPI_DOUBLE, 0, comm_));
  PetscCallMPI(MPI_Bcast(bytes.data(), static_cast<int>(bytes.size()), MPI_INT64_T, 0, comm_));
  for (std::size_t k = 0; k < sizes.size(); ++k) *sizes[k] = bytes[k];
  PetscCallMPI(MPI_Allreduce(&wall_reflections_, &s.wall_reflections, 1, MPI_INT64_T, MPI_SUM, comm_));
  s.wall_elapsed = wall;
  PetscCall(write_checkpoint(comm_, out_.output_dir, p_, s, options_text_, 2, &last_checkpoint_));
  last_checkpoint_step_ = step_;
  PetscCall(PetscLogEventEnd(ev_.output, 0, 0, 0, 0));
  PetscCall(
      PetscPrintf(comm_, "  step %" PetscInt_FMT ", t = %.6f s: checkpoint %s\n", step_, t_, last_checkpoint_.c_str()));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::checkpoint_if_due(bool *stop) {
  PetscFunctionBeginUser;
  *stop = false;
  bool signalled = false, due = false;
  PetscCall(stop_requested_anywhere(comm_, &signalled));
  PetscCall(ckpt_schedule_.due(comm_, t_, &due));
  if (!due && !signalled) PetscFunctionReturn(0);
  // With -ppe_pc_reuse_steps k a checkpoint waits for a step after which the Poisson
  // preconditioner is rebuilt (a multiple of k): the restarted run, which starts with a
  // fresh set-up, then repeats the uninterrupted run bit for bit.
  if (!ppe_.at_rebuild_step(step_)) PetscFunctionReturn(0);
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
