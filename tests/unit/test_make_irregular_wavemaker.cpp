// The irregular sea's wavemaker from its options: the sea is the one its keys describe (the
// same paddle path as a wavemaker built from the spec directly, times -wave_paddle_gain), the
// height at the paddle is -wave_hm0, and a paddle that would move back past its clearance, a
// sea too high for the depth or an unknown spectrum is an error that leaves both outputs as
// they were.
#include <gtest/gtest.h>

#include <memory>

#include <petscsys.h>

#include "waves/irregular_wave.hpp"
#include "waves/make_irregular_wavemaker.hpp"

using namespace mpsflume;

namespace {

constexpr double kDepth = 0.5, kG = 9.81, kEndTime = 10.0;

// Tp = 1.5 s at h = 0.5 m: kp h ~ 1.1, inside the checked 0.3 to 6; Hm0 = 0.03 m is 0.06 h.
WaveParams sea() {
  WaveParams w;
  w.type = "irregular";
  w.spectrum = "jonswap";
  w.hm0 = 0.03;
  w.tp = 1.5;
  w.gamma = 3.3;
  w.seed = 7;
  w.components = 100;
  w.ramp_periods = 1.0;
  return w;
}

}  // namespace

TEST(MakeIrregularWavemaker, builds_the_sea_its_keys_describe) {
  WaveParams w = sea();
  w.paddle_gain = 2.0;
  std::unique_ptr<PistonWavemaker> made;
  double height = -1.0;
  ASSERT_EQ(make_irregular_wavemaker(PETSC_COMM_SELF, w, kDepth, kG, kEndTime, 1.0, &made, &height), 0);
  ASSERT_TRUE(made);
  ASSERT_NE(made->irregular_wave(), nullptr);
  EXPECT_EQ(height, 0.03);
  EXPECT_EQ(made->paddle_gain(), 2.0);
  // Each key goes to its field of the spec; the gain multiplies the path, and doubling is
  // exact in binary, so the path is bit for bit twice the spec's own.
  IrregularWaveSpec spec;
  spec.spectrum = WaveSpectrum::kJonswap;
  spec.hm0 = 0.03;
  spec.tp = 1.5;
  spec.gamma = 3.3;
  spec.seed = 7;
  spec.components = 100;
  spec.ramp_periods = 1.0;
  PistonWavemaker reference(spec, kDepth, kG);
  for (double t : {0.0, 0.4, 1.7, 3.1, 9.9}) EXPECT_EQ(made->position(t), 2.0 * reference.position(t)) << t;
}

TEST(MakeIrregularWavemaker, refuses_a_short_clearance_a_high_sea_and_an_unknown_spectrum) {
  ASSERT_EQ(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), 0);
  // The paddle oscillates about its rest position, so over 10 s (6.7 Tp) it goes behind it:
  // no clearance at all is too little.
  std::unique_ptr<PistonWavemaker> made;
  double height = -1.0;
  EXPECT_NE(make_irregular_wavemaker(PETSC_COMM_SELF, sea(), kDepth, kG, kEndTime, 0.0, &made, &height), 0);
  // Hm0 above 0.6 h = 0.3 m without -wave_allow_breaking.
  WaveParams high = sea();
  high.hm0 = 0.31;
  EXPECT_NE(make_irregular_wavemaker(PETSC_COMM_SELF, high, kDepth, kG, kEndTime, 1.0, &made, &height), 0);
  WaveParams unknown = sea();
  unknown.spectrum = "bretschneider";
  EXPECT_NE(make_irregular_wavemaker(PETSC_COMM_SELF, unknown, kDepth, kG, kEndTime, 1.0, &made, &height), 0);
  ASSERT_EQ(PetscPopErrorHandler(), 0);
  EXPECT_FALSE(made);
  EXPECT_EQ(height, -1.0);
}
