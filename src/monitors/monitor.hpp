#pragma once
// A monitor: something the run measures and records without acting on the flow (gauges,
// runup, pressure probes, the breaker record, overtopping). The Simulation drives every
// monitor alike through this interface, so that a new one is its own file plus a line in
// make_monitors.cpp (docs/adding-a-monitor.md):
//   read_options  (collective, before any case exists: every key is read, so -help lists it)
//   check_options (collective: the keys' ranges)
//   setup         (collective, once the case is built: checks the options against it, says
//                  whether it has anything to record in this run)
//   restore_state (a restarted run, before any file is opened: MonitorSet::restore_state)
//   series        (the CSV tables it writes; MonitorSet opens, sizes and flushes them)
//   sample        (collective, every -probe_interval of simulated time)
//   removed       (the fluid particles taken out in a step, -escaped_particles remove)
//   save_state    (what a checkpoint stores of it)
//   summarize     (its part of summary.json; rank 0's copy is the one written)

#include <memory>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "boundary/escaped_particles.hpp"
#include "cases/case_builder.hpp"
#include "cases/flume_case.hpp"
#include "cases/tank_params.hpp"
#include "core/csv_table.hpp"
#include "core/named_state.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"
#include "io/hdf5_particles.hpp"
#include "io/run_summary.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

// What a monitor may know of the run, read-only, from set-up to the end. The pointers stay
// valid for the monitor's life (the particles are the Simulation's own, refilled in place).
struct MonitorContext {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  std::string case_type;  // -case
  const Particles *particles = nullptr;
  const MpsParams *mps = nullptr;  // d0 = mps->d0
  const MpsConstants *constants = nullptr;
  const CaseGeometry *geometry = nullptr;
  const FlumeLayout *layout = nullptr;  // the flume's; null in the other cases
  const TankParams *tank = nullptr;
};

// The moment a sample is taken.
struct MonitorSample {
  double t = 0.0;         // simulated time (s)
  double paddle_x = 0.0;  // the piston face's displacement now (m); 0 without a wavemaker
};

// A CSV series of a monitor: its file in -output_dir, the /state key of the checkpoint that
// holds its size (so that a restart continues it there), its columns and the table itself.
struct MonitorSeries {
  std::string file, state_key;
  std::vector<CsvColumn> columns;
  CsvTable *table = nullptr;
};

class Monitor {
 public:
  virtual ~Monitor() = default;

  // Collective. Reads the monitor's keys inside the run's "Probes" block of the options
  // (PetscOptionsBegin/End are the Simulation's: -help prints a section title once).
  virtual PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject) = 0;
  // Collective. Checks what read_options read (errors on `comm`), after the block has ended.
  virtual PetscErrorCode check_options(MPI_Comm /*comm*/) { return 0; }
  // Collective. Checks the options against the case and prepares the measurement; *active
  // false: nothing to record in this run (MonitorSet then drops the monitor).
  virtual PetscErrorCode setup(const MonitorContext &ctx, bool *active) = 0;
  // Every file the monitor may write in any run: -output_overwrite removes them all, so that
  // an earlier run's series never mixes with this one's.
  virtual std::vector<std::string> file_names() const = 0;
  // The series of this run (after setup); the tables are opened on rank 0 only.
  virtual std::vector<MonitorSeries> series() { return {}; }
  // Collective. One sample at the probe time s.t (the same on every rank).
  virtual PetscErrorCode sample(const MonitorSample &s) = 0;
  // The fluid particles removed in the step that ended at `t`, the same list on every rank.
  virtual void removed(const std::vector<EscapedParticle> & /*particles*/, double /*t*/) {}
  // The named state a checkpoint keeps (the same on every rank); `state` holds others' too.
  virtual void save_state(H5State & /*state*/) const {}
  // Not collective (errors on PETSC_COMM_SELF, every rank meets them alike): puts back what
  // save_state stored, from the checkpoint at `path`.
  virtual PetscErrorCode restore_state(const H5State & /*state*/, const std::string & /*path*/) { return 0; }
  // Its part of summary.json at simulated time t; s.flume is set in the flume case.
  virtual void summarize(RunSummary & /*s*/, double /*t*/) const {}
};

using MonitorList = std::vector<std::unique_ptr<Monitor>>;

}  // namespace mpsflume
