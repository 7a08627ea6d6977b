#include "waves/cnoidal_wave.hpp"
#include "waves/wave_input_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>
#include <gsl/gsl_sf_elljac.h>

namespace mpsflume {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Below this Ursell number the cnoidal profile is a poor fit (SPM / CEM guidance).
constexpr double kMinCnoidalUrsell = 26.0;
// McCowan's limit for the height of a wave at a given depth.
constexpr double kBreakingRatio = 0.78;

// The root search runs in z = ln(m / (1 - m)) so that both m -> 0 and m -> 1 (where the
// interesting long waves live, 1 - m down to 1e-100 and below) are resolved with full relative
// precision. |z| <= 460 keeps 1 - m above 1e-200, inside the argument range GSL accepts for RD.
constexpr double kMaxLogit = 460.0;

// The Carlson forms take the complementary parameter directly: gsl_sf_ellint_Kcomp(k) forms
// 1 - k^2 internally, which has no correct digits left once 1 - m is below ~1e-16, and loses
// half of them already at 1e-8.
//   K = RF(0, m1, 1),   K - E = (m / 3) RD(0, m1, 1)   (DLMF 19.25.1)
struct CarlsonKD {
  double K;   // K(m)
  double RD;  // RD(0, m1, 1)
};

CarlsonKD carlson_k_rd(double m1) {
  gsl_sf_result rf;
  gsl_sf_result rd;
  const int s1 = gsl_sf_ellint_RF_e(0.0, m1, 1.0, GSL_PREC_DOUBLE, &rf);
  const int s2 = gsl_sf_ellint_RD_e(0.0, m1, 1.0, GSL_PREC_DOUBLE, &rd);
  // Only reached when the program has turned GSL's aborting error handler off.
  if (s1 != GSL_SUCCESS || s2 != GSL_SUCCESS) {
    std::ostringstream msg;
    msg << "cnoidal wave: GSL Carlson integral failed for 1 - m = " << m1 << " ("
        << gsl_strerror(s1 != GSL_SUCCESS ? s1 : s2) << ")";
    throw std::runtime_error(msg.str());
  }
  return {rf.val, rd.val};
}

double complete_k(double m1) {
  gsl_sf_result rf;
  const int status = gsl_sf_ellint_RF_e(0.0, m1, 1.0, GSL_PREC_DOUBLE, &rf);
  if (status != GSL_SUCCESS) {
    std::ostringstream msg;
    msg << "cnoidal wave: GSL RF failed for 1 - m = " << m1 << " (" << gsl_strerror(status) << ")";
    throw std::runtime_error(msg.str());
  }
  return rf.val;
}

struct Parameter {
  double m;
  double m1;
};

Parameter parameter_from_logit(double z) {
  return {1.0 / (1.0 + std::exp(-z)), 1.0 / (1.0 + std::exp(z))};
}

// 16 m K^2 / 3 increases monotonically from 0 (m -> 0) to infinity (m -> 1), so bisection on
// a sign change is guaranteed to find the unique root; it is run until the bracket cannot
// shrink any further in double, which costs ~100 RF evaluations and leaves a residual at the
// rounding level of z.
Parameter solve_parameter(double target) {
  const auto residual = [target](double z) {
    const Parameter p = parameter_from_logit(z);
    const double K = complete_k(p.m1);
    return 16.0 * p.m * K * K / 3.0 - target;
  };
  double lo = -kMaxLogit;
  double hi = kMaxLogit;
  double r_lo = residual(lo);
  double r_hi = residual(hi);
  if (r_lo > 0.0) {
    std::ostringstream msg;
    msg << "cnoidal wave: g H T^2 / h^2 = " << target
        << " is too small for any elliptic parameter m > 1e-200 (the wave is linear)";
    throw std::invalid_argument(msg.str());
  }
  if (r_hi < 0.0) {
    std::ostringstream msg;
    msg << "cnoidal wave: g H T^2 / h^2 = " << target
        << " needs 1 - m below 1e-200 (the wave is solitary; use the solitary-wave generator)";
    throw std::invalid_argument(msg.str());
  }
  for (int it = 0; it < 400; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    const double r_mid = residual(mid);
    if (r_mid < 0.0) {
      lo = mid;
      r_lo = r_mid;
    } else {
      hi = mid;
      r_hi = r_mid;
    }
  }
  return parameter_from_logit(std::fabs(r_lo) <= std::fabs(r_hi) ? lo : hi);
}

}  // namespace

