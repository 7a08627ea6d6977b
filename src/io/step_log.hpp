#pragma once
// What a run reports after every step: a row of step_log.csv (the step, its time step and
// Poisson iterations, the fastest fluid particle, the particle count, the wall clock, the
// fluid's energies and the particles removed as escaped water) and, every -log_interval
// steps, the progress line on stdout.

#include <cstdint>
#include <string>

#include <mpi.h>
#include <petscsys.h>

#include "core/csv_table.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"

namespace mpsflume {

// The step just taken, as the driver knows it.
struct StepReport {
  PetscInt step = 0;
  double t = 0.0, dt = 0.0;  // s: the time at the end of the step, and its length
  PetscInt ppe_iterations = 0;
  double max_speed = 0.0;  // m/s, the fastest fluid particle at the step's start
  std::int64_t escaped = 0;
};

class StepLog {
 public:
  // Rank 0 only: step_log.csv in `dir`, afresh (continue_at < 0) or continued at that size.
  PetscErrorCode open(const std::string &dir, std::int64_t continue_at);
  // Collective: the energies are summed over owned particles; rank 0 appends the row (the
  // other ranks' table is not open), its wall time since `wall_start` taken after the
  // reduction, and flushes every 100 steps.
  PetscErrorCode append(MPI_Comm comm, const Particles &p, const MpsParams &mps, const StepReport &r,
                        double wall_start);
  void flush() { table_.flush(); }
  std::int64_t bytes() { return table_.bytes(); }

 private:
  CsvTable table_;
};

// Collective (prints on rank 0): the progress line, every `log_interval` steps, with the
// rate and the time left from the wall clock since `wall_start`.
PetscErrorCode print_progress(MPI_Comm comm, const StepReport &r, double end_time, PetscInt log_interval,
                              double wall_start);

}  // namespace mpsflume
