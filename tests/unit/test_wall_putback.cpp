// The flume's wall put-back: fluid below a flat or a sloping bed goes back onto the bed line
// with the part of its velocity into the bed removed and the tangential part kept, fluid
// behind the paddle face goes onto it at least at the paddle's speed, each put-back is
// counted, and fluid on the water side, walls and ghosts are left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary/wall_putback.hpp"

using namespace mpsflume;

namespace {

constexpr double kSlope = 0.1;
// The nearest point on a segment 11 m long carries a rounding of about 1e-15 m, which over a
// depth of a few mm tilts the normal by about 1e-13: velocities are compared to this.
constexpr double kTilt = 1e-12;

// Flat bottom y = 0 to the toe at x = 1, a 1/10 slope to the end wall at x = 3 (y = 0.2),
// the paddle's top at y = 0.5; the polyline runs from far behind the paddle to far above the
// end wall, as build_flume_case lays it.
FlumeLayout flat_then_slope() {
  FlumeLayout L;
  L.d0 = 0.01;
  L.x_toe = 1.0;
  L.slope = kSlope;
  L.x_end = 3.0;
  L.wall_top = 0.5;
  L.poly_x = {-10.0, 1.0, 3.0, 3.0};
  L.poly_y = {0.0, 0.0, 0.2, 10.0};
  return L;
}

}  // namespace

TEST(WallPutback, puts_fluid_below_the_flat_bed_on_it_and_stops_it_going_down) {
  const FlumeLayout L = flat_then_slope();
  Particles p;
  p.push_back(0.5, -0.004, 0.3, -0.2, kFluid, 0);  // moving into the bed
  p.push_back(0.6, -0.003, 0.3, 0.2, kFluid, 1);   // already leaving it
  EXPECT_EQ(put_fluid_back_on_walls(p, L, PaddleFace{}), 2);
  EXPECT_NEAR(p.x[0], 0.5, 1e-14);
  EXPECT_NEAR(p.y[0], 0.0, 1e-14);
  EXPECT_NEAR(p.u[0], 0.3, kTilt);  // along the bed: kept
  EXPECT_NEAR(p.v[0], 0.0, kTilt);
  EXPECT_NEAR(p.y[1], 0.0, 1e-14);
  EXPECT_EQ(p.u[1], 0.3);  // a normal part out of the bed is not touched
  EXPECT_EQ(p.v[1], 0.2);
}

TEST(WallPutback, puts_fluid_below_the_slope_on_it_along_the_normal) {
  const FlumeLayout L = flat_then_slope();
  const double x0 = 2.0, y0 = kSlope * (x0 - 1.0) - 0.005, u0 = 0.1, v0 = -0.3;
  Particles p;
  p.push_back(x0, y0, u0, v0, kFluid, 0);
  EXPECT_EQ(put_fluid_back_on_walls(p, L, PaddleFace{}), 1);
  const double norm = std::sqrt(1.0 + kSlope * kSlope);
  const double nx = -kSlope / norm, ny = 1.0 / norm, tx = 1.0 / norm, ty = kSlope / norm;
  // On the line, moved along its normal by the depth below it (0.005 cos(atan 0.1)).
  EXPECT_NEAR(p.y[0], kSlope * (p.x[0] - 1.0), 1e-14);
  const double moved = 0.005 / norm;
  EXPECT_NEAR(p.x[0] - x0, moved * nx, 1e-14);
  EXPECT_NEAR(p.y[0] - y0, moved * ny, 1e-14);
  // Velocity: no part into the slope left, the part along it as it was.
  EXPECT_NEAR(p.u[0] * nx + p.v[0] * ny, 0.0, kTilt);
  EXPECT_NEAR(p.u[0] * tx + p.v[0] * ty, u0 * tx + v0 * ty, kTilt);
}

TEST(WallPutback, leaves_fluid_above_the_bed_walls_and_ghosts_alone) {
  const FlumeLayout L = flat_then_slope();
  Particles p;
  p.push_back(0.5, 0.001, 0.3, -0.2, kFluid, 0);                 // just above the flat bottom
  p.push_back(2.0, kSlope * 1.0 + 0.001, 0.1, -0.3, kFluid, 1);  // just above the slope
  p.push_back(0.5, -0.005, 0.0, 0.0, kWall, 2);                  // the bed's own rows
  p.push_back(2.0, 0.05, 0.0, 0.0, kDummy, 3);
  p.resize(5);
  p.n_ghost = 1;
  p.x[4] = 0.7;
  p.y[4] = -0.004;
  p.v[4] = -0.2;
  const Particles before = p;
  EXPECT_EQ(put_fluid_back_on_walls(p, L, PaddleFace{}), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i], before.x[i]) << i;
    EXPECT_EQ(p.y[i], before.y[i]) << i;
    EXPECT_EQ(p.u[i], before.u[i]) << i;
    EXPECT_EQ(p.v[i], before.v[i]) << i;
  }
}

