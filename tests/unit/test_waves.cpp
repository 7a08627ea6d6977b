// Wave theories and the piston wavemaker.
//
// Reference numbers marked "mpmath" were computed independently of this code with mpmath at
// 30 significant digits (its own ellipk/ellipe and root finder, the same formulas as
// cnoidal_wave.hpp states), so they check the double-precision solver, not the formulas.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>

#include "waves/cnoidal_wave.hpp"
#include "waves/piston_wavemaker.hpp"
#include "waves/solitary_wave.hpp"

namespace mpsflume {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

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

struct CnoidalCase {
  double H, T, h;
};

// Sorensen's textbook example, the two flume waves at depths where cnoidal theory applies,
// a tiny wave (m -> 0) and a very long one (1 - m = 7e-22, m rounds to 1 in double).
const std::vector<CnoidalCase> &cnoidal_cases() {
  static const std::vector<CnoidalCase> cases = {
      {2.0, 14.0, 4.0}, {0.0936134634907, 1.0, 0.15}, {0.114352692776, 1.5, 0.25}, {0.001, 5.0, 1.0}, {0.1, 30.0, 0.5}};
  return cases;
}

// ---------------------------------------------------------------------------------------------
// Cnoidal wave

TEST(CnoidalWave, ParameterSolvesDefiningPeriodRelation) {
  for (const auto &c : cnoidal_cases()) {
    const CnoidalWave w = make_cnoidal_wave(c.H, c.T, c.h, kG);
    const double target = kG * c.H * c.T * c.T / (c.h * c.h);
    // Bisection runs until the bracket in ln(m/(1-m)) cannot shrink, so the residual is at the
    // rounding level of K^2 (~1e-15); 1e-10 is the accuracy the formulation needs.
    EXPECT_LT(rel_err(16.0 * w.m * w.K * w.K / 3.0, target), 1e-10) << "H=" << c.H << " T=" << c.T;
    EXPECT_GT(w.m1, 0.0);
    EXPECT_LT(w.m1, 1.0);
    EXPECT_NEAR(w.m + w.m1, 1.0, 1e-15);
  }
}

TEST(CnoidalWave, MatchesIndependentHighPrecisionSolution) {
  struct Ref {
    CnoidalCase c;
    double m1, K, E, C, L, trough, ursell;
  };
  // mpmath, 30 digits.
  const Ref refs[] = {
      {{2.0, 14.0, 4.0},
       2.36168574304e-5,
       6.71310299425,
       1.00007336717,
       7.13039003012,
       99.8254604217,
       -0.297906479623,
       311.410079637},
      {{0.0936134634907, 1.0, 0.15},
       0.0566562504216,
       2.8482496277,
       1.06685082894,
       1.18615554808,
       1.18615554808,
       -0.03154779419,
       39.0254415362},
      {{0.114352692776, 1.5, 0.25},
       0.0581844880176,
       2.83548052303,
       1.06828916704,
       1.53863136948,
       2.30794705422,
       -0.0386802999735,
       38.9832508951},
      {{0.001, 5.0, 1.0},
       0.981535891634,
       1.57812345232,
       1.56352019075,
       3.04806476422,
       15.2403238211,
       -0.000498835211656,
       0.232267470172},
      {{0.1, 30.0, 0.5},
       7.12734167611e-22,
       25.7327612199,
       1.0,
       2.41037591596,
       72.3112774789,
       -0.0038860967599,
       4183.13668051},
  };
  for (const auto &r : refs) {
    const CnoidalWave w = make_cnoidal_wave(r.c.H, r.c.T, r.c.h, kG);
    // References are quoted to 12 digits; 1 - m is the most sensitive (d ln m1 = -2 dK), so it
    // gets 1e-9 and everything else 1e-10.
    EXPECT_LT(rel_err(w.m1, r.m1), 1e-9) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.K, r.K), 1e-10) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.E, r.E), 1e-10) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.C, r.C), 1e-10) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.L, r.L), 1e-10) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.eta_trough, r.trough), 1e-10) << "T=" << r.c.T;
    EXPECT_LT(rel_err(w.ursell, r.ursell), 1e-10) << "T=" << r.c.T;
    EXPECT_DOUBLE_EQ(w.eta_crest, w.eta_trough + w.H);
  }
}

