// Poisson-side options of the quiet-pressure schemes against exact values: the rate of the
// number density and the sources built on it (-ppe_source hs, hs_ecs), and the higher-order
// Laplacian (-laplacian hl) as an operator and in the Poisson matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cases/tank_case.hpp"
#include "mps/kernels.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"
#include "solver/ppe_matrix.hpp"
#include "solver/ppe_source.hpp"

using namespace mpsflume;

namespace {

constexpr double kD0 = 0.01;

// A square lattice of (2m+1)^2 fluid particles of spacing `spacing` centred on the origin;
// particle 0 is the centre. `jitter` moves every particle but the centre by up to
// jitter*kD0 per axis.
Particles make_lattice(int m, double jitter = 0.0, unsigned seed = 7, double spacing = kD0) {
  Particles p;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::int64_t id = 0;
  p.push_back(0.0, 0.0, 0.0, 0.0, kFluid, id++);
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b) {
      if (a == 0 && b == 0) continue;
      p.push_back(a * spacing + jitter * kD0 * u(gen), b * spacing + jitter * kD0 * u(gen), 0, 0, kFluid, id++);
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

// Lattice nodes other than the centre strictly inside re (in units of d0).
int lattice_neighbours(double re) {
  int count = 0;
  const int reach = static_cast<int>(std::ceil(re));
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      if ((a != 0 || b != 0) && a * a + b * b < re * re) ++count;
  return count;
}

double number_density_of(const Particles &p, const NeighborList &list, double re, std::size_t i) {
  std::vector<double> n(p.n_owned);
  compute_number_density(p, list, re, n);
  return n[i];
}

}  // namespace

// sum_j re/r_j = sum_j (w_j + 1) = n0 + N over a full neighbourhood: an identity, so the HL
// lattice sum that normalises the operator is checked against the published n0 and a count.
TEST(HigherOrderLaplacian, lattice_sum_of_re_over_r_is_n0_plus_neighbour_count) {
  for (double re : {2.1, 3.1, 4.1}) {
    const LatticeConstants l = lattice_constants(re, 1.0);
    EXPECT_NEAR(l.hl_r2, l.n0 + lattice_neighbours(re), 1e-12 * l.hl_r2) << "re = " << re;
  }
  // The paper's coefficient 1/n0 instead of 2 D0 / hl_r2 would give lap |r|^2 = hl_r2 / n0:
  // 2.27 at re = 4.1 d0 instead of 4 (43 % low), 2.83 at 2.1 d0. Hence the normalisation.
  const LatticeConstants l = lattice_constants(4.1, 1.0);
  EXPECT_NEAR(l.hl_r2 / l.n0, 2.273228, 1e-6);
}

// With its lattice normalisation the HL operator is exact on a perfect lattice for linear
// fields (the odd pair terms cancel by symmetry) and for quadratics (the coefficient is
// defined so), at every particle whose neighbourhood is full, not only the centre. The
// tolerance is round-off: pair terms of order 10 cancel over about 50 neighbours.
TEST(HigherOrderLaplacian, of_quadratic_is_exact_and_of_linear_is_zero_on_lattice) {
  for (double re : {2.1, 3.1, 4.1}) {
    const int m = 8;
    Particles p = make_lattice(m);
    const MpsConstants c = constants_for(2.1, re);
    const NeighborList list = neighbors_of(p, re * kD0 * 1.01);
    std::vector<double> quad(p.n_owned), lin(p.n_owned), lap_q(p.n_owned), lap_l(p.n_owned), lap_x2(p.n_owned);
    std::vector<double> x2(p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      quad[i] = p.x[i] * p.x[i] + p.y[i] * p.y[i];
      x2[i] = p.x[i] * p.x[i];
      lin[i] = 3.0 * p.x[i] - 7.0 * p.y[i] + 2.0;
    }
    compute_laplacian(p, list, quad.data(), c, lap_q.data(), LaplacianForm::kHigherOrder);
    compute_laplacian(p, list, x2.data(), c, lap_x2.data(), LaplacianForm::kHigherOrder);
    compute_laplacian(p, list, lin.data(), c, lap_l.data(), LaplacianForm::kHigherOrder);
    const double interior = (m - std::ceil(re)) * kD0 + 1e-9;
    int checked = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (std::abs(p.x[i]) > interior || std::abs(p.y[i]) > interior) continue;
      ++checked;
      EXPECT_NEAR(lap_q[i], 4.0, 1e-9) << "re = " << re << ", particle " << i;
      EXPECT_NEAR(lap_x2[i], 2.0, 1e-9) << "re = " << re << ", particle " << i;
      EXPECT_NEAR(lap_l[i], 0.0, 1e-9) << "re = " << re << ", particle " << i;
    }
    EXPECT_GE(checked, 9);
  }
}

