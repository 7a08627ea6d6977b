#include "boundary/escaped_particles.hpp"

#include <algorithm>
#include <cmath>

namespace mpsflume {

std::size_t remove_escaped_fluid(Particles &p, const DomainBox &box, double t, std::vector<EscapedParticle> &removed) {
  const auto escaped = [&](std::size_t i) {
    return is_fluid(p.kind[i]) && std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.u[i]) &&
           std::isfinite(p.v[i]) && std::isfinite(p.p[i]) && !box.contains(p.x[i], p.y[i]);
  };
  std::size_t first = 0;
  while (first < p.n_owned && !escaped(first)) ++first;
  if (first == p.n_owned) return 0;
  p.clear_ghosts();
  std::size_t kept = first, count = 0;
  for (std::size_t i = first; i < p.n_owned; ++i) {
    if (escaped(i)) {
      removed.push_back({t, p.id[i], p.x[i], p.y[i]});
      ++count;
      continue;
    }
    p.copy_entry(i, kept++);
  }
  p.n_owned = kept;
  p.resize(kept);
  return count;
}

PetscErrorCode gather_escaped(MPI_Comm comm, const std::vector<EscapedParticle> &local,
                              std::vector<EscapedParticle> &all) {
  PetscFunctionBeginUser;
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const int bytes = static_cast<int>(local.size() * sizeof(EscapedParticle));
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size), 0);
  PetscCallMPI(MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += counts[r];
  }
  all.resize(static_cast<std::size_t>(total) / sizeof(EscapedParticle));
  if (total > 0)
    PetscCallMPI(
        MPI_Allgatherv(local.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, comm));
  std::sort(all.begin(), all.end(), [](const EscapedParticle &a, const EscapedParticle &b) { return a.id < b.id; });
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
