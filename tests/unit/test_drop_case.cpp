// The elliptical drop's start: a lattice circle in the straining flow, with no walls.
#include <gtest/gtest.h>

#include <cmath>

#include "cases/drop_case.hpp"

using namespace mpsflume;

TEST(DropCase, is_a_lattice_circle_of_fluid_in_the_straining_flow) {
  MpsParams mps;
  mps.d0 = 0.05;
  DropParams drop;
  drop.radius = 1.0;
  drop.strain_rate = 100.0;
  Particles p;
  CaseGeometry g;
  ASSERT_EQ(build_drop_case(PETSC_COMM_SELF, drop, mps, p, g), 0);
  // Lattice nodes with i^2 + j^2 <= 20^2, counted here by brute force: the number of
  // integer points in a disc of radius 20 (Gauss's circle problem), 1257, is pi 400 = 1256.6
  // within the O(r) boundary term.
  std::size_t expected = 0;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i) expected += (i * i + j * j <= 400) ? 1 : 0;
  ASSERT_EQ(p.n_owned, expected);
  EXPECT_NEAR(p.n_owned * mps.d0 * mps.d0, M_PI * drop.radius * drop.radius, 2 * M_PI * drop.radius * mps.d0);
  bool centre = false;
  double ymax = -1e9, ymin = 1e9, sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    EXPECT_EQ(p.kind[i], kFluid);
    EXPECT_LE(std::hypot(p.x[i], p.y[i]), drop.radius * (1 + 1e-12));
    EXPECT_DOUBLE_EQ(p.u[i], -drop.strain_rate * p.x[i]);
    EXPECT_DOUBLE_EQ(p.v[i], drop.strain_rate * p.y[i]);
    centre = centre || (p.x[i] == 0.0 && p.y[i] == 0.0);
    ymax = std::max(ymax, p.y[i]);
    ymin = std::min(ymin, p.y[i]);
    sx += p.x[i];
    sy += p.y[i];
  }
  EXPECT_TRUE(centre) << "a particle at the centre, where the pressure is compared";
  // The step cap's speed is the rim's at the start, A0 R, reached by the lattice's top node.
  double fastest = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) fastest = std::max(fastest, std::hypot(p.u[i], p.v[i]));
  EXPECT_NEAR(g.reference_speed, drop.strain_rate * drop.radius, 1e-12);
  EXPECT_NEAR(fastest, g.reference_speed, 1e-9);
  // Nodes on the circle belong to the drop: the extent is 2 R exactly, about the centre.
  EXPECT_NEAR(ymax, drop.radius, 1e-12);
  EXPECT_NEAR(ymin, -drop.radius, 1e-12);
  EXPECT_NEAR(sx, 0.0, 1e-9);
  EXPECT_NEAR(sy, 0.0, 1e-9);
  // The domain holds the drop at rest and stretched to b = 4 R.
  EXPECT_TRUE(g.box.contains(0.0, 3.99 * drop.radius) && g.box.contains(0.0, -3.99 * drop.radius));
  EXPECT_TRUE(g.box.contains(1.2 * drop.radius, 0.0) && g.box.contains(-1.2 * drop.radius, 0.0));
}