// On positions perturbed by up to 5 % of d0 neither Laplacian is consistent; the HL's
// heavier weight on near pairs makes it the more sensitive. Measured at re = 4.1 d0 over
// these 40 lattices: mean error 2.4 %, largest 7.0 % (the standard form: 0.26 % and
// 0.85 %). The bounds, 5 % mean and 15 % single, leave twice that and still catch a wrong
// weight or coefficient, which is tens of percent (the paper's 1/n0 is 43 %).
TEST(HigherOrderLaplacian, stays_close_on_perturbed_lattice) {
  const MpsConstants c = constants_for(2.1, 4.1);
  double sum_err = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    Particles p = make_lattice(7, 0.05, 100 + t);
    const NeighborList list = neighbors_of(p, 4.1 * kD0 * 1.01);
    std::vector<double> phi(p.n_owned), lap(p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i) phi[i] = p.x[i] * p.x[i] + p.y[i] * p.y[i];
    compute_laplacian(p, list, phi.data(), c, lap.data(), LaplacianForm::kHigherOrder);
    const double err = std::abs(lap[0] - 4.0) / 4.0;
    EXPECT_LT(err, 0.15) << "trial " << t;
    sum_err += err;
  }
  EXPECT_LT(sum_err / trials, 0.05);
}

// A rigid motion does not change any distance, so Dn/Dt is zero: a uniform velocity makes
// every u_ij zero exactly, a rotation makes u_ij perpendicular to r_ij (zero up to
// round-off of terms of order omega re / r ~ 20 1/s).
TEST(NumberDensityRate, hs_source_is_zero_for_rigid_motion_of_lattice) {
  Particles p = make_lattice(6);
  const MpsConstants c = constants_for(2.1, 4.1);
  const NeighborList list = neighbors_of(p, 2.1 * kD0 * 1.01);
  std::vector<double> rate(p.n_owned), b(p.n_owned);
  PpeSourceInputs in;
  in.dt = 1e-3;
  in.rate_star = rate.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.u[i] = 0.7;
    p.v[i] = -1.3;
  }
  compute_number_density_rate(p, list, c.re_density, rate.data());
  compute_source_hs(p.n_owned, c, in, b.data());
  for (std::size_t i = 0; i < p.n_owned; ++i) ASSERT_EQ(b[i], 0.0) << "translation, particle " << i;
  const double omega = 2.0;  // 1/s, about the centre
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.u[i] = -omega * p.y[i] + 0.3;
    p.v[i] = omega * p.x[i];
  }
  compute_number_density_rate(p, list, c.re_density, rate.data());
  for (std::size_t i = 0; i < p.n_owned; ++i) EXPECT_NEAR(rate[i], 0.0, 1e-12) << "rotation, particle " << i;
}

