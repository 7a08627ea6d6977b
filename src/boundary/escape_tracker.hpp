#pragma once
// The run's side of -escaped_particles (boundary/escaped_particles.hpp): the policy, the
// removals of the step just taken and the record kept for step_log.csv, the checkpoint and
// summary.json, with the first few removals logged on stdout.

#include <cstdint>
#include <string>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "boundary/escaped_particles.hpp"
#include "core/checkpointed_module.hpp"
#include "core/domain_box.hpp"
#include "core/named_state.hpp"
#include "core/particles.hpp"

namespace mpsflume {

class EscapeTracker : public CheckpointedModule {
 public:
  // -escaped_particles, inside the options block -help lists it in.
  PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject);
  EscapePolicy policy() const { return policy_; }
  // The policy as the key names it (summary.json's word for it).
  const char *policy_name() const { return policy_ == EscapePolicy::kRemove ? "remove" : "stop"; }
  // What a report of fluid outside the domain adds under the stop policy (empty under
  // remove): how to let it go; `crest`: the flume ends at a crest, over which water leaves.
  std::string outside_hint(bool crest) const;

  // Collective. With -escaped_particles remove, fluid that left `box` goes, each rank its
  // own, before the next migration (which could not place it); the step's list, gathered and
  // sorted by id, is the same on any rank count, and so are the totals and the first few
  // logged (as of `step` ending at `t`). With stop, nothing is removed.
  PetscErrorCode remove(MPI_Comm comm, Particles &p, const DomainBox &box, PetscInt step, double t);
  // The particles the last remove() took out, the same on every rank, and their number.
  const std::vector<EscapedParticle> &removed_this_step() const { return step_; }
  std::int64_t count_this_step() const { return this_step_; }

  // Global: the same on every rank. A restarted run takes the checkpoint's back.
  const EscapeRecord &record() const { return record_; }
  // What a checkpoint keeps of the record, under the tracker's names: the total removed and
  // the first few (empty arrays when none), the same on every rank. Not collective.
  PetscErrorCode save_state(const CheckpointContext &ctx, H5State &state) override;
  // Not collective. The record back from the checkpoint ctx.path; one written before escaped
  // water existed has none to continue: nothing removed.
  PetscErrorCode restore_state(const CheckpointContext &ctx, const H5State &state) override;

 private:
  EscapePolicy policy_ = EscapePolicy::kStop;
  EscapeRecord record_;
  std::int64_t this_step_ = 0;
  std::vector<EscapedParticle> local_, step_;
};

}  // namespace mpsflume
