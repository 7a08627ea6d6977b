// Particle shifting: a full lattice stays put, a disordered one evens out within the cap, a
// free surface keeps its height, walls fill the support, and the Taylor correction of a
// linear field is exact inside a lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "block_lattice.hpp"
#include "mps/kernels.hpp"
#include "mps/operators.hpp"
#include "mps/particle_shifting.hpp"

using namespace mpsflume;
using mpsflume::test::neighbors_within;

namespace {

constexpr double kD0 = 0.01;
constexpr double kRe = 2.1;

// An nx x ny fluid block on a square lattice from the origin, framed on each side by that
// many rows of fixed particles continuing the lattice (the row touching the fluid kWall, the
// ones behind it kDummy; 0 leaves the side free). Fluid coordinates are nudged by up to
// jitter d0 (uniform).
struct Lattice {
  Particles p;
  std::vector<int> col, row;  // lattice indices; the fluid holds [0, nx) x [0, ny)
  int nx = 0, ny = 0;
  // Rows between a fluid particle and the block's nearest edge (0: outer row).
  int depth(std::size_t i) const {
    return std::min(std::min(col[i], nx - 1 - col[i]), std::min(row[i], ny - 1 - row[i]));
  }
  bool top_row(std::size_t i) const { return is_fluid(p.kind[i]) && row[i] == ny - 1; }
};

struct Frame {
  int left = 0, right = 0, bottom = 0, top = 0;
};

Lattice make_lattice(int nx, int ny, Frame f, double jitter = 0.0, unsigned seed = 1, double d0 = kD0) {
  Lattice b;
  b.nx = nx;
  b.ny = ny;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::int64_t id = 0;
  for (int a = -f.left; a < nx + f.right; ++a)
    for (int c = -f.bottom; c < ny + f.top; ++c) {
      // Rows outside the fluid block along either axis; a corner counts the farther one.
      const int out = std::max(std::max(-a, a - (nx - 1)), std::max(-c, c - (ny - 1)));
      const bool fluid = out <= 0;
      const double jx = fluid ? jitter * u(gen) : 0.0, jy = fluid ? jitter * u(gen) : 0.0;
      const std::int32_t kind = fluid ? kFluid : (out == 1 ? kWall : kDummy);
      b.p.push_back((a + jx) * d0, (c + jy) * d0, 0.0, 0.0, kind, id++);
      b.col.push_back(a);
      b.row.push_back(c);
    }
  return b;
}

constexpr Frame kAllSides{3, 3, 3, 3};
// A tank: walls left, right and below (one wall row and the default ceil(2.1) = 3 dummy rows
// of the flume builders), free top.
constexpr Frame kTank{4, 4, 4, 0};

// The list the integrator would pass: radius re plus a skin.
NeighborList list_for(const Particles &p, double d0 = kD0) {
  return neighbors_within(p, (kRe + 0.5) * d0);
}

double n0_at(double d0) {
  return lattice_constants(kRe, d0).n0;
}

struct Shift {
  std::vector<double> dx, dy, nx, ny;
  ShiftSummary summary;
};

Shift shift_of(const Particles &p, const std::vector<std::uint8_t> &surface, ShiftingParams params, double d0 = kD0) {
  Shift s;
  s.dx.assign(p.n_owned, -1.0);
  s.dy.assign(p.n_owned, -1.0);
  s.nx.assign(p.n_owned, -1.0);
  s.ny.assign(p.n_owned, -1.0);
  s.summary = compute_particle_shift(p, list_for(p, d0), surface.data(), params, d0, kRe * d0, n0_at(d0), s.dx.data(),
                                     s.dy.data(), s.nx.data(), s.ny.data());
  return s;
}

std::vector<std::uint8_t> top_row_flags(const Lattice &b) {
  std::vector<std::uint8_t> f(b.p.size(), 0);
  for (std::size_t i = 0; i < b.p.n_owned; ++i) f[i] = b.top_row(i) ? 1 : 0;
  return f;
}

// Standard deviation of the number density over the fluid particles.
double number_density_spread(const Particles &p) {
  std::vector<double> n(p.n_owned);
  compute_number_density(p, list_for(p), kRe * kD0, n);
  double s = 0.0, s2 = 0.0;
  int m = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    s += n[i];
    s2 += n[i] * n[i];
    ++m;
  }
  const double mean = s / m;
  return std::sqrt(std::max(0.0, s2 / m - mean * mean));
}

}  // namespace