// Under u = eps x every distance grows as r (1 + eps t), so n(t) = sum re / (r (1 + eps t)) - N
// and Dn/Dt at t = 0 is -eps sum re/r = -eps (n0 + N) at the centre. The difference quotient of
// two configurations dt apart differs from it by dt n''/2 <= dt eps^2 (n0 + N) (n'' falls with
// t for eps > 0) while no pair crosses re, and halves with dt.
TEST(NumberDensityRate, matches_difference_quotient_under_uniform_expansion) {
  const double re = 2.1, eps = 5.0;  // 1/s
  Particles p = make_lattice(5);
  const MpsConstants c = constants_for(re, 4.1);
  const NeighborList list = neighbors_of(p, (re + 0.5) * kD0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.u[i] = eps * p.x[i];
    p.v[i] = eps * p.y[i];
  }
  std::vector<double> rate(p.n_owned);
  compute_number_density_rate(p, list, c.re_density, rate.data());
  const double sum_re_over_r = c.n0_density + lattice_neighbours(re);
  EXPECT_NEAR(rate[0], -eps * sum_re_over_r, 1e-10 * eps * sum_re_over_r);

  const double n_now = number_density_of(p, list, c.re_density, 0);
  double previous_error = 0.0;
  for (double dt : {2e-4, 1e-4, 5e-5}) {  // eps dt <= 1e-3: the pairs at 2 d0 stay inside 2.1 d0
    Particles q = p;
    for (std::size_t i = 0; i < q.n_owned; ++i) {
      q.x[i] += dt * q.u[i];
      q.y[i] += dt * q.v[i];
    }
    const double quotient = (number_density_of(q, list, c.re_density, 0) - n_now) / dt;
    const double error = std::abs(quotient - rate[0]);
    EXPECT_LE(error, dt * eps * eps * sum_re_over_r) << "dt = " << dt;
    EXPECT_GT(error, 0.0);
    if (previous_error > 0.0) {
      EXPECT_NEAR(previous_error / error, 2.0, 0.1) << "dt = " << dt;
    }
    previous_error = error;
  }
}

// On a perturbed lattice with random velocities there is no closed form, but the rate must
// still be the time derivative of eq. 5: the difference quotient approaches it at first
// order in dt (its error halves with dt) at every particle with a full neighbourhood.
TEST(NumberDensityRate, is_the_time_derivative_of_number_density_on_perturbed_lattice) {
  Particles p = make_lattice(5, 0.1, 11);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);  // m/s
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.u[i] = u(gen);
    p.v[i] = u(gen);
  }
  const MpsConstants c = constants_for(2.1, 4.1);
  const NeighborList list = neighbors_of(p, 2.6 * kD0);
  std::vector<double> rate(p.n_owned), n_now(p.n_owned), n_a(p.n_owned), n_b(p.n_owned);
  compute_number_density_rate(p, list, c.re_density, rate.data());
  compute_number_density(p, list, c.re_density, n_now);
  auto advanced = [&](double dt, std::vector<double> &n) {
    Particles q = p;
    for (std::size_t i = 0; i < q.n_owned; ++i) {
      q.x[i] += dt * q.u[i];
      q.y[i] += dt * q.v[i];
    }
    compute_number_density(q, list, c.re_density, n);
  };
  const double dt = 1e-6;  // displacements of 0.5 um: a pair within that of re is unlikely
  advanced(dt, n_a);
  advanced(dt / 2, n_b);
  int checked = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (std::abs(p.x[i]) > 2.5 * kD0 || std::abs(p.y[i]) > 2.5 * kD0) continue;
    ++checked;
    const double err_a = std::abs((n_a[i] - n_now[i]) / dt - rate[i]);
    const double err_b = std::abs((n_b[i] - n_now[i]) / (dt / 2) - rate[i]);
    // The quotient's error is dt |n''| / 2 at most, and with w = re/r - 1 each pair's
    // d2w/dt2 = re (2 rdot^2 - r rddot) / r^3, r rddot = |u_ij|^2 - rdot^2, is at most
    // 3 re |u_ij|^2 / r^3 (distances change by 1e-4 of themselves over dt: 1 % margin).
    double bound = 0.0;
    for (auto m = list.offset[i]; m < list.offset[i + 1]; ++m) {
      const int j = list.nbr[m];
      const double rx = p.x[j] - p.x[i], ry = p.y[j] - p.y[i], r2 = rx * rx + ry * ry;
      if (r2 >= c.re_density * c.re_density) continue;
      const double du = p.u[j] - p.u[i], dv = p.v[j] - p.v[i];
      bound += 3.0 * c.re_density * (du * du + dv * dv) / (r2 * std::sqrt(r2));
    }
    bound *= 0.5 * dt * 1.01;
    EXPECT_LE(err_a, bound) << "particle " << i;
    // Round-off of the quotient, 1e-16 n0 / dt ~ 1e-9, is far below the error (1e-3 to 1e-2).
    EXPECT_NEAR(err_a / err_b, 2.0, 0.2) << "particle " << i;
  }
  EXPECT_GE(checked, 25);
}