TEST(CnoidalWave, EllipticIntegralsAgreeWithLegendreAndAsymptoticForms) {
  // Moderate m: GSL's Legendre-form routines are accurate there, and differ from the Carlson
  // forms used inside only by rounding.
  const CnoidalWave mid = make_cnoidal_wave(0.0936134634907, 1.0, 0.15, kG);
  const double k = std::sqrt(mid.m);
  EXPECT_LT(rel_err(mid.K, gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE)), 1e-13);
  EXPECT_LT(rel_err(mid.E, gsl_sf_ellint_Ecomp(k, GSL_PREC_DOUBLE)), 1e-13);

  // 1 - m = 7e-22: K = ln(4 / sqrt(1 - m)) + O((1 - m) ln) (A&S 17.3.26) to far below double
  // rounding, and E = 1 likewise, although m itself is exactly 1.0 in double. E is formed as
  // K - m RD / 3 with K = 25.7, so its rounding error is a few eps * K ~ 1e-14.
  const CnoidalWave lng = make_cnoidal_wave(0.1, 30.0, 0.5, kG);
  EXPECT_EQ(lng.m, 1.0);
  EXPECT_LT(rel_err(lng.K, std::log(4.0 / std::sqrt(lng.m1))), 1e-14);
  EXPECT_NEAR(lng.E, 1.0, 8.0 * std::numeric_limits<double>::epsilon() * lng.K);
}

TEST(CnoidalWave, WavelengthAndCelerityMatchPublishedTextbookExample) {
  // Sorensen, Basic Coastal Engineering, Example 3.3-1: T = 14 s, H = 2 m, d = 4 m gives
  // L = 98.0 m and C = 98.0 / 14 = 7.0 m/s. The book reads Ur = 300 off the log-scale design
  // chart and takes L = sqrt(Ur d^3 / H); a chart reading of Ur to about +-5 % moves L by
  // +-2.5 %, which is the tolerance here (this code gives Ur = 311, L = 99.8 m: 1.9 % high).
  const CnoidalWave w = make_cnoidal_wave(2.0, 14.0, 4.0, kG);
  EXPECT_LT(rel_err(w.L, 98.0), 0.025);
  EXPECT_LT(rel_err(w.C, 7.0), 0.025);
  EXPECT_LT(rel_err(w.ursell, 300.0), 0.05);
}

TEST(CnoidalWave, SmallAmplitudeLimitRecoversLinearDispersion) {
  // H/h = 0.001, T sqrt(g/h) = 15.7: m = 0.018. Cnoidal theory then reduces to the long-wave
  // expansion c = sqrt(g h)(1 - (kh)^2 / 6) of linear dispersion; with kh = 0.41 the first
  // neglected term is ~0.1 (kh)^4 = 3e-3, so 0.5 % bounds it.
  const CnoidalWave w = make_cnoidal_wave(0.001, 5.0, 1.0, kG);
  const double L_lin = linear_wavelength(5.0, 1.0, kG);
  EXPECT_LT(rel_err(w.L, L_lin), 0.005);
  EXPECT_LT(rel_err(w.C, L_lin / 5.0), 0.005);
  // ... and not to the non-dispersive sqrt(g h) T: the dispersive correction is 2.7 %.
  EXPECT_GT(rel_err(w.L, std::sqrt(kG * 1.0) * 5.0), 0.02);
  // The profile becomes a cosine about still water: trough -H/2 + m H / 16 + O(m^2).
  EXPECT_NEAR(w.eta_trough / w.H, -0.5, 2e-3);
}

