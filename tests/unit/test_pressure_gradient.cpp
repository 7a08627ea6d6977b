// Each -pressure_gradient form, as a run reaches it (PressureGradient), against values worked
// out by hand for a linear pressure p = a x + b y + p0 on a perfect square lattice: inside it
// and on its flat top row, a free surface. Each form's expectations fail every other form's
// result (checked at the end), so a form resolved to the wrong function is caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "block_lattice.hpp"
#include "mps/conservative_gradient.hpp"
#include "mps/kernels.hpp"
#include "mps/pressure_gradient.hpp"

using namespace mpsflume;
using mpsflume::test::Block;
using mpsflume::test::make_block;
using mpsflume::test::neighbors_within;

namespace {

constexpr double kD0 = 0.01;
constexpr double kRe = 2.1;  // re_density / d0, the default
constexpr int kNx = 16, kNy = 12;
// |b| > |a| > 0 fixes which neighbour holds each local minimum (see LatticeCase).
constexpr double kA = 300.0, kB = -9810.0, kP0 = 2000.0;
constexpr GradientForm kForms[] = {GradientForm::kLocalMinimum, GradientForm::kPlain, GradientForm::kSymmetric,
                                   GradientForm::kCmps, GradientForm::kCorrected};

const char *name(GradientForm form) {
  const char *names[] = {"min", "plain", "symmetric", "cmps", "gc"};
  return names[static_cast<int>(form)];
}

MpsConstants constants() {
  MpsParams params;
  params.d0 = kD0;
  return make_mps_constants(params);
}

// Lattice sums in units of d0 over the offsets rho within re of a particle, w = w(|rho|):
//   own_row = sum over rho_y = 0 of w, the particle's own row;
//   below = sum over rho_y < 0 of w |rho_y| / |rho|^2, the rows on one side.
struct HalfLatticeSums {
  double own_row = 0.0, below = 0.0;
};
HalfLatticeSums half_lattice_sums() {
  HalfLatticeSums s;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 0; ++y) {
      if (x == 0 && y == 0) continue;
      const double r2 = x * x + y * y, w = weight_r2(r2, kRe);
      if (y == 0)
        s.own_row += w;
      else
        s.below += w * -y / r2;
    }
  return s;
}

// The block, the field and the particles checked: inside (depth >= 4: the particle, its
// neighbours and theirs have full neighbourhoods, which cmps's minima need) and on the top row
// away from the side walls (its neighbourhood is the lower half-lattice with its own row).
struct LatticeCase {
  Block b = make_block(kNx, kNy, kD0, 0.0, 1);
  NeighborList list = neighbors_within(b.p, kRe *kD0 * 1.01);
  MpsConstants c = constants();
  std::vector<double> phi;
  std::vector<std::size_t> inside, top;
  LatticeCase() {
    for (std::size_t i = 0; i < b.p.n_owned; ++i) {
      phi.push_back(kA * b.p.x[i] + kB * b.p.y[i] + kP0);
      if (b.depth(i) >= 4) inside.push_back(i);
      if (b.row[i] == kNy - 1 && b.col[i] >= 2 && b.col[i] <= kNx - 3) top.push_back(i);
    }
  }
  bool on_top(std::size_t i) const { return b.row[i] == kNy - 1; }
  std::vector<std::size_t> checked() const {
    std::vector<std::size_t> all = inside;
    all.insert(all.end(), top.begin(), top.end());
    return all;
  }
};

struct Gradient {
  std::vector<double> x, y;
};

Gradient computed(const LatticeCase &k, GradientForm form) {
  PressureGradient gradient(form, 0.2);
  Gradient g{std::vector<double>(k.b.p.n_owned), std::vector<double>(k.b.p.n_owned)};
  const GhostValueRefresh serial = [](std::vector<double> &) { return 0; };
  EXPECT_EQ(gradient.compute(k.b.p, k.list, k.phi.data(), k.c, serial, g.x.data(), g.y.data()), 0);
  return g;
}

