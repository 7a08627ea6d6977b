#include "boundary/wall_putback.hpp"

#include <algorithm>

namespace mpsflume {

std::int64_t put_fluid_back_on_walls(Particles &p, const FlumeLayout &layout, const PaddleFace &paddle) {
  std::int64_t count = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    if (p.x[i] < paddle.x && p.y[i] < layout.wall_top) {
      p.x[i] = paddle.x;
      p.u[i] = std::max(p.u[i], paddle.u);
      ++count;
    }
    double nx = 0.0, ny = 0.0;
    const double sigma = layout.bed_signed_distance(p.x[i], p.y[i], &nx, &ny);
    if (sigma >= 0.0) continue;
    p.x[i] -= sigma * nx;
    p.y[i] -= sigma * ny;
    const double un = p.u[i] * nx + p.v[i] * ny;
    if (un < 0.0) {
      p.u[i] -= un * nx;
      p.v[i] -= un * ny;
    }
    ++count;
  }
  return count;
}

PetscErrorCode WallPutback::read_options(PetscOptionItems *PetscOptionsObject) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsBool("-wall_reflection",
                             "Put fluid particles that cross the flume's bed or paddle surface back on it [bool]",
                             nullptr, on_, &on_, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode WallPutback::total(MPI_Comm comm, std::int64_t *total) const {
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Allreduce(&count_, total, 1, MPI_INT64_T, MPI_SUM, comm));
  PetscFunctionReturn(0);
}

PetscErrorCode WallPutback::save_state(const CheckpointContext &ctx, H5State &state) {
  return total(ctx.comm, &state.ints["wall_reflections"]);
}

PetscErrorCode WallPutback::restore_state(const CheckpointContext &ctx, const H5State &state) {
  PetscFunctionBeginUser;
  std::int64_t total = 0;
  PetscCall(state_value(state, "wall_reflections", ctx.path, &total));
  count_ = ctx.rank == 0 ? total : 0;
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
