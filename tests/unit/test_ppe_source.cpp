// The paper's Poisson sources, standard (eq. 11) and mixed (Tanaka & Masunaga), as a run
// chooses them (ppe_source_function), on uniformly compressed lattices whose number density
// and velocity divergence are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"
#include "solver/ppe_source.hpp"

using namespace mpsflume;

namespace {

constexpr double kD0 = 0.01;
// Lattice neighbours strictly within re = 2.1 d0 (4 at d0, 4 at sqrt 2 d0, 4 at 2 d0); the
// same 12 at every spacing s between re / sqrt 5 = 0.94 d0 and re / 2 = 1.05 d0.
constexpr int kNeighbours = 12;

// (2m+1)^2 fluid particles of spacing s centred on the origin, particle 0 the centre, moving
// with u = -rate r (uniform compression).
Particles make_lattice(int m, double spacing, double rate) {
  Particles p;
  std::int64_t id = 0;
  p.push_back(0.0, 0.0, 0.0, 0.0, kFluid, id++);
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b) {
      if (a == 0 && b == 0) continue;
      const double x = a * spacing, y = b * spacing;
      p.push_back(x, y, -rate * x, -rate * y, kFluid, id++);
    }
  return p;
}

NeighborList neighbors_of(const Particles &p, double radius) {
  NeighborGrid grid;
  NeighborList list;
  grid.build(p, -1.0, -1.0, radius, list);
  return list;
}

// A lattice compressed to spacing s keeps its neighbours and every w + 1 = re / r grows by
// d0 / s, so n(s) = (d0 / s) (n0 + N) - N: n(s) - n0 = (d0 / s - 1) (n0 + N).
double compressed_number_density(const MpsConstants &c, double spacing) {
  return kD0 / spacing * (c.n0_density + kNeighbours) - kNeighbours;
}

struct Step {
  MpsConstants c;
  std::vector<double> n_start, n_star, divergence;
  PpeSourceInputs in;
};

// The start of the step a lattice at 0.98 d0, the predicted state one at 0.97 d0 still closing
// in at u* = -rate r. On the predicted lattice sum_j w r (x) r / r^2 = (n* / 2) I by
// symmetry, so <div u*> = (D0 / n0) sum_j (u_j - u_i) . r w / r^2 = -rate (n* / n0) tr I
// = -2 rate n* / n0, not the exact -2 rate: the MPS divergence scales with the compression.
constexpr double kStartSpacing = 0.98 * kD0, kStarSpacing = 0.97 * kD0, kRate = 10.0;

Step make_step() {
  Step s;
  MpsParams params;
  params.d0 = kD0;
  s.c = make_mps_constants(params);
  const Particles start = make_lattice(3, kStartSpacing, kRate), star = make_lattice(3, kStarSpacing, kRate);
  const double radius = 2.1 * kD0 * 1.01;
  const NeighborList start_list = neighbors_of(start, radius), star_list = neighbors_of(star, radius);
  s.n_start.resize(start.n_owned);
  s.n_star.resize(star.n_owned);
  s.divergence.resize(star.n_owned);
  compute_number_density(start, start_list, s.c.re_density, s.n_start);
  compute_number_density(star, star_list, s.c.re_density, s.n_star);
  compute_divergence(star, star_list, s.c, s.divergence.data());
  s.in.density = 1000.0;
  s.in.dt = 1e-3;
  s.in.relaxation = 0.5;
  s.in.n_start = s.n_start.data();
  s.in.n_star = s.n_star.data();
  s.in.divergence = s.divergence.data();
  return s;
}

// gamma (rho / dt^2) (n - n0) / n0 for a lattice at spacing s.
double density_term(const Step &s, double spacing) {
  return s.in.relaxation * s.in.density / (s.in.dt * s.in.dt) * (kD0 / spacing - 1.0) * (s.c.n0_density + kNeighbours) /
         s.c.n0_density;
}

// -(rho / dt) <div u*> with the divergence above.
double divergence_term(const Step &s) {
  return -s.in.density / s.in.dt * (-2.0 * kRate * compressed_number_density(s.c, kStarSpacing) / s.c.n0_density);
}

double standard_by_hand(const Step &s) {
  return density_term(s, kStarSpacing);
}
double mixed_by_hand(const Step &s) {
  return divergence_term(s) + density_term(s, kStartSpacing);
}

// Sums of 12 terms of order one and their difference from n0 (0.4 to 0.6 of it): round-off
// is ~1e-14 of the source; 1e-10 of it still fails a swapped source, state or term by 15 % or
// more (standard 4.4e7, mixed 5.1e7, its density term alone 2.9e7).
constexpr double kRelativeTolerance = 1e-10;

double source_at_centre(PpeSource form, const Step &s) {
  std::vector<double> b(s.n_star.size());
  ppe_source_function(form)(b.size(), s.c, s.in, b.data());
  return b[0];
}

}  // namespace

// The closed forms the sources are checked against, from the operators themselves.
TEST(PpeSource, compressed_lattice_number_density_and_divergence_match_closed_forms) {
  const Step s = make_step();
  EXPECT_NEAR(s.n_start[0], compressed_number_density(s.c, kStartSpacing), 1e-13 * s.c.n0_density);
  EXPECT_NEAR(s.n_star[0], compressed_number_density(s.c, kStarSpacing), 1e-13 * s.c.n0_density);
  EXPECT_NEAR(compressed_number_density(s.c, kD0), s.c.n0_density, 1e-13 * s.c.n0_density);
  const double div = -2.0 * kRate * compressed_number_density(s.c, kStarSpacing) / s.c.n0_density;
  EXPECT_NEAR(s.divergence[0], div, 1e-12 * std::abs(div));
}

// standard, eq. 11 relaxed: gamma (rho / dt^2) (n* - n0) / n0 from the predicted state alone.
TEST(PpeSource, standard_is_the_predicted_number_density_deviation) {
  const Step s = make_step();
  EXPECT_FALSE(ppe_source_needs(PpeSource::kStandard).n_start);
  EXPECT_FALSE(ppe_source_needs(PpeSource::kStandard).divergence);
  const double b = source_at_centre(PpeSource::kStandard, s), expected = standard_by_hand(s);
  EXPECT_NEAR(b, expected, kRelativeTolerance * expected);
  EXPECT_GT(std::abs(b - mixed_by_hand(s)), 0.1 * expected) << "standard should not be the mixed source";
}

// mixed: -(rho / dt) <div u*> + gamma (rho / dt^2) (n^k - n0) / n0: the divergence of the
// predicted velocity and the deviation at the start of the step, not at r*.
TEST(PpeSource, mixed_is_the_divergence_and_the_start_of_step_deviation) {
  const Step s = make_step();
  EXPECT_TRUE(ppe_source_needs(PpeSource::kMixed).n_start);
  EXPECT_TRUE(ppe_source_needs(PpeSource::kMixed).divergence);
  const double b = source_at_centre(PpeSource::kMixed, s), expected = mixed_by_hand(s);
  EXPECT_NEAR(b, expected, kRelativeTolerance * expected);
  EXPECT_GT(std::abs(b - standard_by_hand(s)), 0.1 * expected) << "mixed should not be the standard source";
  EXPECT_GT(std::abs(b - density_term(s, kStartSpacing)), 0.1 * expected) << "the divergence term is missing";
  EXPECT_GT(std::abs(b - (divergence_term(s) + density_term(s, kStarSpacing))), 0.1 * expected)
      << "the density term should read n^k, not n*";
}