// A block framed by three rows of fixed particles: every fluid particle has a full, symmetric
// support, so the sum cancels exactly but for round-off. A pair term moves a particle by up to
// A d0^2 (2/n0) w/r ~ 0.1 d0; the cancelling sums of ~12 such terms leave ~1e-16 of that, and
// the lattice coordinates (a * 0.01, not exact in binary) ~4e-15 relative of r: 1e-12 d0 is
// far above both and far below any real imbalance. The same block with free edges (no frame)
// shows the test can fail: its outer rows move by 0.15 d0 or more (bound 0.01 d0), its
// interior (3 rows in, beyond re) does not.
TEST(ParticleShifting, uniform_lattice_does_not_move) {
  for (ShiftingKind kind : {ShiftingKind::kFickian, ShiftingKind::kOptimized}) {
    const ShiftingParams params{kind, 0.3, 0.2};
    const Lattice framed = make_lattice(14, 12, kAllSides);
    const std::vector<std::uint8_t> none(framed.p.size(), 0);
    const Shift s = shift_of(framed.p, none, params);
    for (std::size_t i = 0; i < framed.p.n_owned; ++i) {
      EXPECT_LT(std::hypot(s.dx[i], s.dy[i]), 1e-12 * kD0) << i;
    }

    const Lattice free = make_lattice(14, 12, Frame{});
    const Shift f = shift_of(free.p, std::vector<std::uint8_t>(free.p.size(), 0), params);
    double edge = 1.0;
    for (std::size_t i = 0; i < free.p.n_owned; ++i) {
      const double len = std::hypot(f.dx[i], f.dy[i]);
      if (free.depth(i) >= 3) {
        EXPECT_LT(len, 1e-12 * kD0) << i;
      }
      if (free.depth(i) == 0) edge = std::min(edge, len);
    }
    EXPECT_GT(edge, 0.01 * kD0) << "a one-sided support must move: the interior check would prove nothing";
  }
}

// A block nudged by up to 0.15 d0 per coordinate inside a fixed frame (every particle has a
// full support), shifted and moved ten times with A = 0.2 and a cap of 0.1 d0. Measured, seeds
// 1-4: the spread of n over the fluid falls from 0.41-0.43 (6.3-6.6 % of n0) to 0.085-0.093
// (ratio 0.20-0.23); the bound 0.3 is that with a margin, and any shift of the wrong sign or a broken
// weight leaves the spread where it was or raises it. Every call's largest shift is the cap or
// less (to round-off of the rescaling), and the cap acts (close pairs of the initial disorder),
// so that check is not vacuous.
TEST(ParticleShifting, disordered_block_relaxes_within_the_cap) {
  const ShiftingParams params{ShiftingKind::kFickian, 0.2, 0.1};
  std::size_t capped = 0;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    Lattice b = make_lattice(30, 30, kAllSides, 0.15, seed);
    const std::vector<std::uint8_t> none(b.p.size(), 0);
    const double before = number_density_spread(b.p);
    for (int it = 0; it < 10; ++it) {
      const Shift s = shift_of(b.p, none, params);
      double longest = 0.0;
      for (std::size_t i = 0; i < b.p.n_owned; ++i) longest = std::max(longest, std::hypot(s.dx[i], s.dy[i]));
      EXPECT_LE(longest, params.max_fraction * kD0 * (1.0 + 1e-12)) << "seed " << seed << " call " << it;
      EXPECT_NEAR(s.summary.max_length, longest, 1e-15 * kD0);
      capped += s.summary.capped;
      apply_particle_shift(b.p, s.dx.data(), s.dy.data());
    }
    const double after = number_density_spread(b.p);
    EXPECT_LT(after, 0.3 * before) << "seed " << seed << ": " << before << " -> " << after;
  }
  EXPECT_GT(capped, 0u);
}

