#pragma once
// Checkpoints: the complete state of a run at the end of a step, so that it can continue
// from there (-restart) on the same or another number of ranks.
//
// A checkpoint is a particle file of hdf5_particles (every field of the output contract,
// all doubles in full precision, plus /options) with a /state group holding the RunState
// below. On the writer's number of ranks every rank reads back exactly the rows it wrote,
// in the same order, and the saved block-to-rank map is reinstalled: the continued run then
// performs the same floating-point operations in the same order as an uninterrupted one.
// docs/restart.md describes the layout and the guarantee.

#include <cstdint>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "core/named_state.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"
#include "io/hdf5_particles.hpp"
#include "io/xdmf_writer.hpp"
#include "parallel/decomposition.hpp"

namespace mpsflume {

// Everything besides the particles that the time loop carries from one step to the next,
// and the records that the outputs and summary of the continued run need.
struct RunState {
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  double next_output = 0.0, next_probe = 0.0, next_checkpoint = 0.0;
  // Run statistics, continued rather than restarted.
  std::int64_t outputs = 0, ppe_iterations_sum = 0, ppe_iterations_max = 0, last_ppe_iterations = 0;
  double max_speed = 0.0;
  double wall_elapsed = 0.0;  // wall-clock seconds of this and all earlier segments of the run
  std::int64_t restarts = 0;  // how many times the run was continued from a checkpoint
  std::vector<int> block_owner;
  MigrationStats decomposition;
  std::vector<XdmfWriter::Step> xdmf_steps;  // the outputs written so far, for particles.xmf
  // Sizes of the CSV series at the checkpoint (-1: not written), so that a restart cuts off
  // rows of a later, abandoned continuation.
  std::int64_t step_log_bytes = -1;
  // The named state of the modules that keep their own (core/named_state.hpp: the monitors,
  // the paddle, the escaped-water record, the wall put-backs), their series' sizes included,
  // stored beside the entries above under the names the modules give. Read back, it holds every named entry of the
  // checkpoint; each module takes its own.
  H5State modules;
  std::vector<std::int64_t> rank_rows;  // owned particles per writing rank (set by write)
  std::int64_t ranks = 0;               // number of writing ranks (set by write)
};

// The time loop's own state: where it is, what is due next and the statistics the summary
// reports. A checkpoint carries it as it is; only the restart count goes up on the way back.
struct RunProgress {
  PetscInt step = 0;
  double t = 0.0, dt = 0.0;
  double next_output = 0.0, next_probe = 0.0;
  PetscInt outputs = 0, ppe_iterations_sum = 0, ppe_iterations_max = 0, last_ppe_iterations = 0;
  double max_speed = 0.0;
  PetscInt restarts = 0;
  double wall_start = 0.0;  // MPI_Wtime() of the run's start, shifted back by its earlier segments
};
void save_progress(const RunProgress &progress, RunState &state);
void restore_progress(const RunState &state, RunProgress &progress);

// The driver's own part of a checkpoint: its progress, the simulated time the next checkpoint
// is due, the decomposition (block map and statistics), the outputs particles.xmf indexes so
// far and step_log.csv's size (`step_log_bytes`: rank 0's, -1 elsewhere; agree_with_rank_0
// settles it). The modules that keep state of their own add theirs to state.modules.
void save_run_state(const RunProgress &progress, double next_checkpoint, const Decomposition &decomp,
                    const XdmfWriter &xdmf, std::int64_t step_log_bytes, RunState &state);

// Collective. The decomposition back from a checkpoint: read on its writer's number of ranks
// (`same_layout`), the saved block map; otherwise `p` partitioned afresh. Its statistics
// (repartitions, rebalancing history) continue either way.
PetscErrorCode restore_decomposition(const RunState &state, bool same_layout, Particles &p, Decomposition &decomp);

// Collective. Attributes must be written with the same value on every rank: rank 0's clock
// (wall_elapsed) and its sizes of the CSV series (step_log_bytes and the modules'
// `series_keys` among state.modules.ints) are the ones that count.
PetscErrorCode agree_with_rank_0(MPI_Comm comm, const std::vector<std::string> &series_keys, RunState &state);

// Collective. The checkpoint `path` of -restart, checked to exist, and whether it lies in
// `output_dir` itself (*in_place: the run continues the series there); read_checkpoint's
// results otherwise.
PetscErrorCode read_restart(MPI_Comm comm, const std::string &path, const std::string &output_dir, Particles &p,
                            RunState &state, bool *in_place, bool *same_layout);

// Collective. The case built from the options (`built`, owned particles) is used only for its
// geometry; its particle count, less the `removed` particles the checkpoint's run took out as
// escaped water, is a cheap check that those options are the ones the checkpoint `path` was
// written with.
PetscErrorCode check_restart_count(MPI_Comm comm, const std::string &path, const RunState &state, std::int64_t removed,
                                   const Particles &built);

// Collective. particles.xmf continues with the checkpoint's outputs whose files are in
// `output_dir` (a restart into another directory indexes none of the earlier run's).
PetscErrorCode restore_xdmf_index(MPI_Comm comm, const RunState &state, const std::string &output_dir,
                                  XdmfWriter &xdmf);

// "checkpoint_<step, 6 digits>.h5"
std::string checkpoint_file_name(std::int64_t step);
// The step of a checkpoint_NNNNNN.h5 or step_NNNNNN.h5 file name; -1 for any other name.
std::int64_t step_of_file_name(const std::string &name, const std::string &prefix);

// Collective. Writes checkpoint_<state.step>.h5 in `dir` (through a temporary name and a
// rename), then keeps only the `keep` newest checkpoints there. Returns the path written.
PetscErrorCode write_checkpoint(MPI_Comm comm, const std::string &dir, const Particles &p, const RunState &state,
                                const std::string &options_text, int keep, std::string *path);

// Collective. Reads a checkpoint: on its writer's number of ranks each rank gets its own
// rows back (*same_layout true), otherwise an even slice of them for partition().
PetscErrorCode read_checkpoint(MPI_Comm comm, const std::string &path, Particles &p, RunState &state,
                               std::string *options_text, bool *same_layout);

// Not collective (rank 0). Removes step_*.h5 and checkpoint_*.h5 files in `dir` of steps after
// `step`: the outputs of a continuation that is being replaced.
void remove_outputs_after(const std::string &dir, std::int64_t step);

// When the next checkpoint is due: every `interval` s of simulated time and every
// `wall_interval` s of wall-clock time (either may be off).
class CheckpointSchedule {
 public:
  // `next_time`: the simulated time of the next checkpoint (restored on restart).
  void start(const CheckpointParams &params, double next_time);
  // Collective: the same answer on every rank (rank 0's clock decides the wall-clock part).
  PetscErrorCode due(MPI_Comm comm, double t, bool *due);
  // After a checkpoint at simulated time t.
  void written(double t);
  double next_time() const { return next_time_; }

 private:
  CheckpointParams params_;
  double next_time_ = 0.0;
  double last_wall_ = 0.0;
};

}  // namespace mpsflume
