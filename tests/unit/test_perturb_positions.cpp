// -perturb_positions: bounded, uniform, fluid only, and a function of (seed, id) alone, so
// that an ensemble member is the same run on any number of ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cases/perturb_positions.hpp"

using namespace mpsflume;

namespace {

Particles lattice(std::int64_t n, std::int64_t first_id = 0) {
  Particles p;
  // Position and kind follow the id, as a case builder's lattice does on any rank count.
  for (std::int64_t id = first_id; id < first_id + n; ++id)
    p.push_back(0.01 * static_cast<double>(id % 50), 0.01 * static_cast<double>(id / 50), 0.0, 0.0,
                id % 7 == 0 ? kWall : kFluid, id);
  return p;
}

}  // namespace

TEST(PerturbPositions, ZeroAmplitudeLeavesEveryBitAlone) {
  Particles p = lattice(500), q = lattice(500);
  perturb_fluid_positions(p, 0.0, 3);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    EXPECT_EQ(p.x[i], q.x[i]);
    EXPECT_EQ(p.y[i], q.y[i]);
  }
}

TEST(PerturbPositions, FluidMovesWithinEpsAndWallsStay) {
  const double eps = 1e-4;
  Particles p = lattice(5000), q = lattice(5000);
  perturb_fluid_positions(p, eps, 1);
  double largest = 0.0;
  std::size_t moved = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double dx = p.x[i] - q.x[i], dy = p.y[i] - q.y[i];
    if (p.kind[i] != kFluid) {
      EXPECT_EQ(dx, 0.0);
      EXPECT_EQ(dy, 0.0);
      continue;
    }
    largest = std::max({largest, std::abs(dx), std::abs(dy)});
    moved += dx != 0.0 && dy != 0.0;
  }
  EXPECT_LE(largest, eps);
  // 4286 fluid particles, 8572 uniform draws: the largest comes within 0.1% of eps unless
  // the draws are not spread over [-eps, eps].
  EXPECT_GT(largest, 0.999 * eps);
  EXPECT_EQ(moved, 5000u - 715u);
}

TEST(PerturbPositions, DrawsAreUniformAndCentred) {
  // 20 000 draws in 10 bins: each bin holds 2000 +- 45 (binomial sd); 5 sd is 225.
  int bins[10] = {0};
  double sum = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double u = perturbation_unit(7, k, k % 2);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++bins[static_cast<int>((u + 1.0) * 5.0)];
  }
  for (int b : bins) EXPECT_NEAR(b, n / 10, 225);
  // Mean of 20 000 uniform draws on [-1, 1): sd 0.0041.
  EXPECT_NEAR(sum / n, 0.0, 0.02);
}

TEST(PerturbPositions, DependsOnSeedAndIdOnlyNotOnStorage) {
  // The same particles split over two "ranks", the second stored in reverse, get the same
  // nudges, bit for bit.
  Particles whole = lattice(1000);
  perturb_fluid_positions(whole, 1e-9, 5);
  Particles first = lattice(600, 0), second = lattice(400, 600);
  std::vector<std::size_t> reverse(400);
  for (std::size_t i = 0; i < 400; ++i) reverse[i] = 399 - i;
  PermuteScratch scratch;
  second.permute_owned(reverse, scratch);
  perturb_fluid_positions(first, 1e-9, 5);
  perturb_fluid_positions(second, 1e-9, 5);
  for (std::size_t i = 0; i < 600; ++i) {
    EXPECT_EQ(first.x[i], whole.x[i]);
    EXPECT_EQ(first.y[i], whole.y[i]);
  }
  for (std::size_t i = 0; i < 400; ++i) {
    const auto w = static_cast<std::size_t>(second.id[i]);
    EXPECT_EQ(second.x[i], whole.x[w]);
    EXPECT_EQ(second.y[i], whole.y[w]);
  }
  // Another seed gives other offsets.
  Particles other = lattice(1000);
  perturb_fluid_positions(other, 1e-9, 6);
  std::size_t same = 0;
  for (std::size_t i = 0; i < 1000; ++i) same += other.x[i] == whole.x[i];
  EXPECT_LT(same, 150u);  // the 143 walls, and no fluid particle by chance
}