// One particle of a framed lattice moved by delta = 0.005 d0 along x: to first order the shift
// takes back A k delta, k = (d0^2 / n0) sum_j re / r_j^3 over the lattice within re (1.899 at
// 2.1 d0; the isotropic half of the Hessian of D0 w/r, the same lattice sum as the
// higher-order Laplacian's). The shift is odd in delta, so the next term is (delta/d0)^2 ~ 3e-5
// relative; 1e-3 covers it. At d0 = 0.02 the shift in units of d0 is the same to round-off:
// A is dimensionless and the shift a length.
TEST(ParticleShifting, lone_displaced_particle_is_pulled_back_by_a_known_fraction) {
  double k = 0.0;
  for (int a = -3; a <= 3; ++a)
    for (int c = -3; c <= 3; ++c) {
      const double r2 = a * a + c * c;
      if (r2 > 0.0 && r2 < kRe * kRe) k += kRe / (r2 * std::sqrt(r2));
    }
  k /= lattice_constants(kRe, 1.0).n0;
  EXPECT_NEAR(k, 1.899, 1e-3);

  const double a_coef = 0.1, delta = 0.005;
  double in_d0[2];
  int m = 0;
  for (double d0 : {0.01, 0.02}) {
    Lattice b = make_lattice(9, 9, kAllSides, 0.0, 1, d0);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i)
      if (b.col[i] == 4 && b.row[i] == 4) moved = i;
    b.p.x[moved] += delta * d0;
    const Shift s = shift_of(b.p, std::vector<std::uint8_t>(b.p.size(), 0), {ShiftingKind::kFickian, a_coef, 0.2}, d0);
    EXPECT_NEAR(s.dx[moved] / d0, -a_coef * k * delta, 1e-3 * a_coef * k * delta);
    EXPECT_NEAR(s.dy[moved] / d0, 0.0, 1e-15);
    in_d0[m++] = s.dx[moved] / d0;
  }
  EXPECT_NEAR(in_d0[1], in_d0[0], 1e-12 * std::abs(in_d0[0]));
}

// The flat top row of a tank on a perfect lattice, flagged surface. Unprojected, its support
// (only its own row and below) drives it up by more than 0.01 d0; projected on the surface it
// does not move at all: the normal is exactly vertical by symmetry, so what is left is
// round-off of the same size as in the uniform-lattice test (1e-12 d0). The row below misses
// one neighbour of its support, straight above at 2 d0 (weight 0.05): the Fickian kind
// (projection on the surface row only, as Lind et al.) lifts it towards the surface by
// A d0^2 (D0/n0) w(2 d0) / (2 d0) = 7.6e-4 d0 at A = 0.1, the optimized kind (projection on the
// band with a surface neighbour, as Khayyer et al.) keeps it in place. Deeper rows do not move
// in either.
TEST(ParticleShifting, flat_surface_keeps_its_height) {
  const Lattice b = make_lattice(16, 10, kTank);
  const std::vector<std::uint8_t> surface = top_row_flags(b);
  const Shift unprojected = shift_of(b.p, std::vector<std::uint8_t>(b.p.size(), 0), {ShiftingKind::kFickian, 0.1, 0.2});
  const Shift fickian = shift_of(b.p, surface, {ShiftingKind::kFickian, 0.1, 0.2});
  const Shift optimized = shift_of(b.p, surface, {ShiftingKind::kOptimized, 0.1, 0.2});
  const double lift = 0.1 * kD0 * kD0 * (kDim / n0_at(kD0)) * weight_r2(4.0 * kD0 * kD0, kRe * kD0) / (2.0 * kD0);
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    if (!is_fluid(b.p.kind[i])) continue;
    const int from_top = b.ny - 1 - b.row[i];
    if (from_top == 0) {
      EXPECT_GT(unprojected.dy[i], 0.01 * kD0) << i;
      for (const Shift *s : {&fickian, &optimized}) {
        EXPECT_LT(std::abs(s->dy[i]), 1e-12 * kD0) << i;
        EXPECT_LT(std::abs(s->dx[i]), 1e-12 * kD0) << i;
        EXPECT_NEAR(s->ny[i], 1.0, 1e-15) << i;
      }
    } else if (from_top == 1) {
      EXPECT_NEAR(fickian.dy[i], lift, 1e-12 * kD0) << i;
      EXPECT_LT(std::hypot(optimized.dx[i], optimized.dy[i]), 1e-12 * kD0) << i;
    } else {
      EXPECT_LT(std::hypot(fickian.dx[i], fickian.dy[i]), 1e-12 * kD0) << i;
      EXPECT_LT(std::hypot(optimized.dx[i], optimized.dy[i]), 1e-12 * kD0) << i;
    }
  }
  EXPECT_NEAR(lift, 7.6e-4 * kD0, 0.1e-4 * kD0);
  EXPECT_EQ(fickian.summary.projected, 16u);
  EXPECT_EQ(optimized.summary.projected, 48u);  // the surface row and the two rows within 2.1 d0 of it
}