TEST(WallPutback, puts_fluid_behind_the_paddle_on_its_face_at_least_at_its_speed) {
  const FlumeLayout L = flat_then_slope();
  const PaddleFace paddle{0.1, 0.25};
  Particles p;
  p.push_back(0.05, 0.2, 0.0, -0.1, kFluid, 0);     // behind the face: onto it, at its speed
  p.push_back(0.08, 0.2, 0.4, -0.1, kFluid, 1);     // behind it but faster: keeps its speed
  p.push_back(0.05, 0.6, 0.0, -0.1, kFluid, 2);     // above the paddle's top: nothing to cross
  p.push_back(0.05, -0.003, 0.0, -0.1, kFluid, 3);  // behind the face and in the bed: both
  EXPECT_EQ(put_fluid_back_on_walls(p, L, paddle), 4);
  EXPECT_EQ(p.x[0], 0.1);
  EXPECT_EQ(p.u[0], 0.25);
  EXPECT_EQ(p.v[0], -0.1);
  EXPECT_EQ(p.x[1], 0.1);
  EXPECT_EQ(p.u[1], 0.4);
  EXPECT_EQ(p.x[2], 0.05);
  EXPECT_EQ(p.u[2], 0.0);
  EXPECT_NEAR(p.x[3], 0.1, 1e-14);
  EXPECT_NEAR(p.y[3], 0.0, 1e-14);
  EXPECT_NEAR(p.u[3], 0.25, kTilt);
  EXPECT_NEAR(p.v[3], 0.0, kTilt);
}

namespace {

PetscErrorCode read_wall_putback(WallPutback &w) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_SELF, nullptr, "Wall put-back test", nullptr);
  PetscCall(w.read_options(PetscOptionsObject));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

}  // namespace

TEST(WallPutback, is_on_by_default_and_off_with_the_key) {
  WallPutback defaults;
  ASSERT_EQ(read_wall_putback(defaults), 0);
  EXPECT_TRUE(defaults.on());
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-wall_reflection", "false"), 0);
  WallPutback off;
  const PetscErrorCode read = read_wall_putback(off);
  PetscOptionsClearValue(nullptr, "-wall_reflection");
  ASSERT_EQ(read, 0);
  EXPECT_FALSE(off.on());
}

// Two steps of put-backs add up and go into the checkpoint under their name; a restart's total
// is counted on rank 0 only, so that the sum over the ranks is the checkpoint's, and the steps
// after it add to it.
TEST(WallPutback, counts_put_backs_over_steps_and_continues_a_restored_total_once) {
  const FlumeLayout L = flat_then_slope();
  WallPutback w;
  Particles p;
  p.push_back(0.5, -0.004, 0.0, -0.2, kFluid, 0);  // below the bed
  p.push_back(0.6, 0.05, 0.0, 0.0, kFluid, 1);     // in the water: left alone
  w.apply(p, L, PaddleFace{});
  p.y[0] = -0.002;
  w.apply(p, L, PaddleFace{0.55, 0.0});  // behind the paddle face as well: two more
  std::int64_t total = -1;
  ASSERT_EQ(w.total(PETSC_COMM_SELF, &total), 0);
  EXPECT_EQ(total, 3);
  H5State saved;
  CheckpointContext root, other;
  root.comm = other.comm = PETSC_COMM_SELF;
  root.path = other.path = "ck.h5";
  other.rank = 1;
  ASSERT_EQ(w.save_state(root, saved), 0);
  EXPECT_EQ(saved.ints.at("wall_reflections"), 3);

  WallPutback restored_root, restored_other;
  saved.ints["wall_reflections"] = 11;
  ASSERT_EQ(restored_root.restore_state(root, saved), 0);
  ASSERT_EQ(restored_other.restore_state(other, saved), 0);
  ASSERT_EQ(restored_root.total(PETSC_COMM_SELF, &total), 0);
  EXPECT_EQ(total, 11);
  ASSERT_EQ(restored_other.total(PETSC_COMM_SELF, &total), 0);
  EXPECT_EQ(total, 0);
  p.y[0] = 0.01;  // in the water, on the paddle's face: stays
  p.y[1] = -0.001;
  restored_root.apply(p, L, PaddleFace{0.55, 0.0});
  ASSERT_EQ(restored_root.total(PETSC_COMM_SELF, &total), 0);
  EXPECT_EQ(total, 12);
}

TEST(WallPutback, a_checkpoint_without_the_count_is_an_error) {
  WallPutback w;
  ASSERT_EQ(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), 0);
  CheckpointContext ctx;
  ctx.path = "ck.h5";
  const PetscErrorCode restored = w.restore_state(ctx, H5State{});
  ASSERT_EQ(PetscPopErrorHandler(), 0);
  EXPECT_EQ(restored, PETSC_ERR_FILE_UNEXPECTED);
}
