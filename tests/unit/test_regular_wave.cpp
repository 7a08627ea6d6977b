// Regular waves (Airy and second-order Stokes) and the piston motion that makes them.
//
// The references are computed here independently of src/waves: k by bisection on the
// dispersion relation, the transfer function and Madsen's correction from other forms of the
// same formulas, and the correction's two terms from the flux balance they come from. Numbers
// marked "mpmath" were computed with mpmath at 30 digits from the formulas in
// regular_wave.hpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "waves/piston_wavemaker.hpp"
#include "waves/regular_wave.hpp"

namespace mpsflume {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();

double rel_err(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

std::string thrown_message(const std::function<void()> &f) {
  try {
    f();
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return {};
}

// omega^2 = g k tanh(kh) by bisection: g k tanh(kh) increases with k, is below omega^2 at the
// deep-water k = omega^2 / g and grows without bound, so a bracket is found by doubling and
// halved until it cannot shrink in double.
double bisect_k(double omega, double h) {
  const auto f = [omega, h](double k) { return kG * k * std::tanh(k * h) - omega * omega; };
  double lo = omega * omega / kG;
  double hi = 2.0 * lo;
  while (f(hi) < 0.0) hi *= 2.0;
  for (int it = 0; it < 2000; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return std::fabs(f(lo)) <= std::fabs(f(hi)) ? lo : hi;
}

// H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) with cosh 2kh - 1 from expm1, not the
// 4 sinh^2 kh form the code uses.
double transfer_reference(double kh) {
  const double cosh_minus_1 = 0.5 * (std::expm1(2.0 * kh) + std::expm1(-2.0 * kh));
  return 2.0 * cosh_minus_1 / (std::sinh(2.0 * kh) + 2.0 * kh);
}

// Period of the wave with wavenumber-depth kh at depth h.
double period_for_kh(double kh, double h) {
  return 2.0 * kPi / std::sqrt(kG * kh / h * std::tanh(kh));
}

// ---------------------------------------------------------------------------------------------
// Dispersion and transfer function

TEST(RegularWave, DispersionMatchesBisectionAndHighPrecisionValue) {
  const double T = 1.5, h = 0.2;
  const RegularWave w = make_regular_wave(0.02, T, h, kG, 1);
  const double omega = 2.0 * kPi / T;
  // Newton is run to a step of 16 eps, after which its error is far below the step; bisection
  // ends at the double next to the root. The condition number of k in the relation is O(1), so
  // the two agree to a few ulp; 1e-14 (45 ulp) leaves room for the conversions k -> L -> k.
  EXPECT_LT(rel_err(w.k, bisect_k(omega, h)), 1e-14);
  // mpmath: k = 3.18088166258949780520697571551 rad/m.
  EXPECT_LT(rel_err(w.k, 3.18088166258949780520697571551), 1e-14);
  EXPECT_LT(std::fabs(kG * w.k * std::tanh(w.k * h) - omega * omega) / (omega * omega), 1e-14);
  EXPECT_DOUBLE_EQ(w.L, 2.0 * kPi / w.k);
  EXPECT_DOUBLE_EQ(w.C, omega / w.k);
  EXPECT_DOUBLE_EQ(w.kh, w.k * h);
  EXPECT_DOUBLE_EQ(w.omega, omega);
}

TEST(RegularWave, StrokeFollowsBieselTransferFunctionFromShallowToDeepWater) {
  const double h = 0.5;
  for (double kh : {0.01, 0.05, 0.3, 1.0, 2.0, 5.0, 20.0}) {
    const double T = period_for_kh(kh, h);
    const double L = 2.0 * kPi * h / kh;
    const double H = 0.1 * kMicheSteepness * std::tanh(kh) * L;  // a tenth of the breaking height
    const RegularWave w = make_regular_wave(H, T, h, kG, 1);
    // T was formed from kh with a few roundings; kh comes back from Newton to ~1e-15.
    EXPECT_LT(rel_err(w.kh, kh), 1e-13) << "kh=" << kh;
    const double tf = transfer_reference(w.kh);
    // A handful of roundings in either form; the expm1 form keeps its digits at small kh.
    EXPECT_LT(rel_err(H / w.stroke, tf), 1e-13) << "kh=" << kh;
    EXPECT_DOUBLE_EQ(w.transfer, H / w.stroke);
    if (kh <= 0.05) {
      // Shallow water: H/S = kh (1 - kh^4 / 45 + c kh^6), c = 0.0042 (from mpmath); the bound
      // 0.005 kh^6 + 1e-15 fails if the kh^4 term is wrong or if H/S is not ~ kh.
      EXPECT_LT(std::fabs(H / w.stroke / kh - (1.0 - std::pow(kh, 4) / 45.0)), 0.005 * std::pow(kh, 6) + 1e-15)
          << "kh=" << kh;
    }
    if (kh >= 20.0) {
      // Deep water: H/S = 2 up to terms ~ kh exp(-2 kh) = 8e-17, below the two roundings of
      // H / (H / transfer) that this reads it through; 4 ulp of 2.
      EXPECT_LT(std::fabs(H / w.stroke - 2.0), 8.0 * kEps);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// First-order paddle

TEST(RegularWave, FirstOrderPaddleIsTheSinusoidAfterTheRamp) {
  const double H = 0.02, T = 1.5, h = 0.2, n_ramp = 2.0;
  const RegularWave w = make_regular_wave(H, T, h, kG, 1);
  EXPECT_EQ(w.paddle_second, 0.0);
  EXPECT_EQ(w.a2, 0.0);
  const double Tr = n_ramp * T;
  const double omega = 2.0 * kPi / T;
  for (int j = 0; j <= 40; ++j) {
    const double t = Tr + j * T / 16.0;
    // The code folds omega t into [0, 2 pi) first; the unfolded argument here carries an error
    // of a few eps * omega t ~ 1e-14 rad at these times, so the two sines agree to 1e-14 S.
    EXPECT_NEAR(paddle_position(w, t, Tr), 0.5 * w.stroke * std::sin(omega * t), 1e-14 * w.stroke) << "t=" << t;
    EXPECT_NEAR(paddle_velocity(w, t, Tr), 0.5 * w.stroke * omega * std::cos(omega * t), 1e-14 * w.stroke * omega)
        << "t=" << t;
  }
  // During the ramp the displacement is r(t) times the sinusoid (same argument error as above).
  for (double t : {0.3 * T, 0.77 * T, 1.6 * T, 1.99 * T}) {
    const double r = 0.5 * (1.0 - std::cos(kPi * t / Tr));
    EXPECT_NEAR(paddle_position(w, t, Tr), r * 0.5 * w.stroke * std::sin(omega * t), 1e-14 * w.stroke) << "t=" << t;
  }
}

TEST(RegularWave, PaddleStartsFromRestAndVelocityIsTheDerivative) {
  for (int order : {1, 2}) {
    const RegularWave w = make_regular_wave(0.02, 1.2, 0.16, kG, order);
    const double Tr = 1.5 * w.T;
    EXPECT_EQ(paddle_position(w, 0.0, Tr), 0.0);
    EXPECT_EQ(paddle_position(w, -1.0, Tr), 0.0);
    EXPECT_EQ(paddle_velocity(w, 0.0, Tr), 0.0);
    EXPECT_EQ(paddle_velocity(w, -1.0, Tr), 0.0);
    // Without a ramp X(0) = 0 still, and the paddle starts at the sum of both harmonics' speeds.
    EXPECT_EQ(paddle_position(w, 0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(paddle_velocity(w, 0.0, 0.0), 0.5 * w.stroke * w.omega + 2.0 * w.omega * w.paddle_second);
    // Central differences with dt = 1e-5 T: truncation ~ (omega dt)^2 / 6 ~ 7e-10 of the
    // velocity scale, rounding ~ eps S / dt ~ 1e-12; 1e-8 fails for a wrong derivative (a
    // missing r' term is ~ 1/n_ramp of the scale).
    const double dt = 1e-5 * w.T;
    const double scale = w.stroke * w.omega;
    for (double t : {0.1 * w.T, 0.7 * w.T, 1.2 * w.T, 1.49 * w.T, 2.3 * w.T, 7.77 * w.T}) {
      const double fd = (paddle_position(w, t + dt, Tr) - paddle_position(w, t - dt, Tr)) / (2.0 * dt);
      EXPECT_NEAR(paddle_velocity(w, t, Tr), fd, 1e-8 * scale) << "order " << order << " t=" << t;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Second order

TEST(RegularWave, SecondOrderCorrectionMatchesMadsenFormula) {
  struct Case {
    double H, T, h;
  };
  for (const Case &c : {Case{0.02, 1.5, 0.2}, Case{0.02, 1.2, 0.16}, Case{0.05, 1.0, 0.5}, Case{0.01, 3.0, 0.3}}) {
    const RegularWave w = make_regular_wave(c.H, c.T, c.h, kG, 2);
    const double k = bisect_k(2.0 * kPi / c.T, c.h);
    const double kh = k * c.h;
    const double m1 = transfer_reference(kh);
    const double X2 = c.H * c.H / (32.0 * c.h) * (3.0 * std::cosh(kh) / std::pow(std::sinh(kh), 3) - 2.0 / m1);
    // Different but equivalent forms on either side: agreement to rounding of a difference of
    // two O(1) terms, 1e-12.
    EXPECT_LT(rel_err(w.paddle_second, X2), 1e-12) << "T=" << c.T;
    // The same amplitude read off the motion after the ramp, at omega t = pi/4 (sin 2 omega t = 1).
    const double Tr = 1.0 * c.T;
    const double t = Tr + 3.0 * c.T + c.T / 8.0;
    const double X = paddle_position(w, t, Tr);
    EXPECT_NEAR(X - 0.5 * w.stroke * std::sin(kPi / 4.0), X2, 1e-14 * w.stroke) << "T=" << c.T;
  }
  // mpmath: H = 0.02 m, T = 1.5 s, h = 0.2 m: X2 = 5.24069061798567633236975501626e-4 m.
  EXPECT_LT(rel_err(make_regular_wave(0.02, 1.5, 0.2, kG, 2).paddle_second, 5.24069061798567633236975501626e-4), 1e-12);
}

TEST(RegularWave, MadsenTermsAreTheSecondOrderFluxBalanceOfThePiston) {
  // Derivation of X2 rather than its formula: the piston's flux h X2' must supply (i) the
  // depth-integrated second-order Stokes velocity u2 = (3/16) H^2 omega k cosh 2k(h+z) /
  // sinh^4 kh cos 2 theta (Dean & Dalrymple ch. 11), integrated here by Simpson's rule, less
  // (ii) the second harmonic of eta1 X1' = (H/2)(S/2) omega cos^2 omega t, (H S omega / 8).
  for (double T : {0.8, 1.2, 2.0, 4.0}) {
    const double H = 0.01, h = 0.3;
    const RegularWave w = make_regular_wave(H, T, h, kG, 2);
    const double k = w.k, omega = w.omega, kh = w.kh;
    const int n = 2000;
    double flux = 0.0;
    for (int j = 0; j <= n; ++j) {
      const double z = -h + h * j / n;
      const double u2 = 3.0 / 16.0 * H * H * omega * k * std::cosh(2.0 * k * (h + z)) / std::pow(std::sinh(kh), 4);
      flux += (j == 0 || j == n ? 1.0 : (j % 2 ? 4.0 : 2.0)) * u2;
    }
    flux *= h / n / 3.0;
    const double surface = H * w.stroke * omega / 8.0;
    // h d/dt [X2 sin 2 omega t] = 2 omega h X2 cos 2 omega t.
    const double X2 = (flux - surface) / (2.0 * omega * h);
    // Simpson's error for this smooth integrand at 2000 intervals is ~ (2kh / 2000)^4 / 180 of
    // it, below 1e-13; 1e-10 leaves room for the cancellation of the two terms.
    EXPECT_LT(rel_err(w.paddle_second, X2), 1e-10) << "T=" << T;
  }
}

TEST(RegularWave, SecondOrderElevationIsStokes) {
  for (double T : {0.6, 1.2, 2.5}) {
    const double H = 0.02, h = 0.4;
    const RegularWave w = make_regular_wave(H, T, h, kG, 2);
    const double kh = w.kh;
    const double coth = std::cosh(kh) / std::sinh(kh);
    // The other textbook form (k H^2 / 16)(3 coth^3 kh - coth kh); the code uses
    // (pi H^2 / 8L) cosh(kh)(2 + cosh 2kh)/sinh^3 kh, rewritten.
    const double a2 = w.k * H * H / 16.0 * (3.0 * coth * coth * coth - coth);
    EXPECT_LT(rel_err(w.a2, a2), 1e-13) << "T=" << T;
    EXPECT_LT(rel_err(w.a2, kPi * H * H / (8.0 * w.L) * std::cosh(kh) * (2.0 + std::cosh(2.0 * kh)) /
                                std::pow(std::sinh(kh), 3)),
              1e-13);
    EXPECT_DOUBLE_EQ(second_harmonic_ratio(w), w.a2 / (0.5 * H));
    // Crest at the paddle at t = 0 (where the paddle moves forward fastest), trough half a
    // period later, and a travelling wave: eta(x + C dt, t + dt) = eta(x, t).
    EXPECT_NEAR(eta(w, 0.0, 0.0), 0.5 * H + w.a2, 1e-16);
    EXPECT_NEAR(eta(w, 0.0, 0.5 * T), -0.5 * H + w.a2, 1e-16);
    EXPECT_NEAR(eta(w, 0.3 + w.C * 0.37, 1.1 + 0.37), eta(w, 0.3, 1.1), 1e-15);
  }
  // Deep water: a2 -> k a^2 / 2 with a = H/2 (coth -> 1).
  const RegularWave deep = make_regular_wave(0.01, 0.5, 2.0, kG, 2);
  EXPECT_LT(rel_err(deep.a2, 0.5 * deep.k * 0.25 * 0.01 * 0.01), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Drift, purity, bounds

TEST(RegularWave, NoMeanDriftOrOffsetAfterTheRamp) {
  // n_ramp = 2.3 is the case that tells the displacement ramp from a velocity ramp: a ramped
  // velocity leaves the offset -integral of r' X over the ramp, zero for the first harmonic only
  // when 2 n_ramp is a whole number and 1.2 % of S at 2.3 (mpmath), far above the bound here.
  for (int order : {1, 2}) {
    for (double n_ramp : {0.0, 1.0, 1.5, 2.3}) {
      PistonWavemaker pw(make_regular_wave(0.02, 1.2, 0.16, kG, order), n_ramp);
      const RegularWave &w = *pw.regular_wave();
      const double t0 = n_ramp * w.T + 0.123;
      // The periodic trapezoid rule with 64 points integrates trigonometric polynomials of
      // degree below 64 exactly, so the mean is zero up to rounding of 64 terms of size S.
      double mean = 0.0;
      for (int j = 0; j < 64; ++j) mean += pw.position(t0 + j * w.T / 64.0);
      mean /= 64.0;
      EXPECT_LT(std::fabs(mean), 64.0 * kEps * w.stroke) << "order " << order << " n_ramp " << n_ramp;
      EXPECT_LT(std::fabs(pw.position(t0 + w.T) - pw.position(t0)), 8.0 * kEps * w.stroke);
      EXPECT_LT(std::fabs(pw.mean_drift_per_period()), 8.0 * kEps * w.stroke);
    }
  }
}

TEST(RegularWave, PositionIsPureFunctionOfTime) {
  const RegularWave w = make_regular_wave(0.02, 1.2, 0.16, kG, 2);
  std::vector<double> times;
  for (int j = 0; j < 200; ++j) times.push_back(0.0371 * j * j / 10.0);
  PistonWavemaker forward(w, 1.0);
  std::vector<double> ref;
  for (double t : times) ref.push_back(forward.position(t));
  // Reverse order, with the other queries interleaved, on a fresh wavemaker: the same bits.
  PistonWavemaker other(w, 1.0);
  for (std::size_t i = times.size(); i-- > 0;) {
    other.velocity(times[i] + 0.5);
    other.target_elevation(times[i], 0.1);
    other.displacement_bounds(times[i]);
    EXPECT_EQ(other.position(times[i]), ref[i]) << "t=" << times[i];
  }
  // Scattered order, repeated calls.
  PistonWavemaker third(w, 1.0);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::size_t j = (i * 73) % times.size();
    EXPECT_EQ(third.position(times[j]), ref[j]);
    EXPECT_EQ(third.position(times[j]), ref[j]);
  }
}

TEST(RegularWave, ExtremesAndStrokeOfTheSteadyMotion) {
  for (int order : {1, 2}) {
    for (double T : {1.0, 2.0, 3.0}) {
      const RegularWave w = make_regular_wave(0.03, T, 0.3, kG, order);
      const std::pair<double, double> e = paddle_extremes(w);
      double lo = 0.0, hi = 0.0;
      const int n = 200000;
      for (int j = 0; j < n; ++j) {
        const double X = paddle_position(w, 5.0 * T + j * T / n, 0.0);
        lo = std::min(lo, X);
        hi = std::max(hi, X);
      }
      // Sampling at 2 pi / 2e5 misses an extreme by at most ~ (pi / 2e5)^2 / 2 * (4 S) = 5e-10 S.
      EXPECT_NEAR(e.second, hi, 1e-9 * w.stroke) << "order " << order << " T=" << T;
      EXPECT_NEAR(e.first, lo, 1e-9 * w.stroke) << "order " << order << " T=" << T;
      EXPECT_GE(e.second, hi - 4.0 * kEps * w.stroke);
      EXPECT_LE(e.first, lo + 4.0 * kEps * w.stroke);
      PistonWavemaker pw(w, 2.0);
      EXPECT_DOUBLE_EQ(pw.stroke_estimate(), e.second - e.first);
      if (order == 1) {
        EXPECT_DOUBLE_EQ(pw.stroke_estimate(), w.stroke);
      }
      // Past the ramp plus a period the bounds are the steady extremes; during the ramp they are
      // sampled and inside them or close to them.
      const std::pair<double, double> late = pw.displacement_bounds(20.0 * T);
      EXPECT_NEAR(late.first, e.first, 4.0 * kEps * w.stroke);
      EXPECT_NEAR(late.second, e.second, 4.0 * kEps * w.stroke);
      const std::pair<double, double> early = pw.displacement_bounds(0.5 * T);
      EXPECT_LE(early.second, e.second);
      EXPECT_GE(early.first, e.first);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Validity

TEST(RegularWave, RejectsInvalidInputsNamingTheKey) {
  EXPECT_NE(thrown_message([] { make_regular_wave(0.0, 1.2, 0.2, kG); }).find("-wave_height"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(-0.01, 1.2, 0.2, kG); }).find("-wave_height"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(std::nan(""), 1.2, 0.2, kG); }).find("-wave_height"),
            std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(0.02, 0.0, 0.2, kG); }).find("-wave_period"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(0.02, -1.0, 0.2, kG); }).find("-wave_period"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(0.02, 1.2, 0.0, kG); }).find("depth"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(0.02, 1.2, 0.2, kG, 3); }).find("-wave_order"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_regular_wave(0.02, 1.2, 0.2, kG, 0); }).find("-wave_order"), std::string::npos);

  // Miche: H/L = 0.142 tanh(kh). L does not depend on H, so the limit height is known exactly.
  for (double T : {0.5, 1.2, 3.0}) {
    const double h = 0.4;
    const RegularWave probe = make_regular_wave(1e-3, T, h, kG, 1);
    const double H_max = kMicheSteepness * std::tanh(probe.kh) * probe.L;
    for (int order : {1, 2}) {
      EXPECT_NO_THROW(make_regular_wave(0.999 * H_max, T, h, kG, order)) << "T=" << T;
      const std::string msg = thrown_message([&] { make_regular_wave(1.001 * H_max, T, h, kG, order); });
      EXPECT_NE(msg.find("Miche"), std::string::npos) << msg;
      EXPECT_NE(msg.find("-wave_height"), std::string::npos) << msg;
      EXPECT_NE(msg.find("-wave_period"), std::string::npos) << msg;
    }
  }
  // The wavemaker passes the error on, and checks its ramp.
  EXPECT_THROW(PistonWavemaker(WaveTheory::kRegular, 0.0, 1.2, 0.2, kG, 1.0), std::invalid_argument);
  EXPECT_NE(thrown_message([] { PistonWavemaker(make_regular_wave(0.02, 1.2, 0.2, kG), -1.0); }).find("ramp"),
            std::string::npos);
  RegularWave bad;  // default-constructed: zeros, rebuilt and refused
  EXPECT_THROW(PistonWavemaker(bad, 1.0), std::invalid_argument);
}

TEST(RegularWave, ValidityWarningsFollowUrsellAndSecondHarmonic) {
  // Small intermediate-depth wave: Ursell 9.4, a2/a1 = 0.12.
  EXPECT_EQ(validity_warning(make_regular_wave(0.02, 1.2, 0.16, kG, 2)), "");
  EXPECT_EQ(validity_warning(make_regular_wave(0.02, 1.2, 0.16, kG, 1)), "");
  // Long wave in shallow water, kh = 0.30: Ursell 42.8 (mpmath) > 8 pi^2 / 3.
  for (int order : {1, 2}) {
    const RegularWave w = make_regular_wave(0.02, 3.0, 0.2, kG, order);
    EXPECT_LT(rel_err(w.ursell, 42.8370675645938977560706226959), 1e-12);
    const std::string msg = validity_warning(w);
    EXPECT_NE(msg.find("Ursell"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cnoidal"), std::string::npos) << msg;
    EXPECT_NE(msg.find(order == 1 ? "Airy" : "Stokes"), std::string::npos) << msg;
  }
  // Steep wave at kh = 1: Ursell 17.4 but a2/a1 = 0.301 (mpmath) > 1/4, a second-order
  // concern only.
  const double h = 0.3;
  const double T = period_for_kh(1.0, h);
  const double H = 0.07 * 2.0 * kPi * h;
  const RegularWave steep = make_regular_wave(H, T, h, kG, 2);
  EXPECT_LT(steep.ursell, kMadsenMaxUrsell);
  EXPECT_LT(rel_err(second_harmonic_ratio(steep), 0.301181210242833397834523172729), 1e-10);
  const std::string msg = validity_warning(steep);
  EXPECT_NE(msg.find("secondary crest"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("Ursell"), std::string::npos) << msg;
  EXPECT_EQ(validity_warning(make_regular_wave(H, T, h, kG, 1)), "");
  // The thresholds are the documented ones.
  EXPECT_DOUBLE_EQ(kMadsenMaxUrsell, 8.0 * kPi * kPi / 3.0);
  EXPECT_DOUBLE_EQ(kMaxSecondHarmonicRatio, 0.25);
}

// ---------------------------------------------------------------------------------------------
// Wavemaker

TEST(PistonWavemaker, RegularTheoryIsParsedAndPassesTheWaveOn) {
  EXPECT_EQ(parse_wave_theory("regular"), WaveTheory::kRegular);
  EXPECT_STREQ(to_string(WaveTheory::kRegular), "regular");
  // The generic constructor (what existing callers use) makes the default order.
  PistonWavemaker generic(WaveTheory::kRegular, 0.02, 1.2, 0.16, kG, 1.0);
  ASSERT_NE(generic.regular_wave(), nullptr);
  EXPECT_EQ(generic.regular_wave()->order, kDefaultRegularOrder);
  EXPECT_EQ(generic.cnoidal_wave(), nullptr);
  EXPECT_EQ(generic.substep(), 0.0);
  PistonWavemaker first(make_regular_wave(0.02, 1.2, 0.16, kG, 1), 1.0);
  EXPECT_EQ(first.regular_wave()->order, 1);
  EXPECT_EQ(first.theory(), WaveTheory::kRegular);

  const RegularWave &w = *generic.regular_wave();
  const double Tr = 1.0 * w.T;
  for (double t : {0.0, 0.3, 1.1, 4.56}) {
    EXPECT_EQ(generic.position(t), paddle_position(w, t, Tr));
    EXPECT_EQ(generic.velocity(t), paddle_velocity(w, t, Tr));
    EXPECT_EQ(generic.target_elevation(t, 0.05), ramped_eta(w, generic.position(t) + 0.05, t, Tr));
  }
  // After the ramp the target is the full Stokes elevation at the paddle's position.
  EXPECT_NEAR(generic.target_elevation(3.3, 0.0), eta(w, generic.position(3.3), 3.3), 1e-16);
  EXPECT_EQ(generic.target_elevation(-1.0), 0.0);
  EXPECT_THROW(generic.position(std::nan("")), std::invalid_argument);

  // The stroke calibration scales every output.
  PistonWavemaker gained(WaveTheory::kRegular, 0.02, 1.2, 0.16, kG, 1.0);
  gained.set_paddle_gain(1.5);
  EXPECT_DOUBLE_EQ(gained.position(2.7), 1.5 * generic.position(2.7));
  EXPECT_DOUBLE_EQ(gained.velocity(2.7), 1.5 * generic.velocity(2.7));
  EXPECT_DOUBLE_EQ(gained.stroke_estimate(), 1.5 * generic.stroke_estimate());
  EXPECT_DOUBLE_EQ(gained.displacement_bounds(10.0).second, 1.5 * generic.displacement_bounds(10.0).second);
}

}  // namespace
}  // namespace mpsflume