// The same tank with its surface row moved along x by up to 0.2 d0 (its height unchanged). The
// shift of every surface particle is perpendicular to its normal (the part along it is
// round-off, 1e-12 d0 as above), and yet it moves: the normal comes from the corrected
// gradient, not from the shift's own direction. A particle pushed towards one row neighbour is
// sent back towards the midpoint of the two, by a measurable amount (A = 0.1: measured
// 0.002-0.022 d0 for offsets of 0.056-0.3 d0; the bound is 1e-3 d0).
TEST(ParticleShifting, disordered_surface_row_moves_along_the_surface) {
  Lattice b = make_lattice(16, 10, kTank);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<double> offset(b.p.n_owned, 0.0);
  for (std::size_t i = 0; i < b.p.n_owned; ++i)
    if (b.top_row(i)) {
      offset[i] = u(gen);
      b.p.x[i] += offset[i] * kD0;
    }
  const std::vector<std::uint8_t> surface = top_row_flags(b);
  for (ShiftingKind kind : {ShiftingKind::kFickian, ShiftingKind::kOptimized}) {
    const Shift s = shift_of(b.p, surface, {kind, 0.1, 0.2});
    int checked = 0;
    for (std::size_t i = 0; i < b.p.n_owned; ++i) {
      if (!b.top_row(i)) continue;
      EXPECT_NEAR(std::hypot(s.nx[i], s.ny[i]), 1.0, 1e-14);
      EXPECT_LT(std::abs(s.dx[i] * s.nx[i] + s.dy[i] * s.ny[i]), 1e-12 * kD0) << i;
      if (b.col[i] == 0 || b.col[i] == b.nx - 1) continue;
      // Offset from the midpoint of the two row neighbours, in d0.
      double left = 0.0, right = 0.0;
      for (std::size_t j = 0; j < b.p.n_owned; ++j) {
        if (!b.top_row(j)) continue;
        if (b.col[j] == b.col[i] - 1) left = offset[j];
        if (b.col[j] == b.col[i] + 1) right = offset[j];
      }
      const double off = offset[i] - 0.5 * (left + right);
      if (std::abs(off) < 0.05) continue;
      ++checked;
      EXPECT_LT(s.dx[i] * off, 0.0) << i << " offset " << off << " dx " << s.dx[i] / kD0;
      EXPECT_GT(std::abs(s.dx[i]), 1e-3 * kD0) << i << " offset " << off;
    }
    EXPECT_GE(checked, 6);
  }
}

// A particle pushed 0.45 d0 towards its neighbour inside a framed lattice, with A = 0.3: its
// uncapped shift is 0.43 d0 (measured with a cap of 10 d0); with the cap at 0.05 d0 the
// length is the cap to round-off of one rescaling (1e-15 relative; 1e-12 allowed) and the
// direction is the uncapped one (cross product zero to the same round-off).
TEST(ParticleShifting, cap_cuts_the_length_and_keeps_the_direction) {
  Lattice b = make_lattice(9, 9, kAllSides);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i)
    if (b.col[i] == 4 && b.row[i] == 4) moved = i;
  b.p.x[moved] += 0.45 * kD0;
  b.p.y[moved] += 0.1 * kD0;
  const std::vector<std::uint8_t> none(b.p.size(), 0);
  const Shift free = shift_of(b.p, none, {ShiftingKind::kFickian, 0.3, 10.0});
  const Shift capped = shift_of(b.p, none, {ShiftingKind::kFickian, 0.3, 0.05});
  const double len = std::hypot(free.dx[moved], free.dy[moved]);
  EXPECT_GT(len, 0.1 * kD0);
  EXPECT_EQ(free.summary.capped, 0u);
  EXPECT_NEAR(std::hypot(capped.dx[moved], capped.dy[moved]), 0.05 * kD0, 1e-12 * 0.05 * kD0);
  EXPECT_NEAR(capped.dx[moved] * free.dy[moved] - capped.dy[moved] * free.dx[moved], 0.0, 1e-12 * len * len);
  EXPECT_GT(capped.dx[moved] * free.dx[moved], 0.0);
  std::size_t over = 0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    over += std::hypot(free.dx[i], free.dy[i]) > 0.05 * kD0;
    EXPECT_LE(std::hypot(capped.dx[i], capped.dy[i]), 0.05 * kD0 * (1.0 + 1e-12));
  }
  EXPECT_EQ(capped.summary.capped, over);
  EXPECT_GE(over, 1u);
}

