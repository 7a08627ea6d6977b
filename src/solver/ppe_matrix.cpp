#include "solver/ppe_matrix.hpp"

#include <algorithm>
#include <limits>

#include <_hypre_parcsr_mv.h>
#include <petscmathypre.h>

#include "solver/ppe_source.hpp"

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

namespace {

// hypre's ParCSR matrix built in place: per rank a diagonal block (this rank's columns,
// numbered locally, each row's diagonal entry first) and an off-diagonal block (other
// ranks' columns, numbered by their place in the sorted list col_map_offd), wrapped as a
// MATHYPRE that owns it. build_row(i, col, val, diagonal) writes particle i's off-diagonal
// entries sorted by global column, returns their count and sets the diagonal.
template <class BuildRow>
PetscErrorCode assemble_parcsr(MPI_Comm comm, const Particles &p, const NeighborList &list, const RowNumbering &rows,
                               BuildRow &build_row, PpeAssemblyBuffers &buf, Mat *A) {
  PetscFunctionBeginUser;
  const auto n = static_cast<std::size_t>(rows.n_rows);
  const PetscInt lo = rows.offset, hi = rows.offset + rows.n_rows;
  // The diagonal block's arrays start at the last assembly's size and grow by a quarter
  // when a step has more entries: one allocation a step in the usual case, no count pass.
  std::size_t capacity = std::max(buf.diag_capacity + buf.diag_capacity / 16, n);
  auto *diag_i = hypre_TAlloc(HYPRE_Int, n + 1, HYPRE_MEMORY_HOST);
  auto *diag_j = hypre_TAlloc(HYPRE_Int, capacity, HYPRE_MEMORY_HOST);
  auto *diag_a = hypre_TAlloc(HYPRE_Complex, capacity, HYPRE_MEMORY_HOST);
  auto *offd_i = hypre_TAlloc(HYPRE_Int, n + 1, HYPRE_MEMORY_HOST);
  buf.offd_cols.clear();
  buf.offd_vals.clear();
  diag_i[0] = 0;
  offd_i[0] = 0;
  std::size_t nd = 0, r = 0;
  const PetscInt *prow = p.row.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (prow[i] < 0) continue;
    const std::size_t room = static_cast<std::size_t>(list.offset[i + 1] - list.offset[i]) + 1;
    if (buf.row_cols.size() < room) {
      buf.row_cols.resize(room);
      buf.row_vals.resize(room);
    }
    const PetscInt *col = buf.row_cols.data();
    const PetscScalar *val = buf.row_vals.data();
    PetscScalar diagonal = 0.0;
    const std::size_t count = build_row(i, buf.row_cols.data(), buf.row_vals.data(), diagonal);
    if (nd + count + 1 > capacity) {
      capacity = std::max(capacity + capacity / 4, nd + count + 1);
      diag_j = hypre_TReAlloc(diag_j, HYPRE_Int, capacity, HYPRE_MEMORY_HOST);
      diag_a = hypre_TReAlloc(diag_a, HYPRE_Complex, capacity, HYPRE_MEMORY_HOST);
    }
    // hypre's layout: the diagonal first, then the row's other local columns in order.
    diag_j[nd] = static_cast<HYPRE_Int>(prow[i] - lo);
    diag_a[nd] = diagonal;
    ++nd;
    for (std::size_t e = 0; e < count; ++e) {
      const PetscInt cj = col[e];
      if (cj >= lo && cj < hi) {
        diag_j[nd] = static_cast<HYPRE_Int>(cj - lo);
        diag_a[nd] = val[e];
        ++nd;
      } else {
        buf.offd_cols.push_back(cj);
        buf.offd_vals.push_back(val[e]);
      }
    }
    ++r;
    diag_i[r] = static_cast<HYPRE_Int>(nd);
    offd_i[r] = static_cast<HYPRE_Int>(buf.offd_cols.size());
  }
  PetscCheck(r == n, comm, PETSC_ERR_PLIB, "PPE assembly built %zu rows of %zu", r, n);
  // hypre's row offsets are 32-bit here (a build without HYPRE_BIGINT).
  PetscCheck(nd <= static_cast<std::size_t>(std::numeric_limits<HYPRE_Int>::max()) &&
                 buf.offd_cols.size() <= static_cast<std::size_t>(std::numeric_limits<HYPRE_Int>::max()),
             PETSC_COMM_SELF, PETSC_ERR_SUP,
             "The Poisson matrix has %zu entries on one rank, more than hypre's 32-bit indices hold: run on more ranks",
             nd + buf.offd_cols.size());
  buf.diag_capacity = nd;
  // Other ranks' columns: numbered by their place in the sorted set of them.
  buf.col_map.assign(buf.offd_cols.begin(), buf.offd_cols.end());
  std::sort(buf.col_map.begin(), buf.col_map.end());
  buf.col_map.erase(std::unique(buf.col_map.begin(), buf.col_map.end()), buf.col_map.end());
  const std::size_t no = buf.offd_cols.size(), n_map = buf.col_map.size();
  auto *offd_j = hypre_TAlloc(HYPRE_Int, no, HYPRE_MEMORY_HOST);
  auto *offd_a = hypre_TAlloc(HYPRE_Complex, no, HYPRE_MEMORY_HOST);
  auto *col_map = hypre_TAlloc(HYPRE_BigInt, n_map, HYPRE_MEMORY_HOST);
  for (std::size_t e = 0; e < no; ++e) {
    offd_j[e] = static_cast<HYPRE_Int>(std::lower_bound(buf.col_map.begin(), buf.col_map.end(), buf.offd_cols[e]) -
                                       buf.col_map.begin());
    offd_a[e] = buf.offd_vals[e];
  }
  for (std::size_t m = 0; m < n_map; ++m) col_map[m] = static_cast<HYPRE_BigInt>(buf.col_map[m]);