// The error-compensating terms are weighted by |n^k - n0| and by |dt Dn^k/Dt| and multiply
// the rate and n^k - n0: at the centre of a perfect lattice (n^k = n0 up to round-off)
// hs_ecs is hs whatever the motion, and for a neighbourhood at rest they vanish too.
TEST(ErrorCompensatingSource, terms_vanish_at_reference_number_density_and_at_rest) {
  const MpsConstants c = constants_for(2.1, 4.1);
  Particles p = make_lattice(5);
  const NeighborList list = neighbors_of(p, 2.6 * kD0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.u[i] = -3.0 * p.x[i];  // converging: Dn/Dt > 0
    p.v[i] = -3.0 * p.y[i];
  }
  std::vector<double> rate(p.n_owned), n(p.n_owned), b_hs(p.n_owned), b_ecs(p.n_owned);
  compute_number_density_rate(p, list, c.re_density, rate.data());
  compute_number_density(p, list, c.re_density, n);
  ASSERT_NEAR(n[0], c.n0_density, 1e-12 * c.n0_density);
  PpeSourceInputs in;
  in.dt = 1e-3;
  in.n_start = n.data();
  in.rate_start = rate.data();
  in.rate_star = rate.data();
  compute_source_hs(p.n_owned, c, in, b_hs.data());
  compute_source_hs_ecs(p.n_owned, c, in, b_ecs.data());
  ASSERT_GT(b_hs[0], 0.0);
  EXPECT_NEAR(b_ecs[0], b_hs[0], 1e-12 * b_hs[0]);

  // Compressed by 2 % in spacing (n^k > n0) but at rest: no rate, so neither term acts.
  Particles q = make_lattice(5, 0.0, 7, 0.98 * kD0);
  compute_number_density_rate(q, list, c.re_density, rate.data());
  compute_number_density(q, list, c.re_density, n);
  ASSERT_GT(n[0], 1.01 * c.n0_density);
  compute_source_hs_ecs(q.n_owned, c, in, b_ecs.data());
  EXPECT_EQ(b_ecs[0], 0.0);
}

// Compressed and still closing in, both error-compensating terms add to the hs source with
// its sign (more pressure), each by its analytic size: alpha = |n - n0| / n0 times the rate
// term, and beta = dt |Dn/Dt| / n0 times (rho / (n0 dt^2)) (n - n0).
TEST(ErrorCompensatingSource, adds_pressure_where_compressed_and_compressing) {
  const MpsConstants c = constants_for(2.1, 4.1);
  Particles q = make_lattice(5, 0.0, 7, 0.98 * kD0);
  for (std::size_t i = 0; i < q.n_owned; ++i) {
    q.u[i] = -3.0 * q.x[i];
    q.v[i] = -3.0 * q.y[i];
  }
  const NeighborList list = neighbors_of(q, 2.6 * kD0);
  std::vector<double> rate(q.n_owned), n(q.n_owned), b_hs(q.n_owned), b_ecs(q.n_owned);
  compute_number_density_rate(q, list, c.re_density, rate.data());
  compute_number_density(q, list, c.re_density, n);
  PpeSourceInputs in;
  in.density = 1000.0;
  in.dt = 1e-3;
  in.n_start = n.data();
  in.rate_start = rate.data();
  in.rate_star = rate.data();
  compute_source_hs(q.n_owned, c, in, b_hs.data());
  compute_source_hs_ecs(q.n_owned, c, in, b_ecs.data());
  const double n0 = c.n0_density, dev = n[0] - n0;
  ASSERT_GT(dev, 0.0);
  ASSERT_GT(rate[0], 0.0);
  const double alpha_term = dev / n0 * b_hs[0];
  const double beta_term = in.dt * rate[0] / n0 * in.density / (n0 * in.dt * in.dt) * dev;
  EXPECT_GT(b_ecs[0], b_hs[0]);
  EXPECT_NEAR(b_ecs[0] - b_hs[0], alpha_term + beta_term, 1e-12 * b_ecs[0]);
}

