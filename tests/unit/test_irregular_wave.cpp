// Irregular sea: spectrum, dispersion, piston transfer function and paddle motion, against
// closed forms (PM's cumulative distribution, the limits of the dispersion relation and of the
// transfer function) and a long record's own spectrum.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "waves/irregular_wave.hpp"
#include "waves/piston_wavemaker.hpp"

namespace mpsflume {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

IrregularWaveSpec flume_spec() {
  IrregularWaveSpec s;
  s.spectrum = WaveSpectrum::kJonswap;
  s.hm0 = 0.03;
  s.tp = 1.5;
  s.gamma = 3.3;
  s.seed = 7;
  s.components = 1000;
  s.ramp_periods = 2.0;
  return s;
}

std::string thrown_message(const std::function<void()> &f) {
  try {
    f();
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return {};
}

TEST(IrregularSpectrum, PeaksAtThePeakFrequency) {
  // The PM factor has its only maximum at f = fp (d/dx of x^-5 exp(-5/4 x^-4) is zero at x = 1),
  // and the peak factor too, so the product peaks there for every gamma. A grid of 1e-5 fp
  // finds it to that step.
  const double fp = 1.0 / 1.5;
  for (double gamma : {1.0, 3.3, 7.0}) {
    double best_f = 0.0, best = -1.0;
    for (int j = 0; j <= 200000; ++j) {
      const double f = fp * (0.5 + 1e-5 * j);
      const double s = spectrum_shape(f, fp, gamma);
      if (s > best) best = s, best_f = f;
    }
    EXPECT_NEAR(best_f / fp, 1.0, 1e-5) << "gamma " << gamma;
  }
}

TEST(IrregularSpectrum, JonswapWithGammaOneIsPiersonMoskowitz) {
  // PM written out: f^-5 exp(-5/4 (fp/f)^4), times fp^5 for the shape's units.
  const double fp = 0.8;
  for (double f : {0.3, 0.6, 0.8, 0.95, 1.4, 2.5}) {
    const double pm = std::pow(fp / f, 5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0));
    EXPECT_NEAR(spectrum_shape(f, fp, 1.0) / pm, 1.0, 1e-14) << "f " << f;
  }
  // Far from the peak the enhancement factor is gamma^(~0): JONSWAP's tail is PM's.
  EXPECT_NEAR(spectrum_shape(2.0 * fp, fp, 3.3) / spectrum_shape(2.0 * fp, fp, 1.0), 1.0, 1e-12);
  // The spectrum key "pm" is JONSWAP with gamma = 1, whatever gamma says.
  IrregularWaveSpec a = flume_spec(), b = flume_spec();
  a.spectrum = WaveSpectrum::kPiersonMoskowitz;
  b.gamma = 1.0;
  const IrregularWave pm(a, 0.25, kG), jonswap1(b, 0.25, kG);
  for (std::size_t i = 0; i < pm.components().size(); i += 97)
    EXPECT_EQ(pm.components()[i].amplitude, jonswap1.components()[i].amplitude);
}

TEST(IrregularSpectrum, DiscreteComponentsCarryExactlyTheTargetM0) {
  for (int n : {1, 10, 1000, 10000}) {
    IrregularWaveSpec s = flume_spec();
    s.components = n;
    const IrregularWave w(s, 0.25, kG);
    double m0 = 0.0;
    for (const WaveComponent &c : w.components()) m0 += 0.5 * c.amplitude * c.amplitude;
    // The only error is rounding in a sum of n terms.
    EXPECT_NEAR(m0 / (s.hm0 * s.hm0 / 16.0), 1.0, 1e-12) << n << " components";
  }
}

TEST(IrregularSpectrum, PiersonMoskowitzShareOutsideBandAndScaleMatchClosedForm) {
  // PM's cumulative distribution is exp(-5/4 (fp/f)^4): the share below 0.5 fp is exp(-20),
  // above 3 fp it is 1 - exp(-5/4 / 81). Simpson with 20000 intervals per piece has an error
  // far below the 1e-9 asked.
  IrregularWaveSpec s = flume_spec();
  s.spectrum = WaveSpectrum::kPiersonMoskowitz;
  const IrregularWave w(s, 0.25, kG);
  const double dropped = std::exp(-20.0) + 1.0 - std::exp(-1.25 / 81.0);
  EXPECT_NEAR(w.dropped_fraction(), dropped, 1e-9);
  // With the shape's integral over all f equal to fp / 5, the kept band carries
  // (1 - dropped) fp / 5, so the constant is m0 / that. The midpoint rule over 1000 bins of
  // 0.0025 fp differs from the integral by ~df^2 S'' / 24 per bin, ~1e-5 of the total.
  const double fp = 1.0 / s.tp;
  const double scale = s.hm0 * s.hm0 / 16.0 / ((1.0 - dropped) * fp / 5.0);
  EXPECT_NEAR(w.density_scale() / scale, 1.0, 1e-4);
  // JONSWAP's narrower peak puts a smaller share in the tail than PM.
  const IrregularWave j(flume_spec(), 0.25, kG);
  EXPECT_LT(j.dropped_fraction(), dropped);
  EXPECT_GT(j.dropped_fraction(), 0.0);
}

TEST(LinearDispersion, ReachesDeepAndShallowWaterLimits) {
  // Deep water (kh = 50): tanh kh = 1 to 1e-43, omega^2 = g k.
  const double h_deep = 50.0;
  const double k_deep_target = 1.0;
  const double omega_deep = std::sqrt(kG * k_deep_target);
  EXPECT_NEAR(linear_wavenumber(omega_deep, h_deep, kG) / k_deep_target, 1.0, 1e-13);
  // Shallow water (kh = 1e-4): omega = k sqrt(g h) (1 - (kh)^2 / 6), relative 1.7e-9 off the
  // non-dispersive value.
  const double h = 0.01, k = 1e-2;
  const double omega = k * std::sqrt(kG * h);
  EXPECT_NEAR(linear_wavenumber(omega, h, kG) / k, 1.0, 1e-8);
  // In between, the root satisfies the relation to rounding.
  for (double T : {0.5, 1.5, 4.0}) {
    const double om = 2.0 * kPi / T;
    const double kk = linear_wavenumber(om, 0.25, kG);
    EXPECT_NEAR(kG * kk * std::tanh(kk * 0.25) / (om * om), 1.0, 1e-13) << "T " << T;
  }
}

TEST(PistonTransfer, ReachesShallowLimitKhAndDeepLimitTwo) {
  // Shallow: H/S = kh (1 + O(kh^2)) -- the volume a piston pushes, h S, equals the wave's.
  for (double kh : {1e-6, 1e-4, 1e-2}) EXPECT_NEAR(piston_transfer(kh) / kh, 1.0, kh * kh) << kh;
  EXPECT_NEAR(piston_transfer(30.0), 2.0, 1e-12);
  EXPECT_EQ(piston_transfer(1000.0), 2.0);
  // The formula as published (cosh 2kh - 1, which the code writes as 2 sinh^2 kh).
  for (double kh : {0.3, 1.0, 3.0}) {
    const double tf = 2.0 * (std::cosh(2.0 * kh) - 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
    EXPECT_NEAR(piston_transfer(kh) / tf, 1.0, 1e-14) << kh;
  }
}

TEST(IrregularWave, SameSeedSameSeaDifferentSeedDifferent) {
  IrregularWaveSpec s = flume_spec();
  const IrregularWave a(s, 0.25, kG), b(s, 0.25, kG);
  s.seed = 8;
  const IrregularWave c(s, 0.25, kG);
  int differ = 0;
  for (int j = 0; j < 100; ++j) {
    const double t = 0.37 * j;
    EXPECT_EQ(a.position(t), b.position(t));
    EXPECT_EQ(a.velocity(t), b.velocity(t));
    if (std::fabs(a.position(t) - c.position(t)) > 1e-6 * a.significant_stroke()) ++differ;
  }
  EXPECT_GE(differ, 95);
  // Phases fill [0, 2 pi): 1000 uniform draws put ~100 in each tenth (binomial sd 9.5).
  std::vector<int> bins(10, 0);
  for (const WaveComponent &comp : a.components()) {
    ASSERT_GE(comp.phase, 0.0);
    ASSERT_LT(comp.phase, 2.0 * kPi);
    ++bins[static_cast<std::size_t>(comp.phase / (0.2 * kPi))];
  }
  for (int n : bins) EXPECT_NEAR(n, 100, 40);
}

TEST(IrregularWave, PaddleStartsFromRestAndVelocityIsDerivative) {
  for (double ramp : {0.0, 2.0}) {
    IrregularWaveSpec s = flume_spec();
    s.ramp_periods = ramp;
    const IrregularWave w(s, 0.25, kG);
    EXPECT_EQ(w.position(0.0), 0.0);
    EXPECT_EQ(w.position(-1.0), 0.0);
    if (ramp > 0.0) {
      EXPECT_NEAR(w.velocity(0.0), 0.0, 1e-15);
    }
    // Central differences, O(dt^2) with dt = 1e-5 s: ~1e-10 m/s against velocities ~1e-2.
    for (double t : {0.1, 1.0, 2.9, 3.1, 20.0}) {
      const double dt = 1e-5;
      const double fd = (w.position(t + dt) - w.position(t - dt)) / (2.0 * dt);
      EXPECT_NEAR(w.velocity(t), fd, 1e-7) << "ramp " << ramp << " t " << t;
    }
  }
}

TEST(IrregularWave, ShallowWaterSurfaceIsPaddleFluxOverCelerity) {
  // In shallow water the piston's flux h X'(t) leaves as a non-dispersive wave, eta = h X' / c
  // with c = sqrt(g h): a check of the sign and phase that link position() and elevation()
  // which does not use the transfer function. At h = 1 cm and Tp = 10 s, kh <= 0.06 over
  // the band, where eta / (h X' / c) - 1 is O((kh)^2) ~ 4e-3 at most.
  IrregularWaveSpec s = flume_spec();
  s.hm0 = 1e-3;
  s.tp = 10.0;
  s.components = 200;
  const double h = 0.01;
  const IrregularWave w(s, h, kG);
  const double c = std::sqrt(kG * h);
  double worst = 0.0, largest = 0.0;
  for (int j = 0; j < 2000; ++j) {
    const double t = s.ramp_periods * s.tp + 0.1 * j;
    worst = std::fmax(worst, std::fabs(w.elevation(0.0, t) - h * w.velocity(t) / c));
    largest = std::fmax(largest, std::fabs(w.elevation(0.0, t)));
  }
  EXPECT_LT(worst, 5e-3 * largest);
}

TEST(IrregularWave, StrokeIsAmplitudeOverTransferFunction) {
  const IrregularWave w(flume_spec(), 0.25, kG);
  for (const WaveComponent &c : w.components()) {
    ASSERT_NEAR(c.stroke * piston_transfer(c.k * 0.25), c.amplitude, 1e-15);
    ASSERT_NEAR(kG * c.k * std::tanh(c.k * 0.25), c.omega * c.omega, 1e-12 * c.omega * c.omega);
  }
}

// Periodogram of a record by a direct DFT at the record's own frequencies j / T_rec, smoothed
// by a running mean over `width` bins; returns {Hm0 = 4 sqrt(m0), Tp = 1 / f at the peak}.
std::pair<double, double> record_hm0_tp(const std::vector<double> &eta, double dt, double f_max, int width) {
  const std::size_t n = eta.size();
  const double t_rec = dt * static_cast<double>(n);
  double mean = 0.0;
  for (double e : eta) mean += e;
  mean /= static_cast<double>(n);
  const int j_max = static_cast<int>(f_max * t_rec);
  std::vector<double> power(static_cast<std::size_t>(j_max) + 1, 0.0);
  for (int j = 1; j <= j_max; ++j) {
    double re = 0.0, im = 0.0;
    for (std::size_t m = 0; m < n; ++m) {
      const double ph = 2.0 * kPi * j * static_cast<double>(m) / static_cast<double>(n);
      re += (eta[m] - mean) * std::cos(ph);
      im += (eta[m] - mean) * std::sin(ph);
    }
    // One-sided: bin j holds 2 |X_j|^2 / n^2 of the variance.
    power[static_cast<std::size_t>(j)] = 2.0 * (re * re + im * im) / (static_cast<double>(n) * n);
  }
  double var = 0.0;
  for (double e : eta) var += (e - mean) * (e - mean);
  var /= static_cast<double>(n);
  double best = -1.0;
  int j_peak = 0;
  for (int j = width; j + width <= j_max; ++j) {
    double s = 0.0;
    for (int q = -width / 2; q <= width / 2; ++q) s += power[static_cast<std::size_t>(j + q)];
    if (s > best) best = s, j_peak = j;
  }
  return {4.0 * std::sqrt(var), t_rec / j_peak};
}

TEST(IrregularWave, LongRecordHasTargetHm0AndTp) {
  // 240 Tp sampled at Tp / 16 (above Nyquist for 3 fp). The record variance is the target m0
  // plus cross terms of components i != j that average out as 1 / ((omega_i - omega_j) T_rec):
  // a few per cent at most, so 3 %. The smoothed periodogram's peak sits within half a
  // smoothing window (5 bins of 1 / (240 Tp)) of fp, and the JONSWAP peak's own scatter
  // within each bin moves it by about as much: 5 %.
  const IrregularWaveSpec s = flume_spec();
  const IrregularWave w(s, 0.25, kG);
  const double dt = s.tp / 16.0;
  std::vector<double> eta(240 * 16);
  for (std::size_t m = 0; m < eta.size(); ++m) eta[m] = w.elevation(0.0, static_cast<double>(m) * dt);
  const auto [hm0, tp] = record_hm0_tp(eta, dt, 3.0 / s.tp, 11);
  EXPECT_NEAR(hm0 / s.hm0, 1.0, 0.03);
  EXPECT_NEAR(tp / s.tp, 1.0, 0.05);
  // Downstream, the same sea shifted by each component's phase k x: the same m0.
  for (std::size_t m = 0; m < eta.size(); ++m) eta[m] = w.elevation(3.0, static_cast<double>(m) * dt);
  EXPECT_NEAR(record_hm0_tp(eta, dt, 3.0 / s.tp, 11).first / s.hm0, 1.0, 0.03);
}

TEST(PistonWavemaker, IrregularDelegatesAndBoundsEncloseMotion) {
  const IrregularWaveSpec s = flume_spec();
  PistonWavemaker pm(s, 0.25, kG);
  const IrregularWave w(s, 0.25, kG);
  EXPECT_EQ(pm.theory(), WaveTheory::kIrregular);
  ASSERT_NE(pm.irregular_wave(), nullptr);
  EXPECT_EQ(pm.cnoidal_wave(), nullptr);
  EXPECT_EQ(pm.stroke_estimate(), w.significant_stroke());
  const auto bounds = pm.displacement_bounds(60.0);
  double lo = 0.0, hi = 0.0;
  for (int j = 0; j <= 6000; ++j) {
    const double t = 0.01 * j;
    EXPECT_EQ(pm.position(t), w.position(t));
    EXPECT_EQ(pm.velocity(t), w.velocity(t));
    lo = std::fmin(lo, w.position(t));
    hi = std::fmax(hi, w.position(t));
  }
  // The bounds scan samples at Tp / 200, this loop at 0.01 s: each misses a crest by
  // <= (1 - cos(pi / 67)) of the highest component's amplitude, ~1e-3 of the stroke.
  EXPECT_LE(bounds.first, lo + 1e-3 * pm.stroke_estimate());
  EXPECT_GE(bounds.second, hi - 1e-3 * pm.stroke_estimate());
  EXPECT_LT(bounds.first, 0.0);
  EXPECT_GT(bounds.second, 0.0);
  // The excursion of a Gaussian record over 40 Tp lies between 1 and 3 significant strokes.
  EXPECT_GT(bounds.second - bounds.first, pm.stroke_estimate());
  EXPECT_LT(bounds.second - bounds.first, 3.0 * pm.stroke_estimate());
  EXPECT_EQ(parse_wave_theory("irregular"), WaveTheory::kIrregular);
  EXPECT_STREQ(to_string(WaveTheory::kIrregular), "irregular");
  EXPECT_THROW(PistonWavemaker(WaveTheory::kIrregular, 0.03, 1.5, 0.25, kG), std::invalid_argument);
}

TEST(IrregularWave, RejectsInvalidInputsNamingTheQuantity) {
  const auto make = [](IrregularWaveSpec s) { IrregularWave w(s, 0.25, kG); };
  IrregularWaveSpec s = flume_spec();
  s.hm0 = 0.0;
  EXPECT_NE(thrown_message([&] { make(s); }).find("Hm0"), std::string::npos);
  s = flume_spec();
  s.tp = -1.0;
  EXPECT_NE(thrown_message([&] { make(s); }).find("Tp"), std::string::npos);
  s = flume_spec();
  s.gamma = 0.5;
  EXPECT_NE(thrown_message([&] { make(s); }).find("gamma"), std::string::npos);
  s = flume_spec();
  s.components = 0;
  EXPECT_NE(thrown_message([&] { make(s); }).find("components"), std::string::npos);
  s.components = 10001;
  EXPECT_NE(thrown_message([&] { make(s); }).find("components"), std::string::npos);
  EXPECT_EQ(parse_wave_spectrum("pm"), WaveSpectrum::kPiersonMoskowitz);
  EXPECT_NE(thrown_message([] { parse_wave_spectrum("bretschneider"); }).find("jonswap"), std::string::npos);
}

}  // namespace
}  // namespace mpsflume