  HYPRE_BigInt starts[2] = {static_cast<HYPRE_BigInt>(lo), static_cast<HYPRE_BigInt>(hi)};
  const auto n_global = static_cast<HYPRE_BigInt>(rows.n_rows_global);
  hypre_ParCSRMatrix *M =
      hypre_ParCSRMatrixCreate(comm, n_global, n_global, starts, starts, static_cast<HYPRE_Int>(n_map), 0, 0);
  PetscCheck(M, comm, PETSC_ERR_LIB, "hypre_ParCSRMatrixCreate failed");
  // The arrays are handed over (hypre frees them with the matrix), in place of what
  // hypre_ParCSRMatrixInitialize would allocate.
  hypre_CSRMatrix *diag = hypre_ParCSRMatrixDiag(M), *offd = hypre_ParCSRMatrixOffd(M);
  hypre_CSRMatrixI(diag) = diag_i;
  hypre_CSRMatrixJ(diag) = diag_j;
  hypre_CSRMatrixData(diag) = diag_a;
  hypre_CSRMatrixNumNonzeros(diag) = static_cast<HYPRE_Int>(nd);
  hypre_CSRMatrixMemoryLocation(diag) = HYPRE_MEMORY_HOST;
  hypre_CSRMatrixI(offd) = offd_i;
  hypre_CSRMatrixJ(offd) = offd_j;
  hypre_CSRMatrixData(offd) = offd_a;
  hypre_CSRMatrixNumNonzeros(offd) = static_cast<HYPRE_Int>(no);
  hypre_CSRMatrixMemoryLocation(offd) = HYPRE_MEMORY_HOST;
  hypre_ParCSRMatrixColMapOffd(M) = col_map;
  PetscCall(MatCreateFromParCSR(M, MATHYPRE, PETSC_OWN_POINTER, A));
  PetscFunctionReturn(0);
}

