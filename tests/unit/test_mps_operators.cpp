// MPS operators on perfect and randomly perturbed lattices against exact values.
#include <_hypre_parcsr_mv.h>
#include <gtest/gtest.h>
#include <petscmathypre.h>

#include <cmath>
#include <random>
#include <vector>

#include "cases/tank_case.hpp"
#include "mps/kernels.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"
#include "solver/ppe_matrix.hpp"

using namespace mpsflume;

namespace {

constexpr double kD0 = 0.01;

// A square lattice of (2m+1)^2 fluid particles centred on the origin; particle 0 is the
// centre. `jitter` moves every particle but the centre by up to jitter*d0 per axis.
Particles make_lattice(int m, double jitter, unsigned seed = 7) {
  Particles p;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::int64_t id = 0;
  p.push_back(0.0, 0.0, 0.0, 0.0, kFluid, id++);
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b) {
      if (a == 0 && b == 0) continue;
      p.push_back(a * kD0 + jitter * kD0 * u(gen), b * kD0 + jitter * kD0 * u(gen), 0, 0, kFluid, id++);
    }
  return p;
}

MpsConstants constants_for(double re_density, double re_laplacian) {
  MpsParams params;
  params.d0 = kD0;
  params.re_density = re_density;
  params.re_laplacian = re_laplacian;
  return make_mps_constants(params);
}

NeighborList neighbors_of(const Particles &p, double radius) {
  NeighborGrid grid;
  NeighborList list;
  grid.build(p, -1.0, -1.0, radius, list);
  return list;
}

}  // namespace

// The published lattice sums (shared/reference/README.md) are reproduced both by the
// closed lattice sum and by summing over an actual particle lattice with the cell list.
TEST(Kernels, n0_and_lambda_match_published_lattice_sums) {
  const struct {
    double re, n0, lambda;
  } published[] = {{2.1, 6.539697, 1.388351}, {3.1, 18.976417, 2.448472}, {4.1, 37.699453, 3.843746}};
  for (const auto &ref : published) {
    const LatticeConstants c = lattice_constants(ref.re, 1.0);
    // The published values are rounded to 6 decimals.
    EXPECT_NEAR(c.n0, ref.n0, 1e-6) << "re = " << ref.re;
    EXPECT_NEAR(c.lambda, ref.lambda, 1e-6) << "re = " << ref.re;

    Particles p = make_lattice(6, 0.0);
    const NeighborList list = neighbors_of(p, ref.re * kD0 * 1.01);
    std::vector<double> n(p.n_owned);
    compute_number_density(p, list, ref.re * kD0, n);
    EXPECT_NEAR(n[0], c.n0, 1e-12 * c.n0) << "re = " << ref.re;
    double sum_w = 0, sum_wr2 = 0;
    for (auto k = list.offset[0]; k < list.offset[1]; ++k) {
      const int j = list.nbr[k];
      const double r2 = p.x[j] * p.x[j] + p.y[j] * p.y[j];
      const double w = weight_r2(r2, ref.re * kD0);
      sum_w += w;
      sum_wr2 += w * r2;
    }
    EXPECT_NEAR(sum_wr2 / sum_w / (kD0 * kD0), c.lambda, 1e-12);
  }
}

TEST(NeighborGrid, finds_exactly_the_pairs_within_the_radius) {
  Particles p = make_lattice(8, 0.3);
  const double radius = 3.3 * kD0;
  const NeighborList list = neighbors_of(p, radius);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    std::size_t brute = 0;
    for (std::size_t j = 0; j < p.n_owned; ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      if (j != i && dx * dx + dy * dy < radius * radius) ++brute;
    }
    ASSERT_EQ(static_cast<std::size_t>(list.offset[i + 1] - list.offset[i]), brute) << "particle " << i;
  }
}

