// The corrector: owned fluid takes du = -(dt / rho) <grad p> on its velocity and dt du on its
// position (the predictor already moved it by dt u*); walls, dummies, the paddle and ghosts
// keep their state.
#include <gtest/gtest.h>

#include <vector>

#include "mps/corrector.hpp"

using namespace mpsflume;

TEST(Corrector, moves_fluid_by_the_pressure_gradient_change_only) {
  const double dt = 0.01, rho = 1000.0;
  Particles p;
  p.push_back(0.1, 0.2, 0.5, -0.25, kFluid, 0);
  p.push_back(0.3, 0.4, 0.0, 0.0, kFluid, 1);
  const std::vector<double> gx{2000.0, -4000.0}, gy{-500.0, 9810.0};
  apply_pressure_correction(p, gx.data(), gy.data(), dt, rho);
  // s = dt / rho = 1e-5: du = -0.02, dv = 0.005 for the first; 0.04, -0.0981 for the second.
  EXPECT_DOUBLE_EQ(p.u[0], 0.5 - 0.02);
  EXPECT_DOUBLE_EQ(p.v[0], -0.25 + 0.005);
  EXPECT_DOUBLE_EQ(p.x[0], 0.1 - 0.01 * 0.02);  // not 0.1 + dt u^{k+1}: u* already moved it
  EXPECT_DOUBLE_EQ(p.y[0], 0.2 + 0.01 * 0.005);
  EXPECT_DOUBLE_EQ(p.u[1], 0.04);
  EXPECT_DOUBLE_EQ(p.v[1], -0.0981);
  EXPECT_DOUBLE_EQ(p.x[1], 0.3 + 0.01 * 0.04);
  EXPECT_DOUBLE_EQ(p.y[1], 0.4 - 0.01 * 0.0981);
}

TEST(Corrector, skips_walls_dummies_the_paddle_and_ghosts) {
  Particles p;
  const Kind kinds[] = {kWall, kDummy, kWavemakerWall, kWavemakerDummy};
  for (int k = 0; k < 4; ++k) p.push_back(0.1 * k, 0.2, 0.5, -0.25, kinds[k], k);
  p.resize(5);  // one ghost, fluid: the gradient arrays hold owned entries only
  p.n_ghost = 1;
  p.x[4] = 0.5;
  p.u[4] = 0.5;
  const std::vector<double> gx(4, 2000.0), gy(4, -500.0);
  apply_pressure_correction(p, gx.data(), gy.data(), 0.01, 1000.0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.x[i], 0.1 * static_cast<double>(i)) << i;
    EXPECT_EQ(p.y[i], 0.2) << i;
    EXPECT_EQ(p.u[i], 0.5) << i;
    EXPECT_EQ(p.v[i], -0.25) << i;
  }
  EXPECT_EQ(p.x[4], 0.5);
  EXPECT_EQ(p.u[4], 0.5);
}
