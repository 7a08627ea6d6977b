// The explicit stage: owned fluid takes u* = u + dt (nu lap u + g + F_pl) with g along -y, then
// moves by dt u*; walls, dummies, the paddle and ghosts keep their state. The expected values
// are the formulas worked by hand for round inputs, not the kernel re-run.
#include <gtest/gtest.h>

#include <vector>

#include "mps/explicit_stage.hpp"

using namespace mpsflume;

namespace {

constexpr double kDt = 0.01, kNu = 1e-6, kG = 9.81;

}  // namespace

TEST(ExplicitStage, adds_viscosity_gravity_and_drag_to_the_velocity) {
  Particles p;
  p.push_back(0.1, 0.2, 0.5, -0.25, kFluid, 0);
  p.push_back(0.3, 0.4, 0.0, 0.0, kFluid, 1);
  const std::vector<double> lap_u{2000.0, 0.0}, lap_v{-1000.0, 0.0}, drag_x{-0.5, 0.0}, drag_y{0.3, 0.0};
  apply_explicit_forces(p, lap_u.data(), lap_v.data(), drag_x.data(), drag_y.data(), kNu, kG, kDt);
  // First: nu lap = (0.002, -0.001); u += 0.01 (0.002 - 0.5) = -0.00498, v += 0.01 (-0.001 -
  // 9.81 + 0.3) = -0.09511. Second, at rest with nothing but gravity: v = -g dt = -0.0981.
  EXPECT_DOUBLE_EQ(p.u[0], 0.49502);
  EXPECT_DOUBLE_EQ(p.v[0], -0.34511);
  EXPECT_EQ(p.u[1], 0.0);
  EXPECT_DOUBLE_EQ(p.v[1], -0.0981);
  // Velocities only: the positions move in the second call, after the damping zone.
  EXPECT_EQ(p.x[0], 0.1);
  EXPECT_EQ(p.y[0], 0.2);
  move_fluid_by_velocity(p, kDt);
  // r* = r + dt u*: 0.1 + 0.01 0.49502, 0.2 - 0.01 0.34511; the particle that started at
  // rest falls by g dt^2 = 0.000981 (the new velocity moves it, not the old one).
  EXPECT_DOUBLE_EQ(p.x[0], 0.1049502);
  EXPECT_DOUBLE_EQ(p.y[0], 0.1965489);
  EXPECT_EQ(p.x[1], 0.3);
  EXPECT_DOUBLE_EQ(p.y[1], 0.4 - 0.000981);
}

TEST(ExplicitStage, skips_walls_dummies_the_paddle_and_ghosts) {
  Particles p;
  const Kind kinds[] = {kWall, kDummy, kWavemakerWall, kWavemakerDummy};
  for (int k = 0; k < 4; ++k) p.push_back(0.1 * k, 0.2, 0.5, -0.25, kinds[k], k);
  p.resize(5);  // one ghost, fluid: the force arrays hold owned entries only
  p.n_ghost = 1;
  p.kind[4] = kFluid;
  p.x[4] = 0.5;
  p.y[4] = 0.2;
  p.u[4] = 0.5;
  p.v[4] = -0.25;
  const std::vector<double> lap(4, 1000.0), drag(4, 1.0);
  apply_explicit_forces(p, lap.data(), lap.data(), drag.data(), drag.data(), kNu, kG, kDt);
  move_fluid_by_velocity(p, kDt);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(p.x[i], i < 4 ? 0.1 * static_cast<double>(i) : 0.5) << i;
    EXPECT_EQ(p.y[i], 0.2) << i;
    EXPECT_EQ(p.u[i], 0.5) << i;
    EXPECT_EQ(p.v[i], -0.25) << i;
  }
}
