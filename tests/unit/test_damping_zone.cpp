// The flume's absorbing zone: fluid before the zone's start (and at it) keeps its velocity,
// fluid inside is relaxed by 1 / (1 + dt r s^2) with s rising linearly from 0 at the start to
// 1 at the end wall, walls and ghosts are left alone, and a zero rate means no zone.
#include <gtest/gtest.h>

#include "boundary/damping_zone.hpp"

using namespace mpsflume;

namespace {

// dt r = 2: the relaxation term is 2 s^2, so the factors at s = 1/2 and s = 1 are 1/1.5 and
// 1/3, worked out by hand from the formula rather than by re-running it.
constexpr double kDt = 0.125;
const DampingZone kZone{1.0, 3.0, 16.0};

}  // namespace

TEST(DampingZone, leaves_fluid_before_and_at_its_start_untouched) {
  Particles p;
  p.push_back(0.2, 0.1, 0.3, -0.2, kFluid, 0);
  p.push_back(0.999, 0.1, 0.3, -0.2, kFluid, 1);
  p.push_back(1.0, 0.1, 0.3, -0.2, kFluid, 2);  // the zone is x > start: s = 0 here in any case
  apply_damping_zone(p, kZone, kDt);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    EXPECT_EQ(p.u[i], 0.3) << i;
    EXPECT_EQ(p.v[i], -0.2) << i;
  }
}

TEST(DampingZone, relaxes_by_one_over_one_plus_dt_rate_s_squared) {
  Particles p;
  p.push_back(2.0, 0.1, 0.3, -0.6, kFluid, 0);  // s = 1/2: 1 + 2 (1/4) = 1.5
  p.push_back(3.0, 0.1, 0.3, -0.6, kFluid, 1);  // s = 1, the end wall: 1 + 2 = 3
  p.push_back(1.5, 0.1, 0.3, -0.6, kFluid, 2);  // s = 1/4: 1 + 2 (1/16) = 1.125
  apply_damping_zone(p, kZone, kDt);
  EXPECT_DOUBLE_EQ(p.u[0], 0.3 / 1.5);
  EXPECT_DOUBLE_EQ(p.v[0], -0.6 / 1.5);
  EXPECT_DOUBLE_EQ(p.u[1], 0.1);
  EXPECT_DOUBLE_EQ(p.v[1], -0.2);
  EXPECT_DOUBLE_EQ(p.u[2], 0.3 / 1.125);
  EXPECT_DOUBLE_EQ(p.v[2], -0.6 / 1.125);
  // Velocities only: the position update comes after, from the damped velocity.
  EXPECT_EQ(p.x[0], 2.0);
  EXPECT_EQ(p.y[0], 0.1);
}

TEST(DampingZone, leaves_walls_ghosts_and_a_zero_rate_alone) {
  Particles p;
  p.push_back(2.0, 0.1, 0.3, -0.6, kWall, 0);
  p.push_back(2.5, 0.1, 0.3, -0.6, kWavemakerWall, 1);
  p.push_back(2.0, 0.1, 0.3, -0.6, kFluid, 2);
  p.resize(4);
  p.n_ghost = 1;
  p.x[3] = 2.0;
  p.u[3] = 0.3;
  p.v[3] = -0.6;
  apply_damping_zone(p, DampingZone{1.0, 3.0, 0.0}, kDt);
  EXPECT_EQ(p.u[2], 0.3);
  EXPECT_EQ(p.v[2], -0.6);
  apply_damping_zone(p, kZone, kDt);
  for (std::size_t i : {0, 1, 3}) {
    EXPECT_EQ(p.u[i], 0.3) << i;
    EXPECT_EQ(p.v[i], -0.6) << i;
  }
  EXPECT_DOUBLE_EQ(p.u[2], 0.2);
}