CnoidalWave make_cnoidal_wave(double H, double T, double h, double g) {
  require_positive(H, "cnoidal wave height H");
  require_positive(T, "cnoidal wave period T");
  require_positive(h, "cnoidal water depth h");
  require_positive(g, "gravity g");

  CnoidalWave w;
  w.H = H;
  w.T = T;
  w.h = h;
  w.g = g;

  const Parameter p = solve_parameter(g * H * T * T / (h * h));
  w.m = p.m;
  w.m1 = p.m1;
  const CarlsonKD kd = carlson_k_rd(p.m1);
  w.K = kd.K;
  w.E = kd.K - p.m * kd.RD / 3.0;

  // With lambda_c = (1 - m)/m and mu = E/(m K), both terms are O(1/m) and cancel for small m;
  // substituting E = K - m RD / 3 gives the same quantities with the cancellation done exactly:
  //   lambda_c - mu         = RD / (3 K) - 1
  //   1 + 2 lambda_c - 3 mu = RD / K - 1 - 1/m
  const double eps = H / h;
  const double trough_factor = kd.RD / (3.0 * kd.K) - 1.0;
  const double celerity_factor = kd.RD / kd.K - 1.0 - 1.0 / p.m;

  w.C = std::sqrt(g * h) * (1.0 + 0.5 * eps * celerity_factor);
  if (!(w.C > 0.0)) {
    std::ostringstream msg;
    msg << "cnoidal wave: celerity C = " << w.C << " m/s is not positive for H = " << H << " m, T = " << T
        << " s, h = " << h << " m (first-order cnoidal theory fails in deep water; use linear or Stokes theory)";
    throw std::invalid_argument(msg.str());
  }
  w.L = w.C * T;
  w.eta_trough = H * trough_factor;
  w.eta_crest = w.eta_trough + H;
  if (!(h + w.eta_trough > 0.0)) {
    std::ostringstream msg;
    msg << "cnoidal wave: trough " << w.eta_trough << " m lies below the bed for H/h = " << eps;
    throw std::invalid_argument(msg.str());
  }
  w.ursell = H * w.L * w.L / (h * h * h);
  return w;
}

double eta(const CnoidalWave &w, double x, double t) {
  // cn^2 has period 2K and is even, so the phase is folded into [0, 1/2] wavelength before GSL
  // sees it. Besides keeping the argument small at late times, this keeps the evaluation away
  // from u = 2K: GSL rebuilds 1 - m from the rounded m, so its period differs slightly from
  // 2K when m is extremely close to 1, and the fold puts that mismatch at the flat trough.
  double phase = x / w.L - t / w.T;
  phase -= std::floor(phase + 0.5);
  const double u = 2.0 * w.K * std::fabs(phase);
  double sn = 0.0;
  double cn = 0.0;
  double dn = 0.0;
  const int status = gsl_sf_elljac_e(u, w.m, &sn, &cn, &dn);
  if (status != GSL_SUCCESS) {
    std::ostringstream msg;
    msg << "cnoidal wave: gsl_sf_elljac_e failed for m = " << w.m << " (" << gsl_strerror(status) << ")";
    throw std::runtime_error(msg.str());
  }
  return w.eta_trough + w.H * cn * cn;
}

double velocity(const CnoidalWave &w, double x, double t) {
  const double e = eta(w, x, t);
  return w.C * e / (w.h + e);
}

std::string validity_warning(const CnoidalWave &w) {
  std::ostringstream msg;
  if (w.ursell < kMinCnoidalUrsell) {
    msg << "Ursell number H L^2/h^3 = " << w.ursell << " is below " << kMinCnoidalUrsell
        << ": outside the range of cnoidal theory (Stokes or linear theory fits better)";
  }
  const double ratio = w.H / w.h;
  if (ratio > kBreakingRatio) {
    if (msg.tellp() > 0) msg << "; ";
    msg << "H/h = " << ratio << " exceeds the McCowan breaking limit " << kBreakingRatio
        << ": the wave would break at this depth";
  }
  return msg.str();
}

namespace {

// kh for omega^2 h / g = alpha, i.e. kh tanh(kh) = alpha. The starting value
// alpha / sqrt(tanh alpha) is exact in both the shallow and deep limits and within a few
// percent in between, so Newton converges in a handful of steps.
double dispersion_kh(double alpha) {
  double y = alpha / std::sqrt(std::tanh(alpha));
  for (int it = 0; it < 100; ++it) {
    const double th = std::tanh(y);
    const double f = y * th - alpha;
    const double df = th + y * (1.0 - th * th);
    double next = y - f / df;
    if (!(next > 0.0)) next = 0.5 * y;
    const double step = std::fabs(next - y);
    y = next;
    if (step <= 16.0 * 2.220446049250313e-16 * y) return y;
  }
  std::ostringstream msg;
  msg << "linear dispersion: Newton did not converge for omega^2 h / g = " << alpha;
  throw std::runtime_error(msg.str());
}

}  // namespace

double linear_wavelength(double T, double h, double g) {
  require_positive(T, "wave period T");
  require_positive(h, "water depth h");
  require_positive(g, "gravity g");
  const double omega = 2.0 * kPi / T;
  const double kh = dispersion_kh(omega * omega * h / g);
  return 2.0 * kPi * h / kh;
}

double shoaling_coefficient(double T, double h, double g) {
  require_positive(T, "wave period T");
  require_positive(h, "water depth h");
  require_positive(g, "gravity g");
  const double omega = 2.0 * kPi / T;
  const double kh = dispersion_kh(omega * omega * h / g);
  const double c = omega * h / kh;
  // 2kh / sinh(2kh) underflows harmlessly to 0 in deep water.
  const double n = 0.5 * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
  const double cg = n * c;
  const double cg0 = g * T / (4.0 * kPi);
  return std::sqrt(cg0 / cg);
}

double shoal_offshore_height(double H0, double T, double h, double g) {
  require_positive(H0, "offshore wave height H0");
  return shoaling_coefficient(T, h, g) * H0;
}

}  // namespace mpsflume
