#include "waves/regular_wave.hpp"
#include "waves/wave_input_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "waves/irregular_wave.hpp"

namespace mpsflume {
namespace {

constexpr double kPi = 3.14159265358979323846;

// cosh(kh) (2 + cosh 2kh) / sinh^3(kh), written as 3 coth / sinh^2 + 2 coth (cosh 2kh =
// 1 + 2 sinh^2): cosh 2kh and sinh^3 overflow separately from kh ~ 355 on, their ratio does
// not, and 1 / sinh^2 simply underflows to 0 in deep water.
double bound_factor(double kh) {
  const double s = std::sinh(kh);
  const double coth = 1.0 / std::tanh(kh);
  return 3.0 * coth / (s * s) + 2.0 * coth;
}

struct Ramp {
  double r;   // r(t)
  double dr;  // r'(t)
};

Ramp ramp_at(double t, double ramp_time) {
  if (!(t < ramp_time)) return {1.0, 0.0};
  const double a = kPi / ramp_time;
  return {0.5 * (1.0 - std::cos(a * t)), 0.5 * a * std::sin(a * t)};
}

// 2 pi times the fractional part of s: the argument of the trigonometric functions stays in
// [0, 2 pi) however long the run, so late times keep the digits of early ones.
double folded_angle(double s) {
  return 2.0 * kPi * (s - std::floor(s));
}

}  // namespace

RegularWave make_regular_wave(double H, double T, double h, double g, int order) {
  require_positive(H, "regular wave height H (-wave_height)");
  require_positive(T, "regular wave period T (-wave_period)");
  require_positive(h, "water depth h");
  require_positive(g, "gravity g");
  if (order != 1 && order != 2) {
    std::ostringstream msg;
    msg << "regular wave order (-wave_order) must be 1 or 2, got " << order;
    throw std::invalid_argument(msg.str());
  }

  RegularWave w;
  w.order = order;
  w.H = H;
  w.T = T;
  w.h = h;
  w.g = g;
  w.omega = 2.0 * kPi / T;
  w.k = linear_wavenumber(w.omega, h, g);
  w.kh = w.k * h;
  w.L = 2.0 * kPi / w.k;
  w.C = w.omega / w.k;
  w.transfer = piston_transfer(w.kh);
  w.stroke = H / w.transfer;
  w.steepness = H / w.L;
  w.breaking_steepness = kMicheSteepness * std::tanh(w.kh);
  if (!(w.steepness <= w.breaking_steepness)) {
    std::ostringstream msg;
    msg << "regular wave: steepness H/L = " << w.steepness << " (H = " << H << " m from -wave_height, L = " << w.L
        << " m from -wave_period " << T << " s at depth " << h << " m) exceeds the Miche breaking limit "
        << kMicheSteepness << " tanh(kh) = " << w.breaking_steepness
        << "; lower -wave_height (or, in deeper water, lengthen -wave_period)";
    throw std::invalid_argument(msg.str());
  }
  w.ursell = H * w.L * w.L / (h * h * h);
  if (order == 2) {
    w.a2 = w.k * H * H / 16.0 * bound_factor(w.kh);
    const double s = std::sinh(w.kh);
    const double three_cosh_over_sinh3 = 3.0 / (std::tanh(w.kh) * s * s);
    w.paddle_second = H * H / (32.0 * h) * (three_cosh_over_sinh3 - 2.0 / w.transfer);
  }
  return w;
}

double second_harmonic_ratio(const RegularWave &w) {
  return w.k * w.H / 8.0 * bound_factor(w.kh);
}

double eta(const RegularWave &w, double x, double t) {
  const double theta = folded_angle(x / w.L - t / w.T);
  return 0.5 * w.H * std::cos(theta) + w.a2 * std::cos(2.0 * theta);
}

double ramped_eta(const RegularWave &w, double x, double t, double ramp_time) {
  if (!(t > 0.0)) return 0.0;
  const double r = ramp_at(t, ramp_time).r;
  const double theta = folded_angle(x / w.L - t / w.T);
  return r * 0.5 * w.H * std::cos(theta) + r * r * w.a2 * std::cos(2.0 * theta);
}

double paddle_position(const RegularWave &w, double t, double ramp_time) {
  if (!(t > 0.0)) return 0.0;
  const double r = ramp_at(t, ramp_time).r;
  const double phi = folded_angle(t / w.T);
  return r * 0.5 * w.stroke * std::sin(phi) + r * r * w.paddle_second * std::sin(2.0 * phi);
}

double paddle_velocity(const RegularWave &w, double t, double ramp_time) {
  if (t < 0.0) return 0.0;
  const Ramp rp = ramp_at(t, ramp_time);
  const double phi = folded_angle(t / w.T);
  const double a = 0.5 * w.stroke;
  const double b = w.paddle_second;
  return rp.dr * a * std::sin(phi) + rp.r * a * w.omega * std::cos(phi) + 2.0 * rp.r * rp.dr * b * std::sin(2.0 * phi) +
         rp.r * rp.r * 2.0 * w.omega * b * std::cos(2.0 * phi);
}

std::pair<double, double> paddle_extremes(const RegularWave &w) {
  // X(phi) = A sin phi + B sin 2 phi; X' = 0 is 4 B c^2 + A c - 2 B = 0 in c = cos phi, and at
  // a root X = sin phi (A + 2 B c) with either sign of sin phi. The root near 0 is taken in the
  // form without cancellation for small B; the other one (product of the roots -1/2) is
  // outside [-1, 1] unless |B| > A / 4.
  const double A = 0.5 * w.stroke;
  const double B = w.paddle_second;
  const double D = std::sqrt(A * A + 32.0 * B * B);
  double roots[2] = {4.0 * B / (A + D), 2.0};
  if (B != 0.0) roots[1] = -(A + D) / (8.0 * B);
  double top = 0.0;
  for (double c : roots) {
    if (!(std::fabs(c) <= 1.0)) continue;
    top = std::fmax(top, std::sqrt(1.0 - c * c) * std::fabs(A + 2.0 * B * c));
  }
  return {-top, top};
}

std::string validity_warning(const RegularWave &w) {
  std::ostringstream msg;
  if (w.ursell > kMadsenMaxUrsell) {
    msg << "Ursell number H L^2/h^3 = " << w.ursell << " is above 8 pi^2/3 = " << kMadsenMaxUrsell << ": "
        << (w.order == 1 ? "linear (Airy) theory is" : "second-order Stokes theory and Madsen's paddle correction are")
        << " poor in water this shallow; cnoidal theory (-wave_type cnoidal) fits better";
  }
  if (w.order == 2) {
    const double ratio = second_harmonic_ratio(w);
    if (ratio > kMaxSecondHarmonicRatio) {
      if (msg.tellp() > 0) msg << "; ";
      msg << "the second harmonic is " << ratio << " of the first, above " << kMaxSecondHarmonicRatio
          << ": the second-order profile has a secondary crest in its trough";
    }
  }
  return msg.str();
}

}  // namespace mpsflume