// The short list must be the long list's pairs within its radius, in the long list's
// order: the short-radius operators' sums are then the same numbers bit for bit. A
// jittered lattice puts pairs on both sides of both radii.
TEST(NeighborGrid, near_list_is_the_long_lists_close_pairs_in_the_same_order) {
  Particles p = make_lattice(9, 0.3, 11);
  const double radius = 4.6 * kD0, near_radius = 2.6 * kD0;
  NeighborGrid grid;
  NeighborList list, near;
  grid.build(p, -1.0, -1.0, radius, list, near_radius, &near);
  ASSERT_EQ(near.offset.size(), list.offset.size());
  std::size_t total = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    std::vector<std::int32_t> expected;
    for (std::int64_t m = list.offset[i]; m < list.offset[i + 1]; ++m) {
      const std::int32_t j = list.nbr[m];
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      if (dx * dx + dy * dy < near_radius * near_radius) expected.push_back(j);
    }
    const std::vector<std::int32_t> got(near.nbr.begin() + near.offset[i], near.nbr.begin() + near.offset[i + 1]);
    ASSERT_EQ(got, expected) << "particle " << i;
    total += got.size();
  }
  EXPECT_GT(total, 10 * p.n_owned);  // a jittered lattice has about 20 pairs within 2.6 d0
  // Built again (the buffers reused, grown from the last size), the lists are the same.
  NeighborList list2, near2;
  grid.build(p, -1.0, -1.0, radius, list2, near_radius, &near2);
  grid.build(p, -1.0, -1.0, radius, list2, near_radius, &near2);
  EXPECT_EQ(list2.nbr, list.nbr);
  EXPECT_EQ(near2.nbr, near.nbr);
}

// The viscous term's two Laplacians in one pass are each field's own Laplacian, bit for bit.
TEST(Operators, laplacian_pair_equals_two_single_laplacians) {
  Particles p = make_lattice(8, 0.2, 5);
  const MpsConstants c = constants_for(2.1, 4.1);
  const NeighborList list = neighbors_of(p, 4.6 * kD0);
  std::vector<double> f(p.size()), g(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    f[i] = std::sin(40.0 * p.x[i]) + p.y[i];
    g[i] = p.x[i] * p.y[i] * 100.0;
  }
  for (LaplacianForm form : {LaplacianForm::kStandard, LaplacianForm::kHigherOrder}) {
    std::vector<double> lf(p.n_owned), lg(p.n_owned), pf(p.n_owned), pg(p.n_owned);
    compute_laplacian(p, list, f.data(), c, lf.data(), form);
    compute_laplacian(p, list, g.data(), c, lg.data(), form);
    compute_laplacian_pair(p, list, f.data(), g.data(), c, pf.data(), pg.data(), form);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      ASSERT_EQ(pf[i], lf[i]) << "particle " << i;
      ASSERT_EQ(pg[i], lg[i]) << "particle " << i;
    }
  }
}

