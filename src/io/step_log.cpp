#include "io/step_log.hpp"

#include <cmath>
#include <filesystem>

namespace mpsflume {

PetscErrorCode StepLog::open(const std::string &dir, std::int64_t continue_at) {
  PetscFunctionBeginUser;
  const CsvNumber g6 = CsvNumber::general(6), g9 = CsvNumber::general(9), count = CsvNumber::integer();
  PetscCall(table_.open((std::filesystem::path(dir) / "step_log.csv").string(),
                        {{"step", count},
                         {"time", g9},
                         {"dt", g6},
                         {"ppe_iterations", count},
                         {"max_velocity", g6},
                         {"particles", count},
                         {"wall_time", CsvNumber::fixed(4)},
                         {"kinetic_energy", g9},
                         {"potential_energy", g9},
                         {"escaped", count}},
                        continue_at));
  PetscFunctionReturn(0);
}

PetscErrorCode StepLog::append(MPI_Comm comm, const Particles &p, const MpsParams &mps, const StepReport &r,
                               double wall_start) {
  PetscFunctionBeginUser;
  // Energies per metre width of the fluid (each particle carries rho d0^2 per metre); the
  // potential energy is measured from y = 0 (the tank floor, the flume's flat bed). Both are
  // sums over owned particles, so they differ between rank counts only in summation order.
  const double mass = mps.density * mps.d0 * mps.d0;
  double local[3] = {static_cast<double>(p.n_owned), 0.0, 0.0}, global[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    local[1] += 0.5 * mass * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
    local[2] += mass * mps.gravity * p.y[i];
  }
  PetscCallMPI(MPI_Reduce(local, global, 3, MPI_DOUBLE, MPI_SUM, 0, comm));
  int rank = 0;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    PetscCall(table_.append({static_cast<double>(r.step), r.t, r.dt, static_cast<double>(r.ppe_iterations), r.max_speed,
                             static_cast<double>(std::llround(global[0])), MPI_Wtime() - wall_start, global[1],
                             global[2], static_cast<double>(r.escaped)}));
    if (r.step % 100 == 0) table_.flush();
  }
  PetscFunctionReturn(0);
}

PetscErrorCode print_progress(MPI_Comm comm, const StepReport &r, double end_time, PetscInt log_interval,
                              double wall_start) {
  PetscFunctionBeginUser;
  if (r.step % log_interval != 0) PetscFunctionReturn(0);
  const double wall = MPI_Wtime() - wall_start;
  const double done = r.t / end_time;
  const double rate = wall > 0 ? r.step / wall : 0.0;
  const double eta = done > 0 ? wall * (1.0 - done) / done : 0.0;
  PetscCall(PetscPrintf(comm,
                        "  step %6" PetscInt_FMT
                        "  t = %.4f s (%5.1f%%)  dt = %.3e s  umax = %.3f m/s  PPE its %3" PetscInt_FMT
                        "  %.1f steps/s  ETA %.0f s\n",
                        r.step, r.t, 100.0 * done, r.dt, r.max_speed, r.ppe_iterations, rate, eta));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
