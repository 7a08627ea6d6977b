#pragma once
// Escaped water (-escaped_particles remove): fluid particles that have left the case's
// domain box are taken out of the run instead of stopping it, and every removal is
// recorded (docs/user-guide.md, "Escaped water").

#include <cstdint>
#include <vector>

#include <mpi.h>
#include <petscsys.h>

#include "core/domain_box.hpp"
#include "core/particles.hpp"

namespace mpsflume {

enum class EscapePolicy { kStop, kRemove };

struct EscapedParticle {
  double time = 0.0;  // s, the end of the step in which it left
  std::int64_t id = -1;
  double x = 0.0, y = 0.0;  // m, where it was when removed
};

// The run's record of removals: a global total and the first few, the same on every rank
// count (ordered by time, then id).
struct EscapeRecord {
  static constexpr std::size_t kFirstKept = 5;
  std::int64_t removed = 0;
  std::vector<EscapedParticle> first;
};

// Removes from the owned particles every fluid particle whose state is finite and whose
// position lies outside `box`, keeping the order of the others; appends what it removed to
// `removed` (time `t`). A non-finite particle and a wall, dummy or paddle particle outside
// the box stay, so that the run's state check still stops on them. Ghosts are dropped when
// anything goes (their send lists index owned slots); the next step rebuilds them.
std::size_t remove_escaped_fluid(Particles &p, const DomainBox &box, double t, std::vector<EscapedParticle> &removed);

// Collective. Every rank's `local` removals of this step, gathered on every rank and sorted
// by id, so that the order does not depend on which rank owned them.
PetscErrorCode gather_escaped(MPI_Comm comm, const std::vector<EscapedParticle> &local,
                              std::vector<EscapedParticle> &all);

}  // namespace mpsflume
