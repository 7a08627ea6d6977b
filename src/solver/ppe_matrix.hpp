#pragma once
// The pressure Poisson equation (paper eq. 11) as a distributed PETSc matrix:
//   -<lap p>_i = (rho / dt^2) (n*_i - n0) / n0
// or another source (-ppe_source) and Laplacian (-laplacian).
// Rows are the owned particles that carry pressure; free-surface rows are Dirichlet
// (p = 0) and decoupled, so the matrix is symmetric positive definite.

#include <utility>
#include <vector>

#include <petscmat.h>

#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

struct RowNumbering {
  PetscInt n_rows = 0;  // rows owned by this rank
  PetscInt offset = 0;  // first global row of this rank
  PetscInt n_rows_global = 0;
};

// Collective. Numbers the owned particles with pressure contiguously per rank (offsets
// by MPI_Exscan) into p.row; ghost rows must then be refreshed from their owners.
PetscErrorCode number_ppe_rows(MPI_Comm comm, Particles &p, RowNumbering &rows);

struct PpeCoefficients {
  double density = 1000.0;     // rho (kg/m^3)
  double dt = 1e-3;            // s
  double relaxation = 1.0;     // gamma multiplying the standard source term
  double compressibility = 0;  // kappa (1/Pa): rho kappa / dt^2 on the diagonal
  // Per owned particle, the right-hand side of its row (solver/ppe_source.hpp); null for
  // the standard source gamma (rho / dt^2) (n* - n0)/n0 from p.n.
  const double *source = nullptr;
  // The Laplacian whose negative is the matrix. Both forms have pair coefficients that are
  // symmetric in i and j (a function of r_ij times one constant), so the matrix stays
  // symmetric positive definite either way.
  LaplacianForm laplacian = LaplacianForm::kStandard;
};

// Row-compressed arrays of one assembly, kept by the caller so that steps reuse their
// memory instead of allocating it again.
struct PpeAssemblyBuffers {
  std::vector<PetscInt> row_start, cols;
  std::vector<PetscScalar> vals;
  std::vector<double> weights;  // one row's pair weights
  std::vector<double> source;
  // hypre's storage: one row before it is split, the entries in other ranks' columns
  // (global columns, then their sorted set), and the last diagonal block's size, which
  // sizes the next one's arrays.
  std::vector<PetscInt> row_cols, offd_cols, col_map;
  std::vector<PetscScalar> row_vals, offd_vals;
  std::size_t diag_capacity = 0;
};

// Where the matrix lives: PETSc's AIJ (any preconditioner), or hypre's ParCSR (MATHYPRE),
// which hypre's preconditioners use in place instead of converting a copy.
enum class PpeMatrixStorage { kAij, kHypre };

// Collective. Builds A (sorted rows, exact preallocation, no off-process entries) and
// fills b. Needs p.row, p.free_surface and p.kind valid on ghosts. `A` is created or
// replaced. `buffers` may be null. Both storages hold the same entries.
PetscErrorCode assemble_ppe(MPI_Comm comm, const Particles &p, const NeighborList &list, const MpsConstants &c,
                            const RowNumbering &rows, const PpeCoefficients &k, Mat *A, Vec *b,
                            PpeAssemblyBuffers *buffers = nullptr, PpeMatrixStorage storage = PpeMatrixStorage::kAij);

}  // namespace mpsflume