// The hand values, with M = sum_j w r r^T / r^2 (units of d0) and eq. 3's D0 / n0 = 2 / n0.
// Inside, M = (n0 / 2) I by the lattice's symmetry, and sum_j w r / r^2 = 0.
// On the top row: M_yy = n0 / 4 (half the rows off the own row) and M_xx = n0 / 4 + own_row / 2,
// M_xy = 0, and sum_j w r / r^2 = (0, -below) / d0.
//  plain: (2 / n0) M (a, b): the gradient inside; (a (1/2 + own_row / n0), b / 2) on top.
//  min: plain plus (2 / n0) (p_i - p_hat_i) sum_j w r / r^2, zero inside; on top the minimum
//    is the own row's neighbour 2 d0 to the left (|b| > |a|), p_i - p_hat_i = 2 a d0:
//    plain's y less 4 a below / n0, the repulsive part.
//  symmetric: plain plus (2 / n0) 2 p_i sum_j w r / r^2: the gradient inside (the extra sum
//    vanishes), plain's y less 4 p_i below / (n0 d0) on top, about nine times the gradient
//    here (p_i ~ 1e3 Pa).
//  cmps: p_j - p_hat_j is the same number 2 |b| d0 for i and every neighbour inside, so the
//    pair term is a constant whose sum vanishes: zero, not the gradient (see
//    test_conservative_gradient.cpp). The top row is not checked (its neighbours' minima
//    differ row by row).
//  gc: the corrective matrix inverts M, so the gradient exactly, on top too.
struct Expected {
  bool checked;
  double x, y;
};
Expected expected(const LatticeCase &k, GradientForm form, std::size_t i) {
  const double n0 = k.c.n0_density;
  const HalfLatticeSums s = half_lattice_sums();
  if (!k.on_top(i)) {
    if (form == GradientForm::kCmps) return {true, 0.0, 0.0};
    return {true, kA, kB};
  }
  const double plain_x = kA * (0.5 + s.own_row / n0), plain_y = kB / 2.0;
  switch (form) {
    case GradientForm::kPlain:
      return {true, plain_x, plain_y};
    case GradientForm::kLocalMinimum:
      return {true, plain_x, plain_y - 4.0 * kA * s.below / n0};
    case GradientForm::kSymmetric:
      return {true, plain_x, plain_y - 4.0 * k.phi[i] * s.below / (n0 * kD0)};
    case GradientForm::kCmps:
      return {false, 0.0, 0.0};
    case GradientForm::kCorrected:
      return {true, kA, kB};
  }
  return {false, 0.0, 0.0};
}

// Round-off: each sum cancels about 12 terms of size up to |p| w / r ~ 3e5 Pa/m, so its error
// is ~1e-15 of |p| / d0 (the symmetric form's terms carry p_i itself); 1e-10 of it is 3e-5
// Pa/m, while the forms differ by at least 2e2 Pa/m at some checked particle.
double tolerance() {
  return 1e-10 * (kP0 + std::abs(kB) * kNy * kD0) / kD0;
}

// The largest miss of `form`'s result against `truth`'s expectations over the checked particles.
double largest_miss(const LatticeCase &k, const Gradient &g, GradientForm truth) {
  double miss = 0.0;
  for (std::size_t i : k.checked()) {
    const Expected e = expected(k, truth, i);
    if (e.checked) miss = std::max(miss, std::max(std::abs(g.x[i] - e.x), std::abs(g.y[i] - e.y)));
  }
  return miss;
}

void expect_form_matches_hand_values(GradientForm form) {
  const LatticeCase k;
  ASSERT_EQ(k.inside.size(), 32u);
  ASSERT_EQ(k.top.size(), 12u);
  const Gradient g = computed(k, form);
  for (std::size_t i : k.checked()) {
    const Expected e = expected(k, form, i);
    if (!e.checked) continue;
    EXPECT_NEAR(g.x[i], e.x, tolerance()) << name(form) << ", particle " << i << (k.on_top(i) ? " (top)" : "");
    EXPECT_NEAR(g.y[i], e.y, tolerance()) << name(form) << ", particle " << i << (k.on_top(i) ? " (top)" : "");
  }
}

}  // namespace

