// Halo exchange against a one-rank reference. Rank 0 first runs everything on
// MPI_COMM_SELF (one rank: no ghosts, every neighbour is owned), then all ranks run the same
// steps on MPI_COMM_WORLD (4 ranks) through Decomposition, and rank 0 compares particle by
// particle, matched by global id.
//
// The case is the tank of water at rest (tank_case), every position perturbed by up to
// +-0.2 d0 with a hash of the particle's id (a fixed seed that does not depend on which rank
// holds the particle), so it is not a lattice. Three rounds, each on a new layout:
//   0  partition() of the initial particles (METIS, block side one halo radius);
//   1  the fluid swirled by up to 1.5 d0 and migrate() (particles cross rank boundaries);
//   2  another swirl and a new Decomposition with 2-cell blocks, partition(): every
//      particle may change owner (the all-to-all migration path).
// In each round, as in Simulation::step(): build_ghosts(), the neighbour list at these
// positions, then an "explicit stage" that moves every owned particle by up to 0.1 d0 and
// gives it a velocity, with the ghosts left stale until update_ghosts(position, velocity);
// the field phi = x^2 + 3 x y + sin(y) is set on owned particles only (in the pressure
// array) and reaches the ghosts only through update_ghosts(pressure). Then, for every owned
// particle: number density (re_density), Laplacian of phi (re_laplacian), gradient of phi
// and divergence of u.
//
// Checked in each round:
//  - ids: every particle owned exactly once over the 4 ranks (migration complete, no
//    duplicates);
//  - neighbours: each owned particle's neighbour list, as a sequence of ids, equals the
//    one-rank list (so the ghost set is complete within the search radius, and the order is
//    the same: cells in a fixed order, within a cell by id);
//  - values: n, Laplacian, gradient and divergence BITWISE equal to the one-rank values.
//    Bitwise, not to a tolerance: the inputs are the same doubles (ghost values are copies),
//    the neighbours come in the same order, so every floating-point sum is the same sequence
//    of operations;
//  - ghosts: after update_ghosts(all fields), every ghost on every rank holds bit for bit
//    the owner's position, velocity, pressure, number density, free-surface flag, Poisson
//    row and permeable flag.
//
// The test can fail, and each check catches a different fault:
//  - a skipped refresh (run with -skip_refresh position or pressure, as the tests
//    halo_check_detects_a_skipped_*_refresh do, or delete an update_ghosts call below)
//    leaves the ghosts with the values of before the explicit stage: about 900 of the 2632
//    particles per round then differ in n or the Laplacian, and every ghost is stale. With
//    -expect_mismatch the exit status is inverted: 0 only when a mismatch was found.
//  - a halo 10% too narrow (tried by hand: `h = 0.9 * halo_radius_` in
//    Decomposition::build_ghosts) drops ghosts in the outer skin of the search radius: 5 to
//    34 neighbour lists per round differ as sets, while the values differ for at most one
//    particle (the skin lies beyond re, where the weight is 0), so the neighbour-set check
//    is what catches an incomplete halo.
//
// Run as: mpiexec -n 4 halo_check [-skip_refresh none|position|pressure] [-expect_mismatch]

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "cases/tank_case.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"
#include "parallel/decomposition.hpp"

