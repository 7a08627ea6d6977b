// The collision model as a step applies it: fluid pairs closer than the distance that approach
// exchange -(1 + e)/2 of their approach speed along the line of centres (equal masses; walls do
// not move), and each fluid particle moves on by dt times its velocity change. Every expected
// value is the impulse worked by hand for a pair on round coordinates.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mps/collision_model.hpp"

using namespace mpsflume;

namespace {

constexpr double kDistance = 0.005, kRestitution = 0.2, kDt = 0.001;

// A list that makes each owned particle a neighbour of every other particle (owned or ghost),
// as the grid would at any radius above the pairs' distances.
NeighborList all_pairs(const Particles &p) {
  NeighborList list;
  list.offset.push_back(0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i) list.nbr.push_back(static_cast<std::int32_t>(j));
    list.offset.push_back(static_cast<std::int64_t>(list.nbr.size()));
  }
  list.radius = 1.0;
  return list;
}

}  // namespace

TEST(CollisionModel, head_on_fluid_pair_exchanges_momentum) {
  Particles p;
  p.push_back(0.0, 0.0, 1.0, 0.0, kFluid, 0);
  p.push_back(0.004, 0.0, -1.0, 0.0, kFluid, 1);
  std::vector<double> u(2), v(2);
  apply_collision_model(p, all_pairs(p), kDistance, kRestitution, kDt, u.data(), v.data());
  // r = 0.004 < 0.005; approach speed 2 for each; impulse (1 + 0.2) / 2 * 2 = 1.2 along the
  // line of centres: u_0 = 1 - 1.2, u_1 = -1 + 1.2. The pair's momentum stays 0.
  EXPECT_DOUBLE_EQ(p.u[0], -0.2);
  EXPECT_DOUBLE_EQ(p.u[1], 0.2);
  EXPECT_EQ(p.v[0], 0.0);
  EXPECT_EQ(p.v[1], 0.0);
  // Positions move by dt times the change, -1.2 and +1.2: the pair opens by 2.4 dt.
  EXPECT_DOUBLE_EQ(p.x[0], -0.0012);
  EXPECT_DOUBLE_EQ(p.x[1], 0.0052);
  EXPECT_EQ(p.y[0], 0.0);
  // The scratch keeps the new velocities.
  EXPECT_EQ(u[0], p.u[0]);
  EXPECT_EQ(u[1], p.u[1]);
}

TEST(CollisionModel, oblique_hit_on_a_wall_acts_along_the_line_of_centres) {
  Particles p;
  p.push_back(0.0, 0.0, 1.0, 0.0, kFluid, 0);
  p.push_back(0.0024, 0.0032, 0.0, 0.0, kWall, 1);  // r = 0.004 along (0.6, 0.8)
  std::vector<double> u(2), v(2);
  apply_collision_model(p, all_pairs(p), kDistance, kRestitution, kDt, u.data(), v.data());
  // Approach 1 * 0.6 = 0.6; impulse 0.6 * 0.6 = 0.36 along (0.6, 0.8), all on the fluid
  // particle's own side of the sum (the wall does not move): u = 1 - 0.216, v = -0.288.
  EXPECT_DOUBLE_EQ(p.u[0], 0.784);
  EXPECT_DOUBLE_EQ(p.v[0], -0.288);
  EXPECT_DOUBLE_EQ(p.x[0], -0.000216);
  EXPECT_DOUBLE_EQ(p.y[0], -0.000288);
  EXPECT_EQ(p.x[1], 0.0024);
  EXPECT_EQ(p.y[1], 0.0032);
  EXPECT_EQ(p.u[1], 0.0);
  EXPECT_EQ(p.v[1], 0.0);
}

TEST(CollisionModel, leaves_receding_and_distant_pairs_and_ghosts_alone) {
  Particles p;
  p.push_back(0.0, 0.0, -1.0, 0.0, kFluid, 0);  // with 1: closer than the distance, receding
  p.push_back(0.004, 0.0, 1.0, 0.0, kFluid, 1);
  p.push_back(1.0, 0.0, 1.0, 0.0, kFluid, 2);  // with 3: approaching, but 0.006 apart
  p.push_back(1.006, 0.0, -1.0, 0.0, kFluid, 3);
  std::vector<double> u(4), v(4);
  apply_collision_model(p, all_pairs(p), kDistance, kRestitution, kDt, u.data(), v.data());
  const double x0[] = {0.0, 0.004, 1.0, 1.006}, u0[] = {-1.0, 1.0, 1.0, -1.0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.x[i], x0[i]) << i;
    EXPECT_EQ(p.u[i], u0[i]) << i;
  }

  // A ghost approaching an owned particle: the owned one takes the head-on impulse 1.2, the
  // ghost is its owner's to move.
  Particles q;
  q.push_back(0.0, 0.0, 1.0, 0.0, kFluid, 0);
  q.resize(2);
  q.n_ghost = 1;
  q.kind[1] = kFluid;
  q.x[1] = 0.004;
  q.u[1] = -1.0;
  std::vector<double> uq(1), vq(1);
  apply_collision_model(q, all_pairs(q), kDistance, kRestitution, kDt, uq.data(), vq.data());
  EXPECT_DOUBLE_EQ(q.u[0], -0.2);
  EXPECT_DOUBLE_EQ(q.x[0], -0.0012);
  EXPECT_EQ(q.x[1], 0.004);
  EXPECT_EQ(q.u[1], -1.0);
}
