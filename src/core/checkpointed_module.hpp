#pragma once
// A module that keeps run state of its own across a checkpoint (the paddle, the escaped-water
// record, the wall put-backs, the monitors): what it stores, what it takes back and the CSV
// series it continues, all through one interface, so that the Simulation walks one list of
// them and names none. The state goes under the module's own names (core/named_state.hpp).

#include <string>
#include <utility>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "core/named_state.hpp"

namespace mpsflume {

// What a module may need to save, restore or open its series; each call reads its own fields.
struct CheckpointContext {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  double t = 0.0;          // simulated time of the checkpoint written or read (s)
  std::string output_dir;  // open_series: where the series are
  std::string path;        // restore_state: the checkpoint read, for the errors to name
  // save_state: each series' size key is added here, for agree_with_rank_0 (io/checkpoint).
  std::vector<std::string> *series_keys = nullptr;
  // open_series: the checkpoint's named state when the run continues in place (each series
  // then continues at the size recorded there), null for series started afresh.
  const H5State *continued = nullptr;
};

class CheckpointedModule {
 public:
  virtual ~CheckpointedModule() = default;
  // Collective (a module may reduce). Adds the module's state to `state` (which holds the
  // others' too), the size of each series it writes (rank 0's; -1 elsewhere) under a key it
  // adds to *ctx.series_keys.
  virtual PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) = 0;
  // Collective (a module may print). Takes back what save_state stored; an entry it needs and
  // `state` lacks is an error naming ctx.path and the entry.
  virtual PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) = 0;
  // Rank 0 only: opens the module's CSV series in ctx.output_dir (none by default).
  virtual PetscErrorCode open_series(const CheckpointContext & /*ctx*/) { return 0; }
  // The rows of its series so far to disk (where open).
  virtual void flush_series() {}
};

// The run's modules with state, walked in the order given.
class CheckpointedModules {
 public:
  explicit CheckpointedModules(std::vector<CheckpointedModule *> modules) : modules_(std::move(modules)) {}
  // Collective. Every module's save_state, then restore_state, open_series (rank 0 only),
  // flush_series, in the list's order.
  PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) const;
  PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) const;
  PetscErrorCode open_series(const CheckpointContext &ctx) const;
  void flush_series() const;

 private:
  std::vector<CheckpointedModule *> modules_;
};

}  // namespace mpsflume