namespace {

using namespace mpsflume;

constexpr int kRounds = 3;

// Uniform in [-0.5, 0.5) from (id, salt): splitmix64, so the same on every rank.
double hash_uniform(std::int64_t id, std::uint64_t salt) {
  std::uint64_t z =
      static_cast<std::uint64_t>(id) * 0x9e3779b97f4a7c15ULL + salt * 0xbf58476d1ce4e5b9ULL + 0x1234567ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
}

double phi_of(double x, double y) {
  return x * x + 3.0 * x * y + std::sin(y);
}

struct Result {
  std::int64_t id;
  double n, lap, gx, gy, div;
  std::int64_t n_nbr;
};

struct Gathered {
  std::vector<Result> results;                        // sorted by id
  std::vector<std::vector<std::int64_t>> neighbours;  // same order: neighbour ids in list order
};

// What a ghost must hold after update_ghosts(kGhostAll): its owner's values.
struct GhostState {
  std::int64_t id;
  double x, y, u, v, p, n;
  PetscInt row;
  std::uint8_t free_surface, permeable;
};

GhostState state_of(const Particles &p, std::size_t i) {
  return {p.id[i], p.x[i], p.y[i], p.u[i], p.v[i], p.p[i], p.n[i], p.row[i], p.free_surface[i], p.permeable[i]};
}

bool same_state(const GhostState &a, const GhostState &b) {
  return a.id == b.id && std::memcmp(&a.x, &b.x, 6 * sizeof(double)) == 0 && a.row == b.row &&
         a.free_surface == b.free_surface && a.permeable == b.permeable;
}

template <class T>
PetscErrorCode gatherv_bytes(MPI_Comm comm, const std::vector<T> &mine, std::vector<T> &all, bool to_all) {
  PetscFunctionBeginUser;
  int rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const int bytes = static_cast<int>(mine.size() * sizeof(T));
  std::vector<int> counts(size), offsets(size, 0);
  PetscCallMPI(MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
  int total = 0;
  for (int r = 0; r < size; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  all.resize(to_all || rank == 0 ? total / sizeof(T) : 0);
  if (to_all)
    PetscCallMPI(
        MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, comm));
  else
    PetscCallMPI(
        MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, comm));
  PetscFunctionReturn(0);
}

// Collective on comm: the owned results and neighbour-id lists of all ranks, on rank 0.
PetscErrorCode gather_results(MPI_Comm comm, const Particles &p, const NeighborList &list, const std::vector<double> &n,
                              const std::vector<double> &lap, const std::vector<double> &gx,
                              const std::vector<double> &gy, const std::vector<double> &div, Gathered &out) {
  PetscFunctionBeginUser;
  std::vector<Result> mine;
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    mine.push_back({p.id[i], n[i], lap[i], gx[i], gy[i], div[i], list.offset[i + 1] - list.offset[i]});
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) ids.push_back(p.id[list.nbr[k]]);
  }
  std::vector<Result> all;
  std::vector<std::int64_t> all_ids;
  PetscCall(gatherv_bytes(comm, mine, all, false));
  PetscCall(gatherv_bytes(comm, ids, all_ids, false));
  std::vector<std::int64_t> start(all.size() + 1, 0);
  for (std::size_t k = 0; k < all.size(); ++k) start[k + 1] = start[k] + all[k].n_nbr;
  std::vector<std::size_t> order(all.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&all](std::size_t a, std::size_t b) { return all[a].id < all[b].id; });
  out.results.clear();
  out.neighbours.clear();
  for (const std::size_t k : order) {
    out.results.push_back(all[k]);
    out.neighbours.emplace_back(all_ids.begin() + start[k], all_ids.begin() + start[k + 1]);
  }
  PetscFunctionReturn(0);
}

// Collective on comm: how many ghosts on all ranks differ from their owner's values.
PetscErrorCode count_stale_ghosts(MPI_Comm comm, const Particles &p, std::int64_t *stale, std::int64_t *ghosts) {
  PetscFunctionBeginUser;
  std::vector<GhostState> mine, all;
  for (std::size_t i = 0; i < p.n_owned; ++i) mine.push_back(state_of(p, i));
  PetscCall(gatherv_bytes(comm, mine, all, true));
  std::map<std::int64_t, std::size_t> where;
  for (std::size_t k = 0; k < all.size(); ++k) where[all[k].id] = k;
  std::int64_t local[2] = {0, static_cast<std::int64_t>(p.n_ghost)}, global[2] = {0, 0};
  for (std::size_t i = p.n_owned; i < p.size(); ++i) {
    const auto it = where.find(p.id[i]);
    if (it == where.end() || !same_state(all[it->second], state_of(p, i))) ++local[0];
  }
  PetscCallMPI(MPI_Allreduce(local, global, 2, MPI_INT64_T, MPI_SUM, comm));
  *stale = global[0];
  *ghosts = global[1];
  PetscFunctionReturn(0);
}