TEST(CnoidalWave, LongPeriodLimitIsSolitary) {
  // T = 60 s at h = 0.5 m: 1 - m = 2e-44 and K = 51.5, a train of solitary waves. Celerity is
  // sqrt(g h)(1 + H/(2h) - 3H/(2hK)); the last term, which vanishes only like 1/ln(1/(1-m)),
  // is 0.6 % here, and Goring's sqrt(g (h + H)) differs from the first two terms by
  // H^2/(8h^2) = 0.5 %, so both agree with C to 1 %.
  const double H = 0.1;
  const double h = 0.5;
  const CnoidalWave w = make_cnoidal_wave(H, 60.0, h, kG);
  EXPECT_GT(w.K, 50.0);
  EXPECT_LT(rel_err(w.C, std::sqrt(kG * (h + H))), 0.01);
  EXPECT_LT(rel_err(w.C, std::sqrt(kG * h) * (1.0 + 0.5 * H / h)), 0.01);
  // Trough H (lambda_c - mu) -> -H E / K = -H / K as 1 - m -> 0, again only logarithmically,
  // so the check is against -H/K at rounding level, plus the 2 % it amounts to at K = 51.5.
  EXPECT_NEAR(w.eta_trough, -H / w.K, 1e-15);
  EXPECT_LT(std::fabs(w.eta_trough), 0.02 * H);
  EXPECT_NEAR(w.eta_crest, H, 0.02 * H);
  // The profile stays finite and correct where m has rounded to 1.
  EXPECT_DOUBLE_EQ(eta(w, 0.0, 0.0), w.eta_crest);
  EXPECT_NEAR(eta(w, 0.5 * w.L, 0.0), w.eta_trough, 1e-15);
}

TEST(CnoidalWave, SurfaceHasZeroMeanOverAWavelength) {
  // First-order theory places the trough at H (lambda_c - mu) precisely so that the mean of
  // eta is zero. The periodic trapezoid rule converges geometrically for this analytic
  // integrand; 8192 points put ~150 points across even the K = 25.7 crest, so the quadrature
  // error is at rounding level and 1e-9 H is a loose bound (the brief asked for 1e-3 H).
  for (const auto &c : cnoidal_cases()) {
    const CnoidalWave w = make_cnoidal_wave(c.H, c.T, c.h, kG);
    const int n = 8192;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) sum += eta(w, w.L * j / n, 0.3 * w.T);
    EXPECT_LT(std::fabs(sum / n), 1e-9 * c.H) << "T=" << c.T;
  }
}

TEST(CnoidalWave, SurfaceIsPeriodicAndSpansTroughToCrest) {
  const CnoidalWave w = make_cnoidal_wave(0.114352692776, 1.5, 0.25, kG);
  // Tolerances are rounding of the phase x/L - t/T at the arguments used (~1e-15 H).
  EXPECT_NEAR(eta(w, 0.0, 0.0), w.eta_crest, 1e-14);
  EXPECT_NEAR(eta(w, 0.5 * w.L, 0.0), w.eta_trough, 1e-14);
  EXPECT_NEAR(eta(w, 0.0, 0.5 * w.T), w.eta_trough, 1e-14);
  for (double x : {0.1, 0.77, 1.9}) {
    const double e = eta(w, x, 0.2);
    EXPECT_NEAR(eta(w, x + w.L, 0.2), e, 1e-14);
    EXPECT_NEAR(eta(w, x, 0.2 + 7.0 * w.T), e, 1e-13);
    EXPECT_NEAR(eta(w, x + w.C * 0.4, 0.2 + 0.4), e, 1e-14);  // travels at C without change
    EXPECT_GE(e, w.eta_trough - 1e-15);
    EXPECT_LE(e, w.eta_crest + 1e-15);
    EXPECT_DOUBLE_EQ(velocity(w, x, 0.2), w.C * e / (w.h + e));
  }
}

TEST(CnoidalWave, RejectsInvalidInputsNamingTheQuantity) {
  EXPECT_NE(thrown_message([] { make_cnoidal_wave(0.0, 1.0, 0.2, kG); }).find("height"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_cnoidal_wave(0.1, -1.0, 0.2, kG); }).find("period"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_cnoidal_wave(0.1, 1.0, std::nan(""), kG); }).find("depth"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_cnoidal_wave(0.1, 1.0, 0.2, 0.0); }).find("gravity"), std::string::npos);
  EXPECT_NE(
      thrown_message([] { make_cnoidal_wave(0.1, 1.0, std::numeric_limits<double>::infinity(), kG); }).find("depth"),
      std::string::npos);
  // Deep water (h/L0 = 25): first-order cnoidal celerity turns negative.
  EXPECT_NE(thrown_message([] { make_cnoidal_wave(0.01, 0.5, 10.0, kG); }).find("celerity"), std::string::npos);
}

