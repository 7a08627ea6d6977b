// Reordering particles by cell moves whole particles (every field with its id), leaves
// cells contiguous, and leaves every neighbour sum unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <tuple>

#include "mps/cell_order.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

using namespace mpsflume;

namespace {

constexpr double kD0 = 0.01;

// A long, shallow block of particles (40 x 8 lattice, jittered) stored in a shuffled
// order, with every field given a value derived from the id so that a field left behind
// by the permutation is caught.
Particles shuffled_block(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<std::int64_t> ids(320);
  std::iota(ids.begin(), ids.end(), 0);
  std::shuffle(ids.begin(), ids.end(), gen);
  Particles p;
  for (std::int64_t id : ids) {
    const double x = (id % 40) * kD0 + u(gen) * kD0, y = (id / 40) * kD0 + u(gen) * kD0;
    p.push_back(x, y, 0.1 * id, -0.2 * id, static_cast<std::int32_t>(id % 3), id);
  }
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double id = static_cast<double>(p.id[i]);
    p.p[i] = 3.0 * id;
    p.n[i] = 4.0 * id;
    p.free_surface[i] = static_cast<std::uint8_t>(p.id[i] % 2);
    p.permeable[i] = static_cast<std::uint8_t>(p.id[i] % 5 == 0);
    p.row[i] = static_cast<PetscInt>(7 * p.id[i]);
  }
  return p;
}

using Record =
    std::tuple<double, double, double, double, double, double, std::int32_t, std::uint8_t, std::uint8_t, PetscInt>;

std::map<std::int64_t, Record> records(const Particles &p) {
  std::map<std::int64_t, Record> r;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    r[p.id[i]] =
        Record{p.x[i], p.y[i], p.u[i], p.v[i], p.p[i], p.n[i], p.kind[i], p.free_surface[i], p.permeable[i], p.row[i]};
  return r;
}

}  // namespace

TEST(CellOrder, moves_every_field_with_its_particle) {
  Particles p = shuffled_block(3);
  const auto before = records(p);
  CellOrder order;
  order.apply(p, -0.05, -0.05, kD0);
  ASSERT_EQ(p.n_owned, before.size());
  EXPECT_EQ(records(p), before);
}

TEST(CellOrder, cells_come_in_rows_then_ids) {
  Particles p = shuffled_block(5);
  const double cell = 2.0 * kD0, ox = -0.05, oy = -0.05;
  CellOrder order;
  order.apply(p, ox, oy, cell);
  // Cells of 2 d0 hold about four particles: rows of cells from the bottom, x fastest.
  auto key = [&](std::size_t i) {
    return std::make_tuple(std::floor((p.y[i] - oy) / cell), std::floor((p.x[i] - ox) / cell), p.id[i]);
  };
  for (std::size_t i = 1; i < p.n_owned; ++i) EXPECT_LT(key(i - 1), key(i)) << "at storage position " << i;
}

// The neighbour list is ordered by cell and id, not by storage, so the number density
// of each particle is bitwise the same before and after reordering.
TEST(CellOrder, leaves_neighbour_sums_bitwise_unchanged) {
  Particles p = shuffled_block(11);
  const double re = 2.1 * kD0, radius = 4.6 * kD0;
  NeighborGrid grid;
  NeighborList list;
  grid.build(p, -0.05, -0.05, radius, list);
  std::vector<double> n(p.n_owned);
  compute_number_density(p, list, re, n);
  std::map<std::int64_t, double> before;
  for (std::size_t i = 0; i < p.n_owned; ++i) before[p.id[i]] = n[i];

  CellOrder order;
  order.apply(p, -0.05, -0.05, radius);
  grid.build(p, -0.05, -0.05, radius, list);
  compute_number_density(p, list, re, n);
  for (std::size_t i = 0; i < p.n_owned; ++i) EXPECT_EQ(n[i], before[p.id[i]]) << "id " << p.id[i];
}
