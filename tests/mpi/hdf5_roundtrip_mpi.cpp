// A particle file does not depend on the rank count that wrote it: written on 3 ranks with
// uneven counts, it is read back on 1 rank and on 2 (even slices), and on the 3 writers with
// each rank's own rows (the restart path). Every particle must come back exactly once with
// every field bit for bit, matched by id (values are chosen so that any conversion or
// reordering would show), and the /state group must come back unchanged.
// Run as: mpiexec -n 3 hdf5_roundtrip_mpi WORKDIR

#include <petscsys.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "io/hdf5_particles.hpp"

namespace {

using namespace mpsflume;

struct Row {
  std::int64_t id;
  double x, y, u, v, p, n;
  std::int32_t kind;
  std::uint8_t free_surface, permeable;
};

bool same_bits(const Row &a, const Row &b) {
  return a.id == b.id && std::memcmp(&a.x, &b.x, 6 * sizeof(double)) == 0 && a.kind == b.kind &&
         a.free_surface == b.free_surface && a.permeable == b.permeable;
}

std::size_t count_on(int rank) {
  return 4 + 5 * static_cast<std::size_t>(rank);
}

Particles make_particles(int rank) {
  Particles p;
  for (std::size_t i = 0; i < count_on(rank); ++i) {
    const double t = 10.0 * rank + static_cast<double>(i);
    // Ids above 2^32 and not in rank order, so a reader that lost the high bits or
    // assumed sorted ids would fail.
    const std::int64_t id = 7'000'000'000LL - 1000LL * rank + 3 * static_cast<std::int64_t>(i);
    p.push_back(1.0 / 3.0 + t, -1e-17 * t, std::sin(t), std::nextafter(t, -1.0), static_cast<std::int32_t>(i % 5), id);
    p.p[i] = 1e5 + std::cos(t);
    p.n[i] = 6.0 + 1.0 / (t + 7.0);
    p.free_surface[i] = static_cast<std::uint8_t>(i % 2);
    p.permeable[i] = static_cast<std::uint8_t>(i % 3 == 1);
  }
  if (rank == 1) {
    p.x[0] = -0.0;
    p.y[1] = std::numeric_limits<double>::denorm_min();
    std::uint64_t nan_bits = 0x7ff8000000001234ULL;  // quiet NaN with a payload
    std::memcpy(&p.p[2], &nan_bits, sizeof nan_bits);
  }
  return p;
}

std::vector<Row> rows_of(const Particles &p) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    rows.push_back(
        {p.id[i], p.x[i], p.y[i], p.u[i], p.v[i], p.p[i], p.n[i], p.kind[i], p.free_surface[i], p.permeable[i]});
  return rows;
}

// Collective on comm: every rank's rows on rank 0, sorted by id.
PetscErrorCode gather_rows(MPI_Comm comm, const std::vector<Row> &mine, std::vector<Row> &all) {
  PetscFunctionBeginUser;
  int rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  int bytes = static_cast<int>(mine.size() * sizeof(Row));
  std::vector<int> counts(size), offsets(size, 0);
  PetscCallMPI(MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm));
  int total = 0;
  for (int r = 0; r < size; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  all.resize(rank == 0 ? total / sizeof(Row) : 0);
  PetscCallMPI(MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, comm));
  std::sort(all.begin(), all.end(), [](const Row &a, const Row &b) { return a.id < b.id; });
  PetscFunctionReturn(0);
}

void check(bool ok, const char *what, int readers, int *failures) {
  std::printf("%s %s (read on %d rank(s))\n", ok ? "PASS" : "FAIL", what, readers);
  std::fflush(stdout);
  if (!ok) ++*failures;
}