// On a square lattice the sum of w r r^T / r^2 is (n0 / D0) I by symmetry, so the MPS
// gradient of a linear field is exact up to round-off.
TEST(Operators, gradient_of_linear_field_is_exact_on_lattice) {
  for (double re : {2.1, 3.1, 4.1}) {
    Particles p = make_lattice(6, 0.0);
    const MpsConstants c = constants_for(re, 4.1);
    const NeighborList list = neighbors_of(p, std::max(re, 4.1) * kD0 * 1.01);
    std::vector<double> phi(p.n_owned), gx(p.n_owned), gy(p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = 3.0 * p.x[i] - 2.0 * p.y[i] + 5.0;
    compute_pressure_gradient(p, list, phi.data(), c, GradientForm::kPlain, gx.data(), gy.data());
    EXPECT_NEAR(gx[0], 3.0, 1e-12 * 3.0) << "re = " << re;
    EXPECT_NEAR(gy[0], -2.0, 1e-12 * 3.0) << "re = " << re;
  }
}

// The local-minimum form subtracts a constant per particle: for a linear field that is
// the smallest neighbour value, which adds a repulsive (outward-pointing sum) part; on
// a symmetric lattice that part cancels, so the form is exact there too.
TEST(Operators, local_minimum_gradient_of_linear_field_is_exact_on_lattice) {
  Particles p = make_lattice(6, 0.0);
  const MpsConstants c = constants_for(2.1, 4.1);
  const NeighborList list = neighbors_of(p, 4.1 * kD0 * 1.01);
  std::vector<double> phi(p.n_owned), gx(p.n_owned), gy(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = 1000.0 * p.y[i] + 50.0;
  compute_pressure_gradient(p, list, phi.data(), c, GradientForm::kLocalMinimum, gx.data(), gy.data());
  EXPECT_NEAR(gx[0], 0.0, 1e-9);
  EXPECT_NEAR(gy[0], 1000.0, 1e-9 * 1000.0);
}

// lambda is defined so that the MPS Laplacian of |r|^2 (exact value 2 D0 = 4) and of
// x^2 (exact value 2) is exact on the lattice.
TEST(Operators, laplacian_of_quadratic_is_exact_on_lattice) {
  for (double re : {2.1, 3.1, 4.1}) {
    Particles p = make_lattice(7, 0.0);
    const MpsConstants c = constants_for(2.1, re);
    const NeighborList list = neighbors_of(p, re * kD0 * 1.01);
    std::vector<double> phi(p.n_owned), lap(p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = p.x[i] * p.x[i] + p.y[i] * p.y[i] + 0.3 * p.x[i];
    compute_laplacian(p, list, phi.data(), c, lap.data());
    EXPECT_NEAR(lap[0], 4.0, 1e-10) << "re = " << re;
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = p.x[i] * p.x[i];
    compute_laplacian(p, list, phi.data(), c, lap.data());
    EXPECT_NEAR(lap[0], 2.0, 1e-10) << "re = " << re;
  }
}

// MPS operators are not consistent on disordered particles: their error grows with the
// disorder. For positions perturbed by up to 5% of d0 (typical of a settled MPS fluid)
// the error averaged over many random lattices stays within 10%, and a single lattice
// within 25%; these bounds are loose enough for the method, tight enough to catch a
// wrong coefficient (a missing D0 is a 100% error, a wrong lambda tens of percent).
TEST(Operators, gradient_and_laplacian_stay_close_on_perturbed_lattice) {
  const MpsConstants c = constants_for(2.1, 4.1);
  double sum_grad_err = 0, sum_lap_err = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    Particles p = make_lattice(7, 0.05, 100 + t);
    const NeighborList list = neighbors_of(p, 4.1 * kD0 * 1.01);
    std::vector<double> phi(p.n_owned), gx(p.n_owned), gy(p.n_owned), lap(p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = 2.0 * p.x[i] + 1.0 * p.y[i];
    compute_pressure_gradient(p, list, phi.data(), c, GradientForm::kPlain, gx.data(), gy.data());
    const double grad_err = std::hypot(gx[0] - 2.0, gy[0] - 1.0) / std::hypot(2.0, 1.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = p.x[i] * p.x[i] + p.y[i] * p.y[i];
    compute_laplacian(p, list, phi.data(), c, lap.data());
    const double lap_err = std::abs(lap[0] - 4.0) / 4.0;
    EXPECT_LT(grad_err, 0.25);
    EXPECT_LT(lap_err, 0.25);
    sum_grad_err += grad_err;
    sum_lap_err += lap_err;
  }
  EXPECT_LT(sum_grad_err / trials, 0.10);
  EXPECT_LT(sum_lap_err / trials, 0.10);
}

namespace {

// Dense copy of a small sequential matrix.
std::vector<double> dense_copy(Mat A, PetscInt n) {
  std::vector<double> d(n * n, 0.0);
  for (PetscInt r = 0; r < n; ++r) {
    PetscInt nc;
    const PetscInt *cols;
    const PetscScalar *vals;
    MatGetRow(A, r, &nc, &cols, &vals);
    for (PetscInt k = 0; k < nc; ++k) d[r * n + cols[k]] = vals[k];
    MatRestoreRow(A, r, &nc, &cols, &vals);
  }
  return d;
}

// A small tank of water with its neighbour lists, surface flags and row numbers, ready
// for assembly.
struct SmallTank {
  Particles p;
  NeighborList list;
  MpsConstants c;
  RowNumbering rows;
  std::size_t n_surface = 0;
};

SmallTank make_small_tank() {
  SmallTank t;
  MpsParams mps;
  mps.d0 = 0.02;
  TankParams tank;
  tank.tank_width = 0.3;
  tank.tank_height = 0.3;
  tank.water_depth = 0.2;
  WallParams walls;
  walls.dummy_rows = 3;
  CaseGeometry geometry;
  EXPECT_EQ(build_tank_case(PETSC_COMM_SELF, tank, walls, mps, false, t.p, geometry), 0);
  t.c = make_mps_constants(mps);
  NeighborGrid grid;
  grid.build(t.p, geometry.box.xmin, geometry.box.ymin, 4.6 * mps.d0, t.list);
  compute_number_density(t.p, t.list, t.c.re_density, t.p.n);
  for (std::size_t i = 0; i < t.p.n_owned; ++i) {
    t.p.free_surface[i] = t.p.n[i] < mps.beta * t.c.n0_density;
    t.n_surface += t.p.free_surface[i] && has_pressure(t.p.kind[i]);
  }
  EXPECT_EQ(number_ppe_rows(PETSC_COMM_SELF, t.p, t.rows), 0);
  return t;
}

}  // namespace

// The Poisson matrix of a small tank of water is symmetric, and a Cholesky
// factorisation with only positive pivots proves it positive definite (it is minus
// the MPS Laplacian with Dirichlet free-surface rows).
TEST(PpeMatrix, is_symmetric_positive_definite_on_small_tank) {
  SmallTank t = make_small_tank();
  ASSERT_GT(t.n_surface, 0u);
  const Particles &p = t.p;
  const NeighborList &list = t.list;
  const MpsConstants &c = t.c;
  const RowNumbering &rows = t.rows;
  Mat A = nullptr;
  Vec b = nullptr;
  ASSERT_EQ(assemble_ppe(PETSC_COMM_SELF, p, list, c, rows, PpeCoefficients{}, &A, &b), 0);
  const PetscInt n = rows.n_rows_global;
  ASSERT_GT(n, 100);
  std::vector<double> d = dense_copy(A, n);
  double max_entry = 0;
  for (double v : d) max_entry = std::max(max_entry, std::abs(v));
  for (PetscInt r = 0; r < n; ++r)
    for (PetscInt s = 0; s < r; ++s) ASSERT_NEAR(d[r * n + s], d[s * n + r], 1e-14 * max_entry) << r << "," << s;
  // In-place Cholesky; every pivot must be positive.
  double min_pivot = 1e300;
  for (PetscInt k = 0; k < n; ++k) {
    double piv = d[k * n + k];
    for (PetscInt m = 0; m < k; ++m) piv -= d[k * n + m] * d[k * n + m];
    ASSERT_GT(piv, 0.0) << "row " << k;
    min_pivot = std::min(min_pivot, piv);
    const double l = std::sqrt(piv);
    d[k * n + k] = l;
    for (PetscInt r = k + 1; r < n; ++r) {
      double s = d[r * n + k];
      for (PetscInt m = 0; m < k; ++m) s -= d[r * n + m] * d[k * n + m];
      d[r * n + k] = s / l;
    }
  }
  EXPECT_GT(min_pivot, 0.0);
  MatDestroy(&A);
  VecDestroy(&b);
}

// The small tank's Poisson system assembled in both storages, from the same rows.
struct BothStorages {
  SmallTank t = make_small_tank();
  Mat aij = nullptr, hypre = nullptr;
  Vec b_aij = nullptr, b_hypre = nullptr;
  BothStorages() {
    PpeCoefficients k;
    k.dt = 2e-3;
    EXPECT_EQ(assemble_ppe(PETSC_COMM_SELF, t.p, t.list, t.c, t.rows, k, &aij, &b_aij, nullptr, PpeMatrixStorage::kAij),
              0);
    EXPECT_EQ(
        assemble_ppe(PETSC_COMM_SELF, t.p, t.list, t.c, t.rows, k, &hypre, &b_hypre, nullptr, PpeMatrixStorage::kHypre),
        0);
  }
  ~BothStorages() {
    MatDestroy(&aij);
    MatDestroy(&hypre);
    VecDestroy(&b_aij);
    VecDestroy(&b_hypre);
  }
};

// hypre's storage is built in place, not through hypre's IJ interface. BoomerAMG's
// smoothers and the products sum a row in the order it is stored, so the built matrix
// must be laid out exactly as the IJ interface lays out the same rows (diagonal first),
// or results would change at round-off level with the path: array for array against a
// matrix made the IJ way (preallocated, row by row, as PETSc's MatSetValues does it).
TEST(PpeMatrix, hypre_storage_is_laid_out_as_hypre_ij_assembles_it) {
  BothStorages m;
  ASSERT_FALSE(::testing::Test::HasFailure());
  Mat A = m.aij, H = m.hypre, R = nullptr;
  const PetscInt n = m.t.rows.n_rows_global;
  std::vector<PetscInt> d_nnz(static_cast<std::size_t>(n)), o_nnz(static_cast<std::size_t>(n), 0);
  for (PetscInt r = 0; r < n; ++r) {
    PetscInt nc = 0;
    ASSERT_EQ(MatGetRow(A, r, &nc, nullptr, nullptr), 0);
    d_nnz[static_cast<std::size_t>(r)] = nc;
    ASSERT_EQ(MatRestoreRow(A, r, &nc, nullptr, nullptr), 0);
  }
  ASSERT_EQ(MatCreate(PETSC_COMM_SELF, &R), 0);
  ASSERT_EQ(MatSetSizes(R, n, n, n, n), 0);
  ASSERT_EQ(MatSetType(R, MATHYPRE), 0);
  ASSERT_EQ(MatHYPRESetPreallocation(R, 0, d_nnz.data(), 0, o_nnz.data()), 0);
  ASSERT_EQ(MatSetOption(R, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE), 0);
  for (PetscInt r = 0; r < n; ++r) {
    PetscInt nc = 0;
    const PetscInt *cols = nullptr;
    const PetscScalar *vals = nullptr;
    ASSERT_EQ(MatGetRow(A, r, &nc, &cols, &vals), 0);
    ASSERT_EQ(MatSetValues(R, 1, &r, nc, cols, vals, INSERT_VALUES), 0);
    ASSERT_EQ(MatRestoreRow(A, r, &nc, &cols, &vals), 0);
  }
  ASSERT_EQ(MatAssemblyBegin(R, MAT_FINAL_ASSEMBLY), 0);
  ASSERT_EQ(MatAssemblyEnd(R, MAT_FINAL_ASSEMBLY), 0);
  hypre_ParCSRMatrix *built = nullptr, *ij = nullptr;
  ASSERT_EQ(MatHYPREGetParCSR(H, &built), 0);
  ASSERT_EQ(MatHYPREGetParCSR(R, &ij), 0);
  for (int block = 0; block < 2; ++block) {
    hypre_CSRMatrix *x = block ? hypre_ParCSRMatrixOffd(built) : hypre_ParCSRMatrixDiag(built);
    hypre_CSRMatrix *y = block ? hypre_ParCSRMatrixOffd(ij) : hypre_ParCSRMatrixDiag(ij);
    ASSERT_EQ(hypre_CSRMatrixNumRows(x), hypre_CSRMatrixNumRows(y)) << "block " << block;
    ASSERT_EQ(hypre_CSRMatrixNumCols(x), hypre_CSRMatrixNumCols(y)) << "block " << block;
    ASSERT_EQ(hypre_CSRMatrixNumNonzeros(x), hypre_CSRMatrixNumNonzeros(y)) << "block " << block;
    for (HYPRE_Int r = 0; r <= hypre_CSRMatrixNumRows(x); ++r)
      ASSERT_EQ(hypre_CSRMatrixI(x)[r], hypre_CSRMatrixI(y)[r]) << "block " << block << " row " << r;
    for (HYPRE_Int e = 0; e < hypre_CSRMatrixNumNonzeros(x); ++e) {
      ASSERT_EQ(hypre_CSRMatrixJ(x)[e], hypre_CSRMatrixJ(y)[e]) << "block " << block << " entry " << e;
      ASSERT_EQ(hypre_CSRMatrixData(x)[e], hypre_CSRMatrixData(y)[e]) << "block " << block << " entry " << e;
    }
  }
  EXPECT_GT(hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixDiag(built)), 10 * n);  // a real Laplacian
  MatDestroy(&R);
}

// Assembled straight into hypre's format, the matrix holds the same entries as PETSc's
// AIJ assembly, bit for bit (both come from one row computation), and the same
// right-hand side; the two storages differ only in how they are kept.
TEST(PpeMatrix, hypre_storage_holds_the_same_entries_as_aij) {
  BothStorages m;
  ASSERT_FALSE(::testing::Test::HasFailure());
  Mat A = m.aij, H = m.hypre, H_aij = nullptr;
  Vec b = m.b_aij, bh = m.b_hypre;
  MatType type;
  ASSERT_EQ(MatGetType(H, &type), 0);
  EXPECT_STREQ(type, MATHYPRE);
  ASSERT_EQ(MatConvert(H, MATAIJ, MAT_INITIAL_MATRIX, &H_aij), 0);
  const PetscInt n = m.t.rows.n_rows_global;
  const std::vector<double> da = dense_copy(A, n), dh = dense_copy(H_aij, n);
  std::size_t nonzeros = 0;
  for (std::size_t e = 0; e < da.size(); ++e) {
    ASSERT_EQ(da[e], dh[e]) << "entry " << e / n << "," << e % n;
    nonzeros += da[e] != 0.0;
  }
  EXPECT_GT(nonzeros, static_cast<std::size_t>(10 * n));  // a real Laplacian, not the diagonal alone
  PetscBool same_rhs = PETSC_FALSE;
  ASSERT_EQ(VecEqual(b, bh, &same_rhs), 0);
  EXPECT_TRUE(same_rhs);
  MatDestroy(&H_aij);
}