TEST(CnoidalWave, ValidityWarningFlagsLowUrsellAndBreaking) {
  // Inside the range: Ur = 39, H/h = 0.62.
  EXPECT_EQ(validity_warning(make_cnoidal_wave(0.0936134634907, 1.0, 0.15, kG)), "");
  // Ur = 6.5 (H0 = 0.1 m, T = 1 s shoaled to 0.3 m).
  const std::string low = validity_warning(make_cnoidal_wave(0.0916, 1.0, 0.3, kG));
  EXPECT_NE(low.find("Ursell"), std::string::npos);
  EXPECT_EQ(low.find("breaking"), std::string::npos);
  // H/h = 1.34 (H0 = 0.118 m, T = 1.5 s shoaled to 0.1 m), Ur = 580.
  const std::string high = validity_warning(make_cnoidal_wave(0.1342, 1.5, 0.1, kG));
  EXPECT_NE(high.find("breaking"), std::string::npos);
  EXPECT_EQ(high.find("Ursell"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Linear dispersion and shoaling

TEST(LinearShoaling, MatchesHandComputedLinearTheory) {
  // By hand, T = 1.0 s, h = 0.15 m, g = 9.81:
  //   omega^2 h / g = (2 pi)^2 0.15 / 9.81 = 0.603646;  kh tanh kh = 0.603646 -> kh = 0.864266
  //   (tanh 0.864266 = 0.698449; 0.864266 * 0.698449 = 0.603646)
  //   n = (1 + 2kh / sinh 2kh) / 2 = (1 + 1.728532 / 2.727416) / 2 = 0.816881
  //   c = omega h / kh = 6.283185 * 0.15 / 0.864266 = 1.090495 m/s;  cg = n c = 0.890805 m/s
  //   cg0 = g T / (4 pi) = 0.780655 m/s;  Ks = sqrt(0.780655 / 0.890805) = 0.936135
  // T = 1.5 s, h = 0.25 m: omega^2 h / g = 0.447145 -> kh = 0.722792, n = 0.860610,
  //   c = 1.448823 m/s, cg = 1.246871 m/s, cg0 = 1.170982 m/s, Ks = 0.969091.
  // The hand values carry 6 digits, hence 2e-6.
  EXPECT_LT(rel_err(shoaling_coefficient(1.0, 0.15, kG), 0.936135), 2e-6);
  EXPECT_LT(rel_err(shoaling_coefficient(1.5, 0.25, kG), 0.969091), 2e-6);
  EXPECT_LT(rel_err(shoal_offshore_height(0.1, 1.0, 0.15, kG), 0.0936135), 2e-6);
  EXPECT_LT(rel_err(shoal_offshore_height(0.118, 1.5, 0.25, kG), 0.118 * 0.969091), 2e-6);
  EXPECT_LT(rel_err(linear_wavelength(1.0, 0.15, kG), 1.090495), 2e-6);
  EXPECT_LT(rel_err(linear_wavelength(5.0, 1.0, kG), 15.239334), 2e-6);  // mpmath
}

TEST(LinearShoaling, ReachesDeepAndShallowWaterLimits) {
  // h/L0 = 64: tanh kh = 1 to double precision, so Ks = 1 and L = g T^2 / (2 pi) exactly.
  EXPECT_NEAR(shoaling_coefficient(1.0, 100.0, kG), 1.0, 1e-14);
  EXPECT_LT(rel_err(linear_wavelength(1.0, 100.0, kG), kG / (2.0 * kPi)), 1e-14);
  // kh = 0.02: cg = sqrt(g h)(1 - (kh)^2 / 2 + ...), so Green's-law Ks = sqrt(cg0 / sqrt(g h))
  // holds to (kh)^2 / 4 = 1e-4.
  const double shallow = std::sqrt(kG * 10.0 / (4.0 * kPi) / std::sqrt(kG * 0.01));
  EXPECT_LT(rel_err(shoaling_coefficient(10.0, 0.01, kG), shallow), 2e-4);
}

TEST(LinearShoaling, RejectsNonPositiveInputs) {
  EXPECT_NE(thrown_message([] { shoal_offshore_height(-0.1, 1.0, 0.2, kG); }).find("H0"), std::string::npos);
  EXPECT_NE(thrown_message([] { linear_wavelength(1.0, 0.0, kG); }).find("depth"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Solitary wave (Goring)

TEST(SolitaryWave, PaddleStrokeEqualsGoringStroke) {
  for (double H : {0.02, 0.1, 0.2}) {
    const double h = 0.3;
    const SolitaryWave w = make_solitary_wave(H, h, kG);
    const double S = std::sqrt(16.0 * H * h / 3.0);
    EXPECT_LT(rel_err(stroke(w), S), 1e-14);
    // 0.1 % of the ideal motion is cut off at each end by design, so the generated stroke is
    // 0.2 % short; 0.5 % is the tolerance asked for.
    const double travelled = paddle_position(w, duration(w)) - paddle_position(w, 0.0);
    EXPECT_LT(rel_err(travelled, S), 0.005) << "H=" << H;
    EXPECT_GT(travelled, 0.997 * S);
    EXPECT_EQ(paddle_position(w, 0.0), 0.0);
    // The paddle only moves forward.
    double prev = 0.0;
    for (int j = 1; j <= 200; ++j) {
      const double X = paddle_position(w, duration(w) * j / 200.0);
      EXPECT_GE(X, prev);
      prev = X;
    }
  }
}

TEST(SolitaryWave, PaddleVelocityIsDerivativeOfPosition) {
  const SolitaryWave w = make_solitary_wave(0.1, 0.3, kG);
  const double d = 1e-4;
  for (double f : {0.1, 0.3, 0.5, 0.62, 0.9}) {
    const double t = f * duration(w);
    const double fd = (paddle_position(w, t + d) - paddle_position(w, t - d)) / (2.0 * d);
    // Central difference error d^2 X''' / 6 with X''' ~ v_max (c k / h)^2 ~ 5 m/s^3 gives
    // ~1e-8 m/s, against a peak velocity of 0.5 m/s.
    EXPECT_NEAR(paddle_velocity(w, t), fd, 1e-7) << "t=" << t;
  }
  // The start is a velocity jump of c eta/(h + eta) with eta = 0.004 H: under 1 % of the peak.
  const double peak = w.c * w.H / (w.h + w.H);
  EXPECT_LT(paddle_velocity(w, 0.0), 0.01 * peak);
  EXPECT_EQ(paddle_velocity(w, -1.0), 0.0);
}

TEST(SolitaryWave, ClosedFormSolvesPistonEquation) {
  // Integrate dX/dt = c eta(X, t) / (h + eta(X, t)) with RK4 independently of the closed form;
  // 20000 steps over the motion give a global RK4 error ~1e-12 m, so 1e-9 m is a safe bound
  // that still catches any sign or offset slip in lambda.
  const SolitaryWave w = make_solitary_wave(0.15, 0.3, kG);
  const auto f = [&w](double t, double X) {
    const double e = eta(w, X, t);
    return w.c * e / (w.h + e);
  };
  const int n = 20000;
  const double dt = duration(w) / n;
  double X = 0.0;
  for (int j = 0; j < n; ++j) {
    const double t = j * dt;
    const double k1 = f(t, X);
    const double k2 = f(t + 0.5 * dt, X + 0.5 * dt * k1);
    const double k3 = f(t + 0.5 * dt, X + 0.5 * dt * k2);
    const double k4 = f(t + dt, X + dt * k3);
    X += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_NEAR(paddle_position(w, duration(w)), X, 1e-9);
}

TEST(SolitaryWave, RejectsNonPositiveInputsAndWarnsAboveBreaking) {
  EXPECT_NE(thrown_message([] { make_solitary_wave(0.0, 0.3, kG); }).find("height"), std::string::npos);
  EXPECT_NE(thrown_message([] { make_solitary_wave(0.1, -0.3, kG); }).find("depth"), std::string::npos);
  EXPECT_EQ(validity_warning(make_solitary_wave(0.15, 0.3, kG)), "");
  EXPECT_NE(validity_warning(make_solitary_wave(0.27, 0.3, kG)).find("breaking"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Piston wavemaker

TEST(PistonWavemaker, CnoidalIntegrationConvergesWithSubstep) {
  const double H = 0.114352692776;
  PistonWavemaker coarse(WaveTheory::kCnoidal, H, 1.5, 0.25, kG, 2.0, 2000);
  PistonWavemaker fine(WaveTheory::kCnoidal, H, 1.5, 0.25, kG, 2.0, 4000);
  // RK4 at T/2000 has a global error ~1e-13 m here (observed); 1e-8 m is the brief's bound.
  for (double t : {1.5, 3.7 * 1.5, 10.0}) {
    EXPECT_NEAR(coarse.position(t), fine.position(t), 1e-8) << "t=" << t;
    EXPECT_NEAR(coarse.velocity(t), fine.velocity(t), 1e-8) << "t=" << t;
  }
}

TEST(PistonWavemaker, CnoidalPositionIsPureFunctionOfTime) {
  const double H = 0.0936134634907;
  const double T = 1.0;
  PistonWavemaker sequential(WaveTheory::kCnoidal, H, T, 0.15, kG, 2.0);
  std::vector<double> times;
  for (int j = 0; j <= 400; ++j) times.push_back(0.0137 * j);
  std::vector<double> xs;
  std::vector<double> vs;
  for (double t : times) {
    xs.push_back(sequential.position(t));
    vs.push_back(sequential.velocity(t));
    EXPECT_EQ(sequential.position(t), xs.back());  // repeated t
  }
  // Bitwise equality, not a tolerance: a restart from a checkpoint must reproduce X(t)
  // exactly, whatever history the object has.
  for (std::size_t j = times.size(); j-- > 0;) {
    EXPECT_EQ(sequential.position(times[j]), xs[j]) << "backwards t=" << times[j];
    EXPECT_EQ(sequential.velocity(times[j]), vs[j]) << "backwards t=" << times[j];
    if (j % 25 != 0) continue;  // a fresh object costs ~10 ms (its drift diagnostic)
    PistonWavemaker fresh(WaveTheory::kCnoidal, H, T, 0.15, kG, 2.0);
    EXPECT_EQ(fresh.position(times[j]), xs[j]) << "t=" << times[j];
    EXPECT_EQ(fresh.velocity(times[j]), vs[j]) << "t=" << times[j];
  }
}

TEST(PistonWavemaker, CnoidalSteadyStrokeMatchesTheoryAndHasNoDrift) {
  const double H = 0.114352692776;
  const double T = 1.5;
  PistonWavemaker pm(WaveTheory::kCnoidal, H, T, 0.25, kG, 2.0);
  // After the ramp every period is the same in the paddle's phase theta = X/L - t/T:
  // dX/dtheta = -L eta / h, so max - min over a period is (L/h) * integral of max(eta, 0),
  // which stroke_estimate() evaluates by a trapezoid rule that is second order at the two
  // zero crossings (~1e-6 relative at 2000 points); sampling X at T/20000 adds ~1e-8.
  double lo = 1e300;
  double hi = -1e300;
  for (int j = 0; j <= 20000; ++j) {
    const double X = pm.position(4.0 * T + T * j / 20000.0);
    lo = std::fmin(lo, X);
    hi = std::fmax(hi, X);
  }
  EXPECT_LT(rel_err(hi - lo, pm.stroke_estimate()), 1e-5);
  // The same relation makes the drift per period (L/h) * mean(eta) = 0: the paddle returns to
  // the same place every period. RK4 and rounding leave ~1e-14 m per period.
  EXPECT_NEAR(pm.position(5.0 * T), pm.position(4.0 * T), 1e-10);
  EXPECT_LT(std::fabs(pm.mean_drift_per_period()), 1e-10);
  // The bounds a case builder sizes the flume with enclose the whole motion.
  // They sample X on the substep grid only, which can miss an extreme by ~1e-6 of the stroke.
  const auto bounds = pm.displacement_bounds(6.0 * T);
  EXPECT_LE(bounds.first, lo + 1e-5 * pm.stroke_estimate());
  EXPECT_GE(bounds.second, hi - 1e-5 * pm.stroke_estimate());
  EXPECT_LT(bounds.second - bounds.first, 1.1 * pm.stroke_estimate());
}

TEST(PistonWavemaker, RampStartsPaddleFromRest) {
  const double H = 0.0936134634907;
  const double T = 1.0;
  const double h = 0.15;
  PistonWavemaker ramped(WaveTheory::kCnoidal, H, T, h, kG, 2.0);
  EXPECT_EQ(ramped.position(0.0), 0.0);
  EXPECT_EQ(ramped.velocity(0.0), 0.0);
  EXPECT_EQ(ramped.velocity(-0.5), 0.0);
  // Ramp factor 1/2 halfway through the ramp, 1 after it.
  const CnoidalWave &w = *ramped.cnoidal_wave();
  EXPECT_DOUBLE_EQ(ramped.velocity(1.0), 0.5 * velocity(w, ramped.position(1.0), 1.0));
  EXPECT_DOUBLE_EQ(ramped.velocity(2.5), velocity(w, ramped.position(2.5), 2.5));
  // Without a ramp the paddle starts under the crest at the crest velocity.
  PistonWavemaker abrupt(WaveTheory::kCnoidal, H, T, h, kG, 0.0);
  EXPECT_DOUBLE_EQ(abrupt.velocity(0.0), w.C * w.eta_crest / (h + w.eta_crest));
}

TEST(PistonWavemaker, SolitaryUsesClosedFormAndNoneStaysAtRest) {
  PistonWavemaker sol(WaveTheory::kSolitary, 0.1, 0.0, 0.3, kG);
  const SolitaryWave w = make_solitary_wave(0.1, 0.3, kG);
  for (double t : {0.0, 0.4, 1.1, 2.0}) {
    EXPECT_EQ(sol.position(t), paddle_position(w, t));
    EXPECT_EQ(sol.velocity(t), paddle_velocity(w, t));
  }
  EXPECT_EQ(sol.stroke_estimate(), stroke(w));
  EXPECT_EQ(sol.mean_drift_per_period(), 0.0);
  ASSERT_NE(sol.solitary_wave(), nullptr);
  EXPECT_EQ(sol.cnoidal_wave(), nullptr);

  PistonWavemaker none(WaveTheory::kNone, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(none.position(3.0), 0.0);
  EXPECT_EQ(none.velocity(3.0), 0.0);
  EXPECT_EQ(none.displacement_bounds(3.0), std::make_pair(0.0, 0.0));
}

TEST(PistonWavemaker, ParsesTheoryNamesAndRejectsBadSettings) {
  for (WaveTheory k : {WaveTheory::kNone, WaveTheory::kCnoidal, WaveTheory::kSolitary}) {
    EXPECT_EQ(parse_wave_theory(to_string(k)), k);
  }
  EXPECT_THROW(parse_wave_theory("stokes"), std::invalid_argument);
  EXPECT_NE(thrown_message([] { PistonWavemaker(WaveTheory::kCnoidal, 0.09, 1.0, 0.15, kG, -1.0); }).find("ramp"),
            std::string::npos);
  EXPECT_NE(thrown_message([] { PistonWavemaker(WaveTheory::kCnoidal, 0.09, 1.0, 0.15, kG, 2.0, 4); }).find("substeps"),
            std::string::npos);
  EXPECT_NE(thrown_message([] { PistonWavemaker(WaveTheory::kCnoidal, 0.09, 0.0, 0.15, kG); }).find("period"),
            std::string::npos);
}

}  // namespace
}  // namespace mpsflume
