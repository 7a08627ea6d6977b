// How a run that has gone wrong stops. A failure found in a step (non-finite values, a particle
// out of the domain, a diverged Poisson solve, a collapsed time step) is reported with the
// step, the time, the rank and the particle that shows it, the state is written for inspection,
// and every rank returns the same error, so that all leave the time loop together and finalize
// cleanly (no MPI_Abort, no rank left waiting in a collective). Outputs and checkpoints written
// before are never touched.

#include <cmath>
#include <filesystem>
#include <limits>

#include "io/hdf5_particles.hpp"
#include "simulation.hpp"

namespace mpsflume {

namespace fs = std::filesystem;

PetscErrorCode Simulation::stop_with_diagnostic(PetscErrorCode code, const std::string &cause, std::int64_t local,
                                                PetscInt step, double t) {
  PetscFunctionBeginUser;
  int reporting = local >= 0 ? rank_ : size_, first = size_;
  PetscCallMPI(MPI_Allreduce(&reporting, &first, 1, MPI_INT, MPI_MIN, comm_));
  if (local >= 0) {
    const std::size_t i = static_cast<std::size_t>(local);
    // The cause's headline; its details and advice follow once, in the error itself.
    const std::string headline = cause.substr(0, cause.find_first_of(":;("));
    PetscCall(PetscSynchronizedFPrintf(comm_, PETSC_STDERR,
                                       "[rank %d] step %" PetscInt_FMT
                                       ", t = %.9g s: particle id %lld (kind %d) at (%g, %g) m, velocity (%g, %g) m/s, "
                                       "pressure %g Pa, number density %g n0: %s\n",
                                       rank_, step, t, (long long)p_.id[i], (int)p_.kind[i], p_.x[i], p_.y[i], p_.u[i],
                                       p_.v[i], p_.p[i], c_.n0_density > 0 ? p_.n[i] / c_.n0_density : 0.0,
                                       headline.c_str()));
  }
  PetscCall(PetscSynchronizedFlush(comm_, PETSC_STDERR));
  // The rows of the series so far are complete and readable whatever happens next.
  step_log_.flush();
  for (const auto &m : monitors_)
    for (const MonitorSeries &series : m->series()) series.table->flush();
  const std::string diag = (fs::path(out_.output_dir) / "diagnostic_final.h5").string();
  // A failure to write the diagnostic is reported by the error handler; the run's own cause
  // is still the error it ends with.
  const PetscErrorCode written = write_particles_h5(comm_, diag, p_, t_, step_, dt_, options_text_);
  char where[64] = "";
  if (first < size_) PetscCall(PetscSNPrintf(where, sizeof where, " on rank %d", first));
  SETERRQ(comm_, code, "%s at step %" PetscInt_FMT " (t = %.9g s)%s; %s", cause.c_str(), step, t, where,
          written ? "writing the state to diagnostic_final.h5 failed as well"
                  : ("the state was written to " + diag + " for inspection").c_str());
}

PetscErrorCode Simulation::stop_at_extreme(PetscErrorCode code, const std::string &cause,
                                           const std::function<double(std::size_t)> &score, PetscInt step, double t) {
  PetscFunctionBeginUser;
  struct {
    double value;
    int rank;
  } mine = {-std::numeric_limits<double>::infinity(), rank_}, best = mine;
  std::int64_t local = -1;
  for (std::size_t i = 0; i < p_.n_owned; ++i) {
    const double s = score(i);
    if (s > mine.value || (std::isnan(s) && local < 0)) {
      mine.value = std::isnan(s) ? std::numeric_limits<double>::max() : s;
      local = static_cast<std::int64_t>(i);
    }
  }
  PetscCallMPI(MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_));
  PetscCall(stop_with_diagnostic(code, cause, best.rank == rank_ ? local : -1, step, t));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