PetscErrorCode run(const std::string &workdir, int *failures) {
  PetscFunctionBeginUser;
  const MPI_Comm world = PETSC_COMM_WORLD;
  int rank, size;
  PetscCallMPI(MPI_Comm_rank(world, &rank));
  PetscCallMPI(MPI_Comm_size(world, &size));
  PetscCheck(size == 3, world, PETSC_ERR_ARG_WRONG, "run this test on 3 ranks, not %d", size);
  long pid = rank == 0 ? static_cast<long>(getpid()) : 0;
  PetscCallMPI(MPI_Bcast(&pid, 1, MPI_LONG, 0, world));
  if (rank == 0) std::filesystem::create_directories(workdir);
  PetscCallMPI(MPI_Barrier(world));
  const std::string path = workdir + "/roundtrip_" + std::to_string(pid) + ".h5";

  const Particles mine = make_particles(rank);
  H5State state;
  state.reals = {{"time", 0.1 + 1e-17}, {"lowest", std::numeric_limits<double>::lowest()}};
  state.ints = {{"step", 1234567890123LL}, {"negative", -1}};
  state.strings = {{"names", "step_000000.h5\nstep_000020.h5\n"}};
  state.real_arrays = {{"empty", {}}, {"values", {1.0 / 3.0, -0.0, 1e300}}};
  state.int_arrays = {{"owners", {0, 2, 1, 1, 0}}};
  const std::string options = "-d0 0.01 -case dam_break";
  PetscCall(write_particles_h5(world, path, mine, 0.125, 42, 5e-4, options, &state));

  std::vector<Row> expected;
  for (int r = 0; r < size; ++r) {
    const std::vector<Row> rows = rows_of(make_particles(r));
    expected.insert(expected.end(), rows.begin(), rows.end());
  }
  std::sort(expected.begin(), expected.end(), [](const Row &a, const Row &b) { return a.id < b.id; });

  // Ranks {0} and {1, 2} read the same file at the same time, as two independent runs.
  MPI_Comm readers;
  PetscCallMPI(MPI_Comm_split(world, rank == 0 ? 0 : 1, rank, &readers));
  int n_readers, reader_rank;
  PetscCallMPI(MPI_Comm_size(readers, &n_readers));
  PetscCallMPI(MPI_Comm_rank(readers, &reader_rank));
  Particles q;
  H5Header header;
  PetscCall(read_particles_h5(readers, path, q, header));
  std::vector<Row> got;
  PetscCall(gather_rows(readers, rows_of(q), got));
  H5State read_state;
  PetscCall(read_state_h5(readers, path, read_state));
  if (reader_rank == 0) {
    bool same = got.size() == expected.size();
    for (std::size_t k = 0; same && k < got.size(); ++k) same = same_bits(got[k], expected[k]);
    check(same, "every particle back once, every field bitwise, matched by id", n_readers, failures);
    check(header.time == 0.125 && header.step == 42 && header.dt == 5e-4 && header.options == options &&
              header.n_global == static_cast<std::int64_t>(expected.size()),
          "header attributes and options text", n_readers, failures);
    bool state_same = read_state.ints == state.ints && read_state.strings == state.strings &&
                      read_state.int_arrays == state.int_arrays && read_state.reals.size() == state.reals.size() &&
                      read_state.real_arrays.size() == state.real_arrays.size();
    for (const auto &[name, v] : state.reals)
      state_same = state_same && std::memcmp(&v, &read_state.reals[name], sizeof v) == 0;
    for (const auto &[name, v] : state.real_arrays)
      state_same =
          state_same && read_state.real_arrays[name].size() == v.size() &&
          (v.empty() || std::memcmp(v.data(), read_state.real_arrays[name].data(), v.size() * sizeof(double)) == 0);
    check(state_same, "/state scalars, strings and arrays bitwise", n_readers, failures);
  }
  PetscCallMPI(MPI_Comm_free(&readers));

  // The writers again, each asking for its own rows: back in the order they were written.
  std::int64_t first = 0;
  for (int r = 0; r < rank; ++r) first += static_cast<std::int64_t>(count_on(r));
  PetscCall(read_particles_h5_rows(world, path, first, static_cast<std::int64_t>(count_on(rank)), q, header));
  const std::vector<Row> own = rows_of(q), wrote = rows_of(mine);
  bool same = own.size() == wrote.size();
  for (std::size_t k = 0; same && k < own.size(); ++k) same = same_bits(own[k], wrote[k]);
  int local_ok = same ? 1 : 0, all_ok = 0;
  PetscCallMPI(MPI_Allreduce(&local_ok, &all_ok, 1, MPI_INT, MPI_MIN, world));
  if (rank == 0) check(all_ok == 1, "each writer's own rows back in its own order", size, failures);
  if (rank == 0) std::remove(path.c_str());
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) return 1;
  int failures = 0, total = 0;
  const PetscErrorCode ierr = run(argc > 1 ? argv[1] : "/tmp", &failures);
  failures += ierr ? 1 : 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  if (PetscFinalize() != 0) return 1;
  return total == 0 ? 0 : 1;
}
