#include "solver/ppe_matrix.hpp"

#include <algorithm>

namespace mpsflume {

PetscErrorCode number_ppe_rows(MPI_Comm comm, Particles &p, RowNumbering &rows) {
  PetscFunctionBeginUser;
  PetscInt local = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) local += has_pressure(p.kind[i]) ? 1 : 0;
  PetscInt offset = 0;
  PetscCallMPI(MPI_Exscan(&local, &offset, 1, MPIU_INT, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  PetscInt total = 0;
  PetscCallMPI(MPI_Allreduce(&local, &total, 1, MPIU_INT, MPI_SUM, comm));
  PetscInt next = offset;
  for (std::size_t i = 0; i < p.n_owned; ++i) p.row[i] = has_pressure(p.kind[i]) ? next++ : -1;
  rows.n_rows = local;
  rows.offset = offset;
  rows.n_rows_global = total;
  PetscFunctionReturn(0);
}

PetscErrorCode assemble_ppe(MPI_Comm comm, const Particles &p, const NeighborList &list, const MpsConstants &c,
                            const RowNumbering &rows, const PpeCoefficients &k, Mat *A, Vec *b,
                            PpeAssemblyBuffers *buffers) {
  PetscFunctionBeginUser;
  const double coef = c.laplacian_coefficient();
  const double re = c.re_laplacian;
  // Dirichlet rows get a diagonal of the size of an interior one so the spectrum the
  // Krylov solver sees is not stretched by them.
  const double dirichlet_diag = coef * c.n0_laplacian;
  const double source_scale = k.relaxation * k.density / (k.dt * k.dt) / c.n0_density;
  // Artificial compressibility keeps every row strictly dominant, so a water body cut
  // off from any free surface (a closed pocket) still has a solvable system.
  const double diag_shift = k.density * k.compressibility / (k.dt * k.dt);

  PpeAssemblyBuffers local;
  PpeAssemblyBuffers &buf = buffers ? *buffers : local;
  buf.row_start.resize(static_cast<std::size_t>(rows.n_rows) + 1);
  buf.cols.clear();
  buf.vals.clear();
  buf.row_start[0] = 0;

  if (*b) {
    // Creating a vector is collective: when any rank's row count changed, every rank
    // makes a new one, or the ranks would wait in different collectives.
    PetscInt n_local = -1;
    PetscCall(VecGetLocalSize(*b, &n_local));
    int changed = n_local != rows.n_rows ? 1 : 0, any = 0;
    PetscCallMPI(MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, comm));
    if (any) PetscCall(VecDestroy(b));
  }
  if (!*b) {
    PetscCall(VecCreate(comm, b));
    PetscCall(VecSetSizes(*b, rows.n_rows, PETSC_DETERMINE));
    PetscCall(VecSetFromOptions(*b));
  }
  PetscScalar *bb;
  PetscCall(VecGetArray(*b, &bb));

  // One pass: each row's entries in neighbour order (the diagonal sums in that fixed
  // order), then sorted by column as the row-compressed format wants.
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.row[i] < 0) continue;
    const PetscInt row = p.row[i];
    const PetscInt r = row - rows.offset;
    if (p.free_surface[i]) {
      buf.cols.push_back(row);
      buf.vals.push_back(dirichlet_diag);
      buf.row_start[r + 1] = static_cast<PetscInt>(buf.cols.size());
      bb[r] = 0.0;
      continue;
    }
    buf.row.clear();
    double diag = 0.0;
    const double xi = p.x[i], yi = p.y[i];
    for (std::int64_t m = list.offset[i]; m < list.offset[i + 1]; ++m) {
      const std::int32_t j = list.nbr[m];
      if (p.row[j] < 0) continue;  // dummy particles carry no pressure
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      const double w = weight_r2(rx * rx + ry * ry, re);
      if (w == 0.0) continue;
      diag += coef * w;
      if (p.free_surface[j]) continue;  // p_j = 0 is known: nothing moves to the right side
      buf.row.emplace_back(p.row[j], -coef * w);
    }
    buf.row.emplace_back(row, (diag > 0.0 ? diag : dirichlet_diag) + diag_shift);
    std::sort(buf.row.begin(), buf.row.end(),
              [](const std::pair<PetscInt, PetscScalar> &a, const std::pair<PetscInt, PetscScalar> &b2) {
                return a.first < b2.first;
              });
    for (const auto &e : buf.row) {
      buf.cols.push_back(e.first);
      buf.vals.push_back(e.second);
    }
    buf.row_start[r + 1] = static_cast<PetscInt>(buf.cols.size());
    if (k.divergence)
      bb[r] = -k.density / k.dt * k.divergence[i] + source_scale * (k.n_start[i] - c.n0_density);
    else
      bb[r] = source_scale * (p.n[i] - c.n0_density);
  }
  PetscCall(VecRestoreArray(*b, &bb));

  if (*A) PetscCall(MatDestroy(A));
  PetscCall(MatCreate(comm, A));
  PetscCall(MatSetSizes(*A, rows.n_rows, rows.n_rows, PETSC_DETERMINE, PETSC_DETERMINE));
  PetscCall(MatSetType(*A, MATAIJ));
  // Preallocates from the arrays (diagonal and off-diagonal blocks counted by PETSc),
  // inserts the sorted rows and assembles.
  PetscCall(MatSeqAIJSetPreallocationCSR(*A, buf.row_start.data(), buf.cols.data(), buf.vals.data()));
  PetscCall(MatMPIAIJSetPreallocationCSR(*A, buf.row_start.data(), buf.cols.data(), buf.vals.data()));
  PetscCall(MatSetOption(*A, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(*A, MAT_SPD, PETSC_TRUE));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