namespace {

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

}  // namespace

// With the HL Laplacian the Poisson matrix of a small tank (fluid, wall rows, dummies without
// rows, free-surface Dirichlet rows) is still symmetric, by PETSc's own test and entry by
// entry, and positive definite (a Cholesky factorisation has only positive pivots): CG and
// BoomerAMG apply as with the standard form. It is a different matrix, not the standard one.
TEST(PpeMatrix, is_symmetric_positive_definite_with_higher_order_laplacian) {
  MpsParams mps;
  mps.d0 = 0.02;
  TankParams tank;
  tank.tank_width = 0.3;
  tank.tank_height = 0.3;
  tank.water_depth = 0.2;
  WallParams walls;
  walls.dummy_rows = 3;
  CaseGeometry geometry;
  Particles p;
  ASSERT_EQ(build_tank_case(PETSC_COMM_SELF, tank, walls, mps, false, p, geometry), 0);
  const MpsConstants c = make_mps_constants(mps);
  NeighborGrid grid;
  NeighborList list;
  grid.build(p, geometry.box.xmin, geometry.box.ymin, 4.6 * mps.d0, list);
  compute_number_density(p, list, c.re_density, p.n);
  std::size_t n_surface = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.free_surface[i] = p.n[i] < mps.beta * c.n0_density;
    n_surface += p.free_surface[i] && has_pressure(p.kind[i]);
  }
  ASSERT_GT(n_surface, 0u);
  RowNumbering rows;
  ASSERT_EQ(number_ppe_rows(PETSC_COMM_SELF, p, rows), 0);
  PpeCoefficients k;
  k.laplacian = LaplacianForm::kHigherOrder;
  Mat A = nullptr, S = nullptr;
  Vec b = nullptr, bs = nullptr;
  ASSERT_EQ(assemble_ppe(PETSC_COMM_SELF, p, list, c, rows, k, &A, &b, nullptr, PpeMatrixStorage::kAij), 0);
  ASSERT_EQ(
      assemble_ppe(PETSC_COMM_SELF, p, list, c, rows, PpeCoefficients{}, &S, &bs, nullptr, PpeMatrixStorage::kAij), 0);
  PetscBool symmetric = PETSC_FALSE;
  ASSERT_EQ(MatIsSymmetric(A, 0.0, &symmetric), 0);
  EXPECT_TRUE(symmetric);
  const PetscInt n = rows.n_rows_global;
  ASSERT_GT(n, 100);
  std::vector<double> d = dense_copy(A, n);
  const std::vector<double> ds = dense_copy(S, n);
  double max_entry = 0, max_diff = 0;
  for (std::size_t e = 0; e < d.size(); ++e) {
    max_entry = std::max(max_entry, std::abs(d[e]));
    max_diff = std::max(max_diff, std::abs(d[e] - ds[e]));
  }
  EXPECT_GT(max_diff, 0.1 * max_entry);
  for (PetscInt r = 0; r < n; ++r)
    for (PetscInt s = 0; s < r; ++s) ASSERT_EQ(d[r * n + s], d[s * n + r]) << r << "," << s;
  for (PetscInt kk = 0; kk < n; ++kk) {
    double piv = d[kk * n + kk];
    for (PetscInt m = 0; m < kk; ++m) piv -= d[kk * n + m] * d[kk * n + m];
    ASSERT_GT(piv, 0.0) << "row " << kk;
    const double l = std::sqrt(piv);
    d[kk * n + kk] = l;
    for (PetscInt r = kk + 1; r < n; ++r) {
      double s = d[r * n + kk];
      for (PetscInt m = 0; m < kk; ++m) s -= d[r * n + m] * d[kk * n + m];
      d[r * n + kk] = s / l;
    }
  }
  MatDestroy(&A);
  MatDestroy(&S);
  VecDestroy(&b);
  VecDestroy(&bs);
}