// The local-minimum sums behind the hand values, so that a mistake there shows as itself.
TEST(PressureGradient, half_lattice_sums_at_re_2_1) {
  const HalfLatticeSums s = half_lattice_sums();
  EXPECT_NEAR(s.own_row, 2.0 * (1.1 + 0.05), 1e-14);  // w(1) = 1.1, w(2) = 0.05
  // (0,-1): 1.1; (+-1,-1): 2 (2.1/sqrt 2 - 1) / 2; (0,-2): 0.05 / 2.
  EXPECT_NEAR(s.below, 1.1 + (2.1 / std::sqrt(2.0) - 1.0) + 0.025, 1e-14);
}

TEST(PressureGradient, min_is_exact_inside_and_repulsive_at_a_flat_surface) {
  expect_form_matches_hand_values(GradientForm::kLocalMinimum);
}

TEST(PressureGradient, plain_is_exact_inside_and_reads_half_the_normal_gradient_at_a_flat_surface) {
  expect_form_matches_hand_values(GradientForm::kPlain);
}

TEST(PressureGradient, symmetric_is_exact_inside_and_carries_p_i_at_a_flat_surface) {
  expect_form_matches_hand_values(GradientForm::kSymmetric);
}

TEST(PressureGradient, cmps_is_blind_to_a_linear_field_inside) {
  expect_form_matches_hand_values(GradientForm::kCmps);
}

TEST(PressureGradient, gc_is_exact_inside_and_at_a_flat_surface) {
  expect_form_matches_hand_values(GradientForm::kCorrected);
}

// What makes the five tests above able to fail: each form's result misses every other form's
// expectations by far more than the tolerance.
TEST(PressureGradient, each_form_fails_every_other_forms_expectations) {
  const LatticeCase k;
  for (GradientForm form : kForms) {
    const Gradient g = computed(k, form);
    for (GradientForm truth : kForms) {
      const double miss = largest_miss(k, g, truth);
      if (truth == form)
        EXPECT_LT(miss, tolerance()) << name(form);
      else
        EXPECT_GT(miss, 1e6 * tolerance()) << name(form) << " against " << name(truth) << "'s values";
    }
  }
}

// cmps asks for its local minima on ghosts once per step, between computing them and the
// sum, and gets them back as the caller left them; the other forms never ask. A failed
// refresh stops the gradient with its error.
TEST(PressureGradient, only_cmps_refreshes_ghosts_and_between_its_stages) {
  const LatticeCase k;
  const std::size_t n = k.b.p.n_owned;
  std::vector<double> minima(n);
  compute_local_minimum(k.b.p, k.list, k.phi.data(), k.c.re_density, minima.data());
  std::vector<double> lone_x(n), lone_y(n);
  compute_cmps_gradient(k.b.p, k.list, k.phi.data(), minima.data(), k.c, lone_x.data(), lone_y.data());
  for (GradientForm form : kForms) {
    PressureGradient gradient(form, 0.2);
    int calls = 0;
    const GhostValueRefresh count = [&](std::vector<double> &values) {
      ++calls;
      EXPECT_EQ(values.size(), k.b.p.size());
      EXPECT_EQ(values, minima);
      return 0;
    };
    std::vector<double> gx(n), gy(n);
    ASSERT_EQ(gradient.compute(k.b.p, k.list, k.phi.data(), k.c, count, gx.data(), gy.data()), 0);
    EXPECT_EQ(calls, form == GradientForm::kCmps ? 1 : 0) << name(form);
    if (form == GradientForm::kCmps) {
      EXPECT_EQ(gx, lone_x);
      EXPECT_EQ(gy, lone_y);
    }
  }
  PressureGradient cmps(GradientForm::kCmps, 0.2);
  std::vector<double> gx(n, -1.0), gy(n, -1.0);
  const GhostValueRefresh failing = [](std::vector<double> &) { return 77; };
  EXPECT_EQ(cmps.compute(k.b.p, k.list, k.phi.data(), k.c, failing, gx.data(), gy.data()), 77);
  EXPECT_EQ(gx, std::vector<double>(n, -1.0));
}
