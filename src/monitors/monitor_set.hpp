#pragma once
// The run's monitors as one: what the Simulation does to each monitor alike, in the order of
// make_monitors.cpp's list, and the -probe_interval schedule on which they sample. To the
// checkpoint it is one module (core/checkpointed_module.hpp) holding every monitor's state.

#include <string>
#include <vector>

#include "core/checkpointed_module.hpp"
#include "monitors/monitor.hpp"

namespace mpsflume {

class MonitorSet : public CheckpointedModule {
 public:
  MonitorSet();  // every monitor of make_monitors()

  // Collective. Inside the run's "Probes" block: each monitor's keys, then -probe_interval.
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject);
  // Collective, after the block: the keys' ranges.
  PetscErrorCode check_options(MPI_Comm comm);
  // Collective, once the case is built: the monitors with nothing to record in this run are
  // dropped (a restarted run's others then take their state back with restore_state, before
  // any series is opened, so that a checkpoint that lacks a monitor's state changes no file).
  PetscErrorCode setup(const MonitorContext &ctx);
  // Every file any monitor may write in any run (-output_overwrite removes them).
  const std::vector<std::string> &file_names() const { return file_names_; }

  // Whether a sample is due at simulated time t; if so, *next_probe moves on past t. Never
  // due without a monitor.
  bool due(double t, double *next_probe) const;
  // Collective. Every monitor's sample.
  PetscErrorCode sample(const MonitorSample &s);
  // The fluid particles removed in the step that ended at t.
  void removed(const std::vector<EscapedParticle> &particles, double t);

  // Rank 0 only: opens every series in ctx.output_dir, continued at the size ctx.continued
  // records (a run continuing in place), else afresh.
  PetscErrorCode open_series(const CheckpointContext &ctx) override;
  void flush_series() override;
  // Not collective. The kept monitors' state into `state`, with the size of each series
  // (rank 0's, ctx.rank; -1 elsewhere) under its key, which goes into *ctx.series_keys.
  PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) override;
  // Not collective (errors on PETSC_COMM_SELF, every rank meets them alike): each kept
  // monitor's state back from the checkpoint ctx.path.
  PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) override;
  void summarize(RunSummary &s, double t) const;

 private:
  MonitorList monitors_;
  std::vector<std::string> file_names_;
  double probe_interval_ = 0.01;  // s
};

}  // namespace mpsflume