// The bottom fluid row of a tank on a perfect lattice sits on the wall row and its dummies,
// which continue the lattice: its support is full and it does not move (1e-12 d0 as above),
// nor does the column beside each side wall, corners included (every particle 3 or more rows
// below the free top). Without the walls the same row is a free edge and
// is pushed outward (down), by 0.049 d0 (bound 0.01 d0): the walls are what holds it. Fixed particles
// never get a shift.
TEST(ParticleShifting, fluid_beside_a_wall_lattice_is_not_pushed_into_it) {
  const ShiftingParams params{ShiftingKind::kOptimized, 0.1, 0.2};
  const Lattice tank = make_lattice(12, 8, kTank);
  const Shift s = shift_of(tank.p, std::vector<std::uint8_t>(tank.p.size(), 0), params);
  const Lattice open = make_lattice(12, 8, Frame{4, 4, 0, 0});
  const Shift o = shift_of(open.p, std::vector<std::uint8_t>(open.p.size(), 0), params);
  for (std::size_t i = 0; i < tank.p.n_owned; ++i) {
    if (!is_fluid(tank.p.kind[i])) {
      EXPECT_EQ(s.dx[i], 0.0);
      EXPECT_EQ(s.dy[i], 0.0);
      continue;
    }
    if (tank.ny - 1 - tank.row[i] >= 3) {
      EXPECT_LT(std::abs(s.dy[i]), 1e-12 * kD0) << i;
      EXPECT_LT(std::abs(s.dx[i]), 1e-12 * kD0) << i;
    }
  }
  for (std::size_t i = 0; i < open.p.n_owned; ++i)
    if (is_fluid(open.p.kind[i]) && open.row[i] == 0) {
      EXPECT_LT(o.dy[i], -0.01 * kD0) << i;
    }
}

// phi = a x + b y + c on every particle of a block with free edges, and an arbitrary shift of
// up to 0.1 d0 per coordinate on every fluid particle. Inside (3 rows from the edge, a full
// support), eq. 3 is exact for a linear field on the lattice, (D0/n0) sum_j w e_ij e_ij^T = I,
// so phi after the correction is a x' + b y' + c at the new position to round-off: the
// gradient sums ~12 differences of size a d0 = 0.03 with relative round-off 1e-16, times a
// shift of 1e-3 m, under 1e-17, and phi itself ~1 carries 1e-16; 1e-13 leaves room. This
// holds only if each gradient reads its neighbours' values from before the correction (a
// neighbour corrected first would differ by its own shift's a.dr ~ 3e-3). At the outer row
// the support is one-sided and eq. 3 falls short: the error there is 2.6e-3 (bound 1e-4),
// which shows that the inside check can fail.
TEST(ParticleShifting, taylor_correction_of_a_linear_field_is_exact_inside_a_lattice) {
  Lattice b = make_lattice(14, 12, Frame{});
  const double a = 3.0, bb = -2.0, c = 1.0;
  std::vector<double> phi(b.p.size());
  for (std::size_t i = 0; i < b.p.size(); ++i) phi[i] = a * b.p.x[i] + bb * b.p.y[i] + c;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-0.1 * kD0, 0.1 * kD0);
  std::vector<double> dx(b.p.n_owned), dy(b.p.n_owned), scratch;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    dx[i] = u(gen);
    dy[i] = u(gen);
  }
  correct_field_for_shift(b.p, list_for(b.p), kRe * kD0, n0_at(kD0), dx.data(), dy.data(), FieldNeighbors::kAll,
                          phi.data(), scratch);
  apply_particle_shift(b.p, dx.data(), dy.data());
  double edge = 0.0;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    const double exact = a * b.p.x[i] + bb * b.p.y[i] + c;
    if (b.depth(i) >= 3) {
      EXPECT_NEAR(phi[i], exact, 1e-13) << i;
    }
    if (b.depth(i) == 0) edge = std::max(edge, std::abs(phi[i] - exact));
  }
  EXPECT_GT(edge, 1e-4);
}