// Collective on comm. Runs the three rounds; on rank 0 of comm, `rounds` holds the results.
PetscErrorCode run_rounds(MPI_Comm comm, const std::string &skip, std::vector<Gathered> &rounds,
                          std::vector<std::int64_t> &stale_ghosts, std::vector<std::int64_t> &ghost_counts) {
  PetscFunctionBeginUser;
  int rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  MpsParams mps;
  mps.d0 = 0.01;
  TankParams tank;
  tank.tank_width = 0.5;
  tank.tank_height = 0.5;
  tank.water_depth = 0.4;
  WallParams walls;
  walls.dummy_rows = static_cast<PetscInt>(std::ceil(mps.re_density));
  Particles p;
  CaseGeometry geometry;
  PetscCall(build_tank_case(comm, tank, walls, mps, false, p, geometry));
  const double d0 = mps.d0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.x[i] += 0.4 * d0 * hash_uniform(p.id[i], 1);
    p.y[i] += 0.4 * d0 * hash_uniform(p.id[i], 2);
  }
  const MpsConstants c = make_mps_constants(mps);
  const double radius = (std::max(mps.re_density, mps.re_laplacian) + mps.neighbor_skin) * d0;

  DecompositionParams dparams;
  Decomposition decomp;
  PetscCall(decomp.setup(comm, dparams, geometry.box, radius));
  PetscCall(decomp.partition(p));

  NeighborGrid grid;
  NeighborList list;
  rounds.assign(kRounds, {});
  stale_ghosts.assign(kRounds, 0);
  ghost_counts.assign(kRounds, 0);
  for (int round = 0; round < kRounds; ++round) {
    if (round > 0) {
      // Swirl the fluid by up to 1.5 d0: particles cross block and rank boundaries.
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        if (!is_fluid(p.kind[i])) continue;
        const double x = p.x[i], y = p.y[i];
        p.x[i] = x + 1.5 * d0 * std::sin(2.0 * M_PI * y / 0.4 + round);
        p.y[i] = y + 1.5 * d0 * std::cos(2.0 * M_PI * x / 0.5 + round);
      }
      if (round == 1) {
        PetscCall(decomp.migrate(p));
      } else {
        dparams.block_cells = 2;
        PetscCall(decomp.setup(comm, dparams, geometry.box, radius));
        PetscCall(decomp.partition(p));
      }
    }
    if (rank == 0 && size > 1)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "round %d: %lld particles changed rank, %zu neighbour rank(s) of rank 0\n",
                            round, static_cast<long long>(decomp.stats().moved_global),
                            decomp.neighbor_ranks().size()));
    PetscCall(decomp.build_ghosts(p));
    grid.build(p, geometry.box.xmin, geometry.box.ymin, radius, list);

    // Explicit stage: owned particles move by up to 0.1 d0 (under half the 0.5 d0 skin, as
    // the time step guarantees) and get a velocity; the ghosts are stale until refreshed.
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      p.x[i] += 0.2 * d0 * hash_uniform(p.id[i], 10 + round);
      p.y[i] += 0.2 * d0 * hash_uniform(p.id[i], 20 + round);
      p.u[i] = std::sin(7.0 * p.x[i]) + 0.1 * hash_uniform(p.id[i], 30 + round);
      p.v[i] = std::cos(5.0 * p.y[i]);
    }
    if (skip != "position") PetscCall(decomp.update_ghosts(p, kGhostPosition | kGhostVelocity));
    for (std::size_t i = 0; i < p.n_owned; ++i) p.p[i] = phi_of(p.x[i], p.y[i]);
    if (skip != "pressure") PetscCall(decomp.update_ghosts(p, kGhostPressure));

    std::vector<double> n(p.size(), 0.0), lap(p.n_owned), gx(p.n_owned), gy(p.n_owned), div(p.n_owned);
    compute_number_density(p, list, c.re_density, n);
    compute_laplacian(p, list, p.p.data(), c, lap.data());
    compute_pressure_gradient(p, list, p.p.data(), c, GradientForm::kPlain, gx.data(), gy.data());
    compute_divergence(p, list, c, div.data());
    PetscCall(gather_results(comm, p, list, n, lap, gx, gy, div, rounds[round]));

    // The remaining per-step fields, set on owned particles from their ids, then every ghost
    // field refreshed at once and compared with its owner.
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      p.n[i] = n[i];
      p.free_surface[i] = static_cast<std::uint8_t>(p.id[i] % 3 == 0);
      p.permeable[i] = static_cast<std::uint8_t>(p.id[i] % 5 == 1);
      p.row[i] = static_cast<PetscInt>(7 * p.id[i] + round);
    }
    unsigned fields = kGhostAll;
    if (skip == "position") fields &= ~(kGhostPosition | kGhostVelocity);
    if (skip == "pressure") fields &= ~kGhostPressure;
    PetscCall(decomp.update_ghosts(p, fields));
    PetscCall(count_stale_ghosts(comm, p, &stale_ghosts[round], &ghost_counts[round]));
  }
  PetscFunctionReturn(0);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

double rel_diff(double a, double b) {
  const double scale = std::max({std::fabs(a), std::fabs(b), 1e-300});
  return std::fabs(a - b) / scale;
}

