// Active absorption at the paddle: the correction law, its filter and drift term on synthetic
// elevation series, and the target elevation the paddle compares with.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "waves/cnoidal_wave.hpp"
#include "waves/paddle_absorption.hpp"
#include "waves/piston_wavemaker.hpp"
#include "waves/solitary_wave.hpp"

namespace mpsflume {
namespace {

constexpr double kG = 9.81;
constexpr double kH = 0.25;

TEST(PaddleAbsorption, NoCorrectionWhenTheMeasuredElevationIsTheTarget) {
  PaddleAbsorber a(kG, kH, 0.05, 3.0, 10.0);
  for (int n = 0; n < 1000; ++n) {
    a.observe(0.0, 1e-3);
    a.advance(1e-3);
  }
  EXPECT_EQ(a.displacement(), 0.0);
  EXPECT_EQ(a.velocity(), 0.0);
  EXPECT_EQ(a.correction_velocity(), 0.0);
}

// A wave travelling towards the paddle (in -x) with elevation e > 0 carries u = -sqrt(g/h) e:
// the paddle must move back (u < 0) with it, by exactly the shallow-water speed.
TEST(PaddleAbsorption, AWaveAboveTheTargetPullsThePaddleBackAtTheShallowWaterSpeed) {
  EXPECT_DOUBLE_EQ(absorption_velocity(kG, kH, 0.01), -std::sqrt(kG / kH) * 0.01);
  EXPECT_DOUBLE_EQ(absorption_velocity(kG, kH, -0.02), std::sqrt(kG / kH) * 0.02);
  PaddleAbsorber a(kG, kH, 0.0, 0.0, 0.0);  // no filter, no drift term: X_c is the plain integral
  a.observe(0.01, 1e-3);
  a.advance(2e-3);
  EXPECT_DOUBLE_EQ(a.velocity(), -std::sqrt(kG / kH) * 0.01);
  EXPECT_DOUBLE_EQ(a.displacement(), -std::sqrt(kG / kH) * 0.01 * 2e-3);
}

// Backward Euler of y' = (1 - y) / tau from 0 gives exactly y_n = 1 - (1 + dt/tau)^-n, and
// that tends to 1 - exp(-t/tau) with an error below (dt/tau) for any n.
TEST(PaddleAbsorption, TheFilterFollowsAStepAsTheBackwardEulerLag) {
  const double tau = 0.05, dt = 1e-3;
  PaddleAbsorber a(kG, kH, tau, 0.0, 0.0);
  for (int n = 1; n <= 200; ++n) {
    a.observe(1.0, dt);
    const double exact_discrete = 1.0 - std::pow(1.0 + dt / tau, -n);
    // 1e-13: 200 rounded recurrences against one pow.
    EXPECT_NEAR(-a.correction_velocity() / std::sqrt(kG / kH), exact_discrete, 1e-13) << n;
    EXPECT_NEAR(exact_discrete, 1.0 - std::exp(-n * dt / tau), dt / tau) << n;
  }
}

// A constant bias B of the measured surface: the mean filter takes it off as B exp(-t/tau_m)
// (backward Euler: B (1 + dt/tau_m)^-n exactly, without the low-pass), so the correction
// velocity it causes decays instead of driving the paddle away at sqrt(g/h) B for ever.
TEST(PaddleAbsorption, TheMeanFilterTakesAConstantBiasOff) {
  const double bias = 0.005, dt = 1e-3, tau_m = 3.0;
  PaddleAbsorber a(kG, kH, 0.0, tau_m, 0.0);
  for (int n = 1; n <= 9000; ++n) {
    a.observe(bias, dt);
    // 1e-15 m: 9000 rounded recurrences of a value ~5e-3.
    ASSERT_NEAR(a.state().error_filtered, bias * std::pow(1.0 + dt / tau_m, -n), 1e-15) << n;
  }
  EXPECT_LT(std::fabs(a.correction_velocity()), 0.06 * std::sqrt(kG / kH) * bias);  // e^-3 = 0.050
}

TEST(PaddleAbsorption, ADryGaugeLeavesTheFilterAsItWas) {
  PaddleAbsorber a(kG, kH, 0.05, 3.0, 10.0);
  a.observe(0.01, 1e-3);
  const double before = a.correction_velocity();
  a.observe(std::numeric_limits<double>::quiet_NaN(), 1e-3);
  EXPECT_EQ(a.correction_velocity(), before);
}

// With no error left, the restoring term returns X_c to the target path as
// X0 (1 + dt/tau_d)^-n, i.e. exp(-t/tau_d) to within dt/tau_d, monotonically.
TEST(PaddleAbsorption, TheDriftTermReturnsTheCorrectionToTheTargetPath) {
  const double tau_d = 10.0, dt = 0.01, x0 = 0.05;
  PaddleAbsorber a(kG, kH, 0.05, 3.0, tau_d);
  a.restore({0.0, 0.0, x0, 0.0});
  double previous = x0;
  for (int n = 1; n <= 3000; ++n) {
    a.advance(dt);
    EXPECT_NEAR(a.displacement(), x0 * std::pow(1.0 + dt / tau_d, -n), 1e-15) << n;
    EXPECT_LT(a.displacement(), previous);
    EXPECT_GT(a.displacement(), 0.0);
    previous = a.displacement();
  }
  // t = 30 s = 3 tau_d. n ln(1 + a) differs from n a (a = dt/tau_d) by n a^2 / 2 = 1.5e-3.
  EXPECT_NEAR(a.displacement() / x0, std::exp(-3.0), 2e-3 * std::exp(-3.0));
  // The velocity the paddle is given is the displacement's change over the step.
  EXPECT_NEAR(a.velocity(), -a.displacement() / tau_d, 1e-15);
}

// The loop of docs/theory.md: at the face a right-going wave a and a left-going wave b give
// eta = a + b and u = sqrt(g/h) (a - b). A paddle moving at U_target + U_c makes
// a = eta_target + U_c / sqrt(g/h) + b, so it measures eta = eta_target + U_c / sqrt(g/h) + 2 b.
// Closing the loop with the filtered law must converge to U_c = -sqrt(g/h) b, where a =
// eta_target: nothing of b is sent back.
TEST(PaddleAbsorption, TheClosedLoopSendsNothingOfAnIncomingWaveBack) {
  const double c_over_h = std::sqrt(kG / kH), b = 0.004, target = 0.01, dt = 1e-3;
  PaddleAbsorber a(kG, kH, 0.05, 0.0, 0.0);
  for (int n = 0; n < 5000; ++n) {
    const double measured = target + a.correction_velocity() / c_over_h + 2.0 * b;
    a.observe(measured - target, dt);
  }
  const double reflected = target + a.correction_velocity() / c_over_h + b - target;  // a - eta_target
  EXPECT_NEAR(a.correction_velocity(), -c_over_h * b, 1e-12);
  EXPECT_NEAR(reflected, 0.0, 1e-12);
}

// U_c = -G sqrt(g/h) e_f: the gain scales the correction and nothing else, and G = 0 leaves
// the paddle on its target path exactly (X_c = 0 bit for bit), whatever it measures.
TEST(PaddleAbsorption, TheGainScalesTheCorrectionAndZeroGainOnlyMeasures) {
  PaddleAbsorber one(kG, kH, 0.05, 3.0, 10.0), half(kG, kH, 0.05, 3.0, 10.0, 0.5), none(kG, kH, 0.05, 3.0, 10.0, 0.0);
  for (int n = 0; n < 500; ++n) {
    const double e = 0.01 * std::sin(0.02 * n) + 0.003;
    for (PaddleAbsorber *a : {&one, &half, &none}) {
      a->observe(e, 1e-3);
      a->advance(1e-3);
    }
    // The filters see the same series, so the velocities differ by the factor alone (0.5 x is exact).
    EXPECT_EQ(half.correction_velocity(), 0.5 * one.correction_velocity()) << n;
    EXPECT_EQ(none.displacement(), 0.0) << n;
    EXPECT_EQ(none.velocity(), 0.0) << n;
  }
  EXPECT_NE(one.displacement(), 0.0);
}

TEST(PaddleAbsorption, TargetElevationIsZeroForStillWater) {
  PistonWavemaker w(WaveTheory::kNone, 0.0, 1.5, kH, kG);
  EXPECT_EQ(w.target_elevation(0.7), 0.0);
  EXPECT_EQ(w.target_elevation(3.0, 0.02), 0.0);
}

TEST(PaddleAbsorption, TargetElevationIsTheTheorysWaveAtTheMovingPaddle) {
  PistonWavemaker sol(WaveTheory::kSolitary, 0.05, 0.0, kH, kG);
  const SolitaryWave sw = make_solitary_wave(0.05, kH, kG);
  for (double t : {0.2, 0.8, 1.5}) {
    const double x = paddle_position(sw, t);
    EXPECT_DOUBLE_EQ(sol.target_elevation(t), eta(sw, x, t));
    EXPECT_DOUBLE_EQ(sol.target_elevation(t, 0.03), eta(sw, x + 0.03, t));
  }
  // Cnoidal with a ramp of 2 periods: r = (1 - cos(pi t / 2T)) / 2 is exactly 1/2 at t = T.
  const double T = 1.5;
  PistonWavemaker cn(WaveTheory::kCnoidal, 0.02, T, kH, kG, 2.0);
  const CnoidalWave &cw = *cn.cnoidal_wave();
  EXPECT_EQ(cn.target_elevation(0.0), 0.0);
  EXPECT_NEAR(cn.target_elevation(T), 0.5 * eta(cw, cn.position(T), T), 1e-15);
  EXPECT_DOUBLE_EQ(cn.target_elevation(3.4 * T), eta(cw, cn.position(3.4 * T), 3.4 * T));
}

// -wave_paddle_gain G: the paddle's path, velocity and target elevation are G times the
// theory's (the elevation read at G times the theory's position, where the face is), and
// G = 1 returns the theory's values bit for bit.
TEST(PaddleAbsorption, ThePaddleGainScalesTheStrokeAndTheTarget) {
  const double T = 1.5, G = 1.12;
  PistonWavemaker ref(WaveTheory::kCnoidal, 0.02, T, kH, kG, 2.0), cal(WaveTheory::kCnoidal, 0.02, T, kH, kG, 2.0),
      unit(WaveTheory::kCnoidal, 0.02, T, kH, kG, 2.0);
  cal.set_paddle_gain(G);
  unit.set_paddle_gain(1.0);
  const CnoidalWave &cw = *ref.cnoidal_wave();
  for (double t : {0.4, 1.1, 3.3, 5.05}) {
    EXPECT_EQ(cal.position(t), G * ref.position(t)) << t;
    EXPECT_EQ(cal.velocity(t), G * ref.velocity(t)) << t;
    const double ramp = t < 2.0 * T ? 0.5 * (1.0 - std::cos(M_PI * t / (2.0 * T))) : 1.0;
    // 1e-15 m: a few roundings of an elevation below 0.02 m.
    EXPECT_NEAR(cal.target_elevation(t, 0.025), G * ramp * eta(cw, G * ref.position(t) + 0.025, t), 1e-15) << t;
    EXPECT_EQ(unit.position(t), ref.position(t));
    EXPECT_EQ(unit.velocity(t), ref.velocity(t));
    EXPECT_EQ(unit.target_elevation(t, 0.025), ref.target_elevation(t, 0.025));
  }
  EXPECT_EQ(cal.stroke_estimate(), G * ref.stroke_estimate());
  const auto b = cal.displacement_bounds(6.0), r = ref.displacement_bounds(6.0);
  EXPECT_EQ(b.first, G * r.first);
  EXPECT_EQ(b.second, G * r.second);
  EXPECT_THROW(cal.set_paddle_gain(0.0), std::invalid_argument);
  EXPECT_THROW(cal.set_paddle_gain(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace mpsflume