// For the pressure the dummies carry no value: with FieldNeighbors::kPressureCarriers what they
// hold does not enter, bit for bit, while with kAll it does. Fixed particles keep their values,
// and a particle without shift keeps its value exactly.
TEST(ParticleShifting, pressure_correction_skips_dummies_and_fixed_particles) {
  const Lattice b = make_lattice(10, 8, kTank);
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(-0.1 * kD0, 0.1 * kD0);
  std::vector<double> dx(b.p.n_owned), dy(b.p.n_owned), scratch;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    dx[i] = is_fluid(b.p.kind[i]) && i % 7 != 0 ? u(gen) : 0.0;
    dy[i] = is_fluid(b.p.kind[i]) && i % 7 != 0 ? u(gen) : 0.0;
  }
  auto corrected = [&](double dummy_value, FieldNeighbors which) {
    std::vector<double> phi(b.p.size());
    for (std::size_t i = 0; i < b.p.size(); ++i)
      phi[i] = b.p.kind[i] == kDummy ? dummy_value : 9810.0 * (0.08 - b.p.y[i]);
    correct_field_for_shift(b.p, list_for(b.p), kRe * kD0, n0_at(kD0), dx.data(), dy.data(), which, phi.data(),
                            scratch);
    return phi;
  };
  const std::vector<double> p1 = corrected(1e6, FieldNeighbors::kPressureCarriers);
  const std::vector<double> p2 = corrected(-1e6, FieldNeighbors::kPressureCarriers);
  const std::vector<double> a1 = corrected(1e6, FieldNeighbors::kAll);
  const std::vector<double> a2 = corrected(-1e6, FieldNeighbors::kAll);
  bool all_differs = false;
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    if (b.p.kind[i] != kDummy) {
      EXPECT_EQ(p1[i], p2[i]) << i;
    }
    all_differs |= b.p.kind[i] != kDummy && a1[i] != a2[i];
    const double before = b.p.kind[i] == kDummy ? 1e6 : 9810.0 * (0.08 - b.p.y[i]);
    if (!is_fluid(b.p.kind[i]) || (dx[i] == 0.0 && dy[i] == 0.0)) {
      EXPECT_EQ(p1[i], before) << i;
    }
  }
  EXPECT_TRUE(all_differs);
}

// kNone: every shift exactly zero, on a disordered block with a flagged surface, and nothing
// counted.
TEST(ParticleShifting, none_gives_zero) {
  const Lattice b = make_lattice(12, 10, kTank, 0.15, 2);
  const Shift s = shift_of(b.p, top_row_flags(b), {ShiftingKind::kNone, 0.3, 0.2});
  for (std::size_t i = 0; i < b.p.n_owned; ++i) {
    EXPECT_EQ(s.dx[i], 0.0);
    EXPECT_EQ(s.dy[i], 0.0);
    EXPECT_EQ(s.nx[i], 0.0);
    EXPECT_EQ(s.ny[i], 0.0);
  }
  EXPECT_EQ(s.summary.max_length, 0.0);
  EXPECT_EQ(s.summary.capped, 0u);
  EXPECT_EQ(s.summary.projected, 0u);
  // The same block with a shifting kind does move, or the check above proves nothing.
  const Shift on = shift_of(b.p, top_row_flags(b), {ShiftingKind::kFickian, 0.3, 0.2});
  EXPECT_GT(on.summary.max_length, 0.01 * kD0);
}
