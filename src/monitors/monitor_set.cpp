#include "monitors/monitor_set.hpp"

#include <cmath>
#include <filesystem>

#include "core/check_range.hpp"
#include "core/schedule.hpp"
#include "monitors/make_monitors.hpp"

namespace mpsflume {

MonitorSet::MonitorSet() : monitors_(make_monitors()) {}

PetscErrorCode MonitorSet::read_options(PetscOptionItems *PetscOptionsObject) {
  PetscFunctionBeginUser;
  for (const auto &m : monitors_) PetscCall(m->read_options(PetscOptionsObject));
  PetscCall(PetscOptionsReal("-probe_interval",
                             "Simulated time between probe samples (gauges, runup, breaker, pressure probes) [s], > 0",
                             nullptr, probe_interval_, &probe_interval_, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode MonitorSet::check_options(MPI_Comm comm) {
  PetscFunctionBeginUser;
  for (const auto &m : monitors_) PetscCall(m->check_options(comm));
  MPSFLUME_CHECK_RANGE(comm, probe_interval_ > 0 && std::isfinite(probe_interval_), "-probe_interval", probe_interval_,
                       "probe_interval > 0");
  PetscFunctionReturn(0);
}

PetscErrorCode MonitorSet::setup(const MonitorContext &ctx) {
  PetscFunctionBeginUser;
  MonitorList active;
  for (auto &m : monitors_) {
    for (const std::string &name : m->file_names()) file_names_.push_back(name);
    bool is_active = false;
    PetscCall(m->setup(ctx, &is_active));
    if (is_active) active.push_back(std::move(m));
  }
  monitors_ = std::move(active);
  PetscFunctionReturn(0);
}

bool MonitorSet::due(double t, double *next_probe) const {
  if (monitors_.empty() || t + 1e-12 < *next_probe) return false;
  *next_probe = advance_schedule(*next_probe, probe_interval_, t + 1e-12);
  return true;
}

PetscErrorCode MonitorSet::sample(const MonitorSample &s) {
  PetscFunctionBeginUser;
  for (const auto &m : monitors_) PetscCall(m->sample(s));
  PetscFunctionReturn(0);
}

void MonitorSet::removed(const std::vector<EscapedParticle> &particles, double t) {
  for (const auto &m : monitors_) m->removed(particles, t);
}

PetscErrorCode MonitorSet::open_series(const CheckpointContext &ctx) {
  PetscFunctionBeginUser;
  for (const auto &m : monitors_)
    for (MonitorSeries &series : m->series()) {
      const std::int64_t continue_at =
          ctx.continued ? state_value_or(*ctx.continued, series.state_key.c_str(), std::int64_t{-1}) : -1;
      PetscCall(series.table->open(std::filesystem::path(ctx.output_dir) / series.file, series.columns, continue_at));
    }
  PetscFunctionReturn(0);
}

void MonitorSet::flush_series() {
  for (const auto &m : monitors_)
    for (const MonitorSeries &series : m->series()) series.table->flush();
}

PetscErrorCode MonitorSet::save_state(const CheckpointContext &ctx, H5State &state) {
  for (const auto &m : monitors_) {
    m->save_state(state);
    for (MonitorSeries &series : m->series()) {
      state.ints[series.state_key] = ctx.rank == 0 ? series.table->bytes() : -1;
      if (ctx.series_keys) ctx.series_keys->push_back(series.state_key);
    }
  }
  return 0;
}

PetscErrorCode MonitorSet::restore_state(const CheckpointContext &ctx, const H5State &state) {
  PetscFunctionBeginUser;
  for (const auto &m : monitors_) PetscCall(m->restore_state(state, ctx.path));
  PetscFunctionReturn(0);
}

void MonitorSet::summarize(RunSummary &s, double t) const {
  for (const auto &m : monitors_) m->summarize(s, t);
}

}  // namespace mpsflume