// The assembly for one Laplacian pair weight; assemble_ppe picks the weight once.
template <class PairWeight>
PetscErrorCode assemble_with(MPI_Comm comm, const Particles &p, const NeighborList &list, const MpsConstants &c,
                             const RowNumbering &rows, const PpeCoefficients &k, Mat *A, Vec *b,
                             PpeAssemblyBuffers &buf, PpeMatrixStorage storage, PairWeight weight) {
  PetscFunctionBeginUser;
  const LaplacianScale scale = laplacian_scale(c, k.laplacian);
  const double coef = scale.coefficient;
  // Dirichlet rows get a diagonal of the size of an interior one so the spectrum the
  // Krylov solver sees is not stretched by them.
  const double dirichlet_diag = coef * scale.full_weight;
  const double *source = k.source;
  if (!source) {
    buf.source.resize(p.n_owned);
    PpeSourceInputs in;
    in.density = k.density;
    in.dt = k.dt;
    in.relaxation = k.relaxation;
    in.n_star = p.n.data();
    compute_source_standard(p.n_owned, c, in, buf.source.data());
    source = buf.source.data();
  }
  // Artificial compressibility keeps every row strictly dominant, so a water body cut
  // off from any free surface (a closed pocket) still has a solvable system.
  const double diag_shift = k.density * k.compressibility / (k.dt * k.dt);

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

  // A row's weights first, for the whole neighbour range (a loop without branches), then
  // its off-diagonal entries in neighbour order (the diagonal sums in that fixed order),
  // sorted by column into col/val (room for the neighbours); returns their count, sets
  // the diagonal and fills bb[r]. Free-surface rows are Dirichlet: the diagonal alone.
  // The loops work on raw pointers and local sums: through the vectors' own pointers
  // every store of a value could alias the sum, which then lives in memory.
  const double *px = p.x.data(), *py = p.y.data();
  const PetscInt *prow = p.row.data();
  const auto *psurf = p.free_surface.data();
  const std::int32_t *nbr = list.nbr.data();
  auto build_row = [&](std::size_t i, PetscInt *__restrict col, PetscScalar *__restrict val,
                       PetscScalar &diagonal) -> std::size_t {
    const PetscInt row = prow[i];
    if (psurf[i]) {
      diagonal = dirichlet_diag;
      bb[row - rows.offset] = 0.0;
      return 0;
    }
    const std::int64_t m0 = list.offset[i], m1 = list.offset[i + 1];
    const auto len = static_cast<std::size_t>(m1 - m0);
    if (buf.weights.size() < 2 * len) buf.weights.resize(4 * len);
    // Gathered first, so that the weights (a square root and a division each) are
    // computed by a loop over contiguous arrays, which the compiler vectorises.
    double *__restrict w = buf.weights.data();
    double *__restrict r2 = w + len;
    const double xi = px[i], yi = py[i];
    for (std::size_t m = 0; m < len; ++m) {
      const std::int32_t j = nbr[m0 + m];
      const double rx = px[j] - xi, ry = py[j] - yi;
      r2[m] = rx * rx + ry * ry;
    }
    for (std::size_t m = 0; m < len; ++m) w[m] = weight(r2[m]);
    double diag = 0.0;
    std::size_t count = 0;
    for (std::size_t m = 0; m < len; ++m) {
      const std::int32_t j = nbr[m0 + m];
      const double wm = w[m];
      if (prow[j] < 0 || wm == 0.0) continue;  // dummy particles carry no pressure
      diag += coef * wm;
      if (psurf[j]) continue;  // p_j = 0 is known: nothing moves to the right side
      col[count] = prow[j];
      val[count] = -coef * wm;
      ++count;
    }
    diagonal = (diag > 0.0 ? diag : dirichlet_diag) + diag_shift;
    // Insertion sort: the columns of a row are distinct, so any sort gives the same row,
    // and this one is cheap on the nearly ordered rows that the cell-ordered particles make
    // (the diagonal, which would go to the middle, is placed by the caller).
    for (std::size_t a = 1; a < count; ++a) {
      const PetscInt c_a = col[a];
      const PetscScalar v_a = val[a];
      std::size_t b2 = a;
      for (; b2 > 0 && col[b2 - 1] > c_a; --b2) {
        col[b2] = col[b2 - 1];
        val[b2] = val[b2 - 1];
      }
      col[b2] = c_a;
      val[b2] = v_a;
    }
    bb[row - rows.offset] = source[i];
    return count;
  };

  if (*A) PetscCall(MatDestroy(A));
  if (storage == PpeMatrixStorage::kHypre) {
    // Straight into hypre's own format, which BoomerAMG then uses without a copy, and
    // without hypre's IJ interface: its row insertion searches each row for the column it
    // is given and its assembly then moves entries again, both more than a fifth of the
    // assembly. The layout is the one the IJ interface makes (test PpeMatrix.hypre_storage_
    // is_laid_out_as_hypre_ij_assembles_it), so results do not depend on the path.
    PetscCall(assemble_parcsr(comm, p, list, rows, build_row, buf, A));
    PetscCall(VecRestoreArray(*b, &bb));
  } else {
    // One pass over the pairs builds the rows in CSR arrays.
    buf.row_start.resize(static_cast<std::size_t>(rows.n_rows) + 1);
    buf.cols.clear();
    buf.vals.clear();
    buf.row_start[0] = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (prow[i] < 0) continue;
      const std::size_t start = buf.cols.size();
      const std::size_t room = static_cast<std::size_t>(list.offset[i + 1] - list.offset[i]) + 1;
      buf.cols.resize(start + room);
      buf.vals.resize(start + room);
      PetscInt *col = buf.cols.data() + start;
      PetscScalar *val = buf.vals.data() + start;
      PetscScalar diagonal = 0.0;
      const std::size_t count = build_row(i, col, val, diagonal);
      // The diagonal into its place among the sorted columns.
      const std::size_t at = static_cast<std::size_t>(std::upper_bound(col, col + count, prow[i]) - col);
      std::copy_backward(col + at, col + count, col + count + 1);
      std::copy_backward(val + at, val + count, val + count + 1);
      col[at] = prow[i];
      val[at] = diagonal;
      buf.cols.resize(start + count + 1);
      buf.vals.resize(start + count + 1);
      buf.row_start[prow[i] - rows.offset + 1] = static_cast<PetscInt>(buf.cols.size());
    }
    PetscCall(VecRestoreArray(*b, &bb));
    PetscCall(MatCreate(comm, A));
    PetscCall(MatSetSizes(*A, rows.n_rows, rows.n_rows, PETSC_DETERMINE, PETSC_DETERMINE));
    PetscCall(MatSetType(*A, MATAIJ));
    // Preallocates from the arrays (diagonal and off-diagonal blocks counted by PETSc),
    // inserts the sorted rows and assembles.
    PetscCall(MatSeqAIJSetPreallocationCSR(*A, buf.row_start.data(), buf.cols.data(), buf.vals.data()));
    PetscCall(MatMPIAIJSetPreallocationCSR(*A, buf.row_start.data(), buf.cols.data(), buf.vals.data()));
  }
  PetscCall(MatSetOption(*A, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(*A, MAT_SPD, PETSC_TRUE));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode assemble_ppe(MPI_Comm comm, const Particles &p, const NeighborList &list, const MpsConstants &c,
                            const RowNumbering &rows, const PpeCoefficients &k, Mat *A, Vec *b,
                            PpeAssemblyBuffers *buffers, PpeMatrixStorage storage) {
  PetscFunctionBeginUser;
  PpeAssemblyBuffers local;
  PpeAssemblyBuffers &buf = buffers ? *buffers : local;
  if (k.laplacian == LaplacianForm::kHigherOrder)
    PetscCall(assemble_with(comm, p, list, c, rows, k, A, b, buf, storage, HigherOrderLaplacianWeight{c.re_laplacian}));
  else
    PetscCall(assemble_with(comm, p, list, c, rows, k, A, b, buf, storage, StandardLaplacianWeight{c.re_laplacian}));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