// Returns the number of failed checks (rank 0).
int compare(const std::vector<Gathered> &ref, const std::vector<Gathered> &par, const std::vector<std::int64_t> &stale,
            const std::vector<std::int64_t> &ghosts, int size) {
  int failures = 0;
  const auto check = [&failures](bool ok, const std::string &what) {
    std::printf("%s %s\n", ok ? "PASS" : "FAIL", what.c_str());
    if (!ok) ++failures;
  };
  char line[512];
  for (int round = 0; round < kRounds; ++round) {
    const std::vector<Result> &a = ref[round].results, &b = par[round].results;
    bool ids_ok = a.size() == b.size();
    for (std::size_t k = 1; ids_ok && k < b.size(); ++k) ids_ok = b[k].id != b[k - 1].id;
    for (std::size_t k = 0; ids_ok && k < b.size(); ++k) ids_ok = a[k].id == b[k].id;
    std::snprintf(line, sizeof line, "round %d: %zu particles owned once each over %d ranks (1 rank: %zu)", round,
                  b.size(), size, a.size());
    check(ids_ok, line);
    if (!ids_ok) continue;
    std::size_t set_differs = 0, order_differs = 0, value_differs = 0;
    std::int64_t pairs = 0;
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::vector<std::int64_t> &na = ref[round].neighbours[k], &nb = par[round].neighbours[k];
      pairs += static_cast<std::int64_t>(na.size());
      if (na != nb) {
        std::vector<std::int64_t> sa = na, sb = nb;
        std::sort(sa.begin(), sa.end());
        std::sort(sb.begin(), sb.end());
        ++(sa == sb ? order_differs : set_differs);
      }
      const double va[] = {a[k].n, a[k].lap, a[k].gx, a[k].gy, a[k].div};
      const double vb[] = {b[k].n, b[k].lap, b[k].gx, b[k].gy, b[k].div};
      bool same = true;
      for (int f = 0; f < 5; ++f) {
        same = same && same_bits(va[f], vb[f]);
        worst = std::max(worst, rel_diff(va[f], vb[f]));
      }
      if (!same) ++value_differs;
    }
    std::snprintf(
        line, sizeof line,
        "round %d: neighbour lists (%lld pairs) equal by id, in the same order: %zu differ as sets, %zu only in "
        "order",
        round, static_cast<long long>(pairs), set_differs, order_differs);
    check(set_differs == 0 && order_differs == 0, line);
    std::snprintf(line, sizeof line,
                  "round %d: n, Laplacian, gradient, divergence bitwise equal to 1 rank: %zu particles differ (largest "
                  "relative difference %.3e)",
                  round, value_differs, worst);
    check(value_differs == 0, line);
    std::snprintf(line, sizeof line, "round %d: all %lld ghosts hold their owner's fields bit for bit (%lld stale)",
                  round, static_cast<long long>(ghosts[round]), static_cast<long long>(stale[round]));
    check(stale[round] == 0 && ghosts[round] > 0, line);
  }
  std::fflush(stdout);
  return failures;
}

PetscErrorCode run(const std::string &skip, int *failures) {
  PetscFunctionBeginUser;
  int rank, size;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCheck(size > 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "run this test on several ranks (4), not %d", size);
  std::vector<Gathered> ref, par;
  std::vector<std::int64_t> stale, ghosts, stale_ref, ghosts_ref;
  if (rank == 0) PetscCall(run_rounds(PETSC_COMM_SELF, skip, ref, stale_ref, ghosts_ref));
  PetscCall(run_rounds(PETSC_COMM_WORLD, skip, par, stale, ghosts));
  if (rank == 0) *failures += compare(ref, par, stale, ghosts, size);
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) return 1;
  char skip[32] = "none";
  PetscBool expect_mismatch = PETSC_FALSE;
  if (PetscOptionsGetString(nullptr, nullptr, "-skip_refresh", skip, sizeof skip, nullptr) != 0) return 1;
  if (PetscOptionsGetBool(nullptr, nullptr, "-expect_mismatch", &expect_mismatch, nullptr) != 0) return 1;
  int failures = 0, total = 0, errors = 0, total_errors = 0, rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  const PetscErrorCode ierr = run(skip, &failures);
  errors = ierr ? 1 : 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(&errors, &total_errors, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  if (PetscFinalize() != 0) return 1;
  if (total_errors > 0) return 1;
  if (expect_mismatch) {
    if (rank == 0)
      std::printf(total > 0 ? "the skipped refresh (%s) was detected\n" : "the skipped refresh (%s) went unnoticed\n",
                  skip);
    return total > 0 ? 0 : 1;
  }
  return total == 0 ? 0 : 1;
}
