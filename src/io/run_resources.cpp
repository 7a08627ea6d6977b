#include "io/run_resources.hpp"

#include <utility>

#include <sys/resource.h>

#include "core/collective_status.hpp"

namespace mpsflume {

PetscErrorCode gather_run_resources(MPI_Comm comm, const Particles &p, const LogEvents &ev, RunSummary &s) {
  PetscFunctionBeginUser;
  std::int64_t by_kind_local[kNumKinds] = {0};
  for (std::size_t i = 0; i < p.n_owned; ++i) ++by_kind_local[p.kind[i]];
  PetscCallMPI(MPI_Reduce(by_kind_local, s.particles_by_kind, kNumKinds, MPI_INT64_T, MPI_SUM, 0, comm));
  const std::pair<const char *, PetscLogEvent> phases[] = {{"migrate", ev.migrate},
                                                           {"ghosts", ev.ghosts},
                                                           {"neighbor_search", ev.neighbors},
                                                           {"explicit", ev.explicit_stage},
                                                           {"number_density", ev.number_density},
                                                           {"assemble", ev.assemble},
                                                           {"ppe_setup", ev.ppe_setup},
                                                           {"ppe_solve", ev.ppe_solve},
                                                           {"correct", ev.correct},
                                                           {"output", ev.output},
                                                           {"rebalance", ev.balance}};
  for (const auto &[name, event] : phases) {
    double local = 0.0;
    for (PetscLogStage stage : {ev.stage_setup, ev.stage_loop, ev.stage_output}) {
      PetscEventPerfInfo info;
      PetscCall(PetscLogEventGetPerfInfo(stage, event, &info));
      local += info.time;
    }
    double global = 0.0;
    PetscCallMPI(MPI_Reduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, 0, comm));
    s.phase_seconds.emplace_back(name, global);
  }
  // Peak resident memory of each rank (Linux reports ru_maxrss in KiB), summed and max.
  struct rusage usage = {};
  getrusage(RUSAGE_SELF, &usage);
  const double rss_local = 1024.0 * static_cast<double>(usage.ru_maxrss);
  PetscCallMPI(MPI_Reduce(&rss_local, &s.peak_memory_sum, 1, MPI_DOUBLE, MPI_SUM, 0, comm));
  PetscCallMPI(MPI_Reduce(&rss_local, &s.peak_memory_max, 1, MPI_DOUBLE, MPI_MAX, 0, comm));
  PetscFunctionReturn(0);
}

PetscErrorCode write_run_summary_collective(MPI_Comm comm, const std::string &dir, const RunSummary &s) {
  PetscFunctionBeginUser;
  int rank = 0;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const PetscErrorCode written = rank == 0 ? write_run_summary(dir, s) : 0;
  int failed = -1;
  PetscCall(first_failed_rank(comm, written, &failed));
  PetscCheck(failed < 0, comm, PETSC_ERR_FILE_WRITE,
             "Writing summary.json in -output_dir %s failed (the reason is above); the run itself completed and "
             "its snapshots, checkpoints and CSV series are complete",
             dir.c_str());
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
