#pragma once
// A last guard of the flume's walls, not in the paper (-wall_reflection; docs/theory.md,
// "Wall reflection"). Under a swash film the bed's wall particles are free-surface (p = 0)
// rows, so nothing but the collision model pushes a fluid particle back; over many steps one
// can sink between two wall particles into the dummy rows, where its number density and
// pressure explode. Any fluid particle whose centre has crossed the bed's surface line (or
// the paddle face) is put back on it and loses its velocity into the wall. In a
// well-resolved region this never acts; the count is reported in summary.json so a run
// shows how often it did.

#include <cstdint>
#include <string>

#include <mpi.h>
#include <petscsys.h>

#include "cases/flume_case.hpp"
#include "core/checkpointed_module.hpp"
#include "core/named_state.hpp"
#include "core/particles.hpp"

namespace mpsflume {

// The paddle's face at the end of the step: its x and its velocity along x (m, m/s).
struct PaddleFace {
  double x = 0.0;
  double u = 0.0;
};

// For owned fluid i, in this order:
//   - behind the paddle face (x_i < paddle.x) below the paddle's top (y_i < layout.wall_top):
//     x_i = paddle.x, u_i = max(u_i, paddle.u);
//   - below the bed (sigma_i = layout.bed_signed_distance(x_i, y_i) < 0, unit normal n_i into
//     the water): r_i -= sigma_i n_i (onto the bed line), and where u_i . n_i < 0 that normal
//     part is removed (the tangential part stays, and so does a normal part leaving the bed).
// Returns how many put-backs it made (a particle put back from both counts twice).
std::int64_t put_fluid_back_on_walls(Particles &p, const FlumeLayout &layout, const PaddleFace &paddle);

// The run's side of -wall_reflection: whether the flume's walls put fluid back, and how many
// put-backs this rank's particles had, summed over the steps, for summary.json and the
// checkpoint.
class WallPutback : public CheckpointedModule {
 public:
  // -wall_reflection, inside the options block -help lists it in.
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject);
  bool on() const { return on_ == PETSC_TRUE; }

  // put_fluid_back_on_walls over the owned particles, counted.
  void apply(Particles &p, const FlumeLayout &layout, const PaddleFace &paddle) {
    count_ += put_fluid_back_on_walls(p, layout, paddle);
  }
  // Collective: the put-backs of all ranks.
  PetscErrorCode total(MPI_Comm comm, std::int64_t *total) const;
  // Collective. What a checkpoint keeps of the count: the total, under wall_reflections.
  PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) override;
  // Not collective. A restarted run continues the total of the checkpoint ctx.path, a global
  // sum: rank 0 (ctx.rank) counts it, once.
  PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) override;

 private:
  PetscBool on_ = PETSC_TRUE;
  std::int64_t count_ = 0;
};

}  // namespace mpsflume
