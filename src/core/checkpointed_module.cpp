#include "core/checkpointed_module.hpp"

namespace mpsflume {

PetscErrorCode CheckpointedModules::save_state(const CheckpointContext &ctx, H5State &state) const {
  PetscFunctionBeginUser;
  for (CheckpointedModule *m : modules_) PetscCall(m->save_state(ctx, state));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckpointedModules::restore_state(const CheckpointContext &ctx, const H5State &state) const {
  PetscFunctionBeginUser;
  for (CheckpointedModule *m : modules_) PetscCall(m->restore_state(ctx, state));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckpointedModules::open_series(const CheckpointContext &ctx) const {
  PetscFunctionBeginUser;
  for (CheckpointedModule *m : modules_) PetscCall(m->open_series(ctx));
  PetscFunctionReturn(0);
}

void CheckpointedModules::flush_series() const {
  for (CheckpointedModule *m : modules_) m->flush_series();
}

}  // namespace mpsflume
