#include "waves/solitary_wave.hpp"
#include "waves/wave_input_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpsflume {
namespace {

// Fraction of the ideal (infinitely long) paddle motion that is cut off at each end.
// tanh(k lambda / h) = 1 - 2 * kCutFraction puts the paddle at (H/k)(1 - tanh) = 0.1 % of
// the stroke past its ideal t -> -infinity position when the motion starts; in exchange it
// starts with a velocity jump of c eta / (h + eta), eta = H sech^2(k lambda / h) ~ 0.004 H.
constexpr double kCutFraction = 1.0e-3;
constexpr double kBreakingRatio = 0.78;
constexpr double kDblEps = 2.220446049250313e-16;

double sech2(double z) {
  const double c = std::cosh(z);  // overflows to inf far from the crest, giving the right 0
  return 1.0 / (c * c);
}

}  // namespace

SolitaryWave make_solitary_wave(double H, double h, double g) {
  require_positive(H, "solitary wave height H");
  require_positive(h, "solitary water depth h");
  require_positive(g, "gravity g");
  SolitaryWave w;
  w.H = H;
  w.h = h;
  w.g = g;
  w.k = std::sqrt(3.0 * H / (4.0 * h));
  w.c = std::sqrt(g * (h + H));
  w.lambda = std::atanh(1.0 - 2.0 * kCutFraction) * h / w.k;
  return w;
}

double eta(const SolitaryWave &w, double x, double t) {
  return w.H * sech2(w.k / w.h * (x - w.c * t + w.lambda));
}

double paddle_position(const SolitaryWave &w, double t) {
  if (!(t > 0.0)) return 0.0;
  const double a = w.k / w.h;
  const double offset = std::tanh(a * w.lambda);
  const double amp = w.H / w.k;
  // f(X) = X - amp (tanh chi(X) + offset) has f' = 1 + (H/h) sech^2 chi in [1, 1 + H/h], so
  // every Newton step shrinks the error by at least a factor H/h (< 0.78 for any wave that
  // exists) from any start; the midpoint of the stroke is as good a start as any. The stop
  // test sits well above rounding (f carries ~eps * amp of it) so it cannot stall.
  double X = amp;
  for (int it = 0; it < 200; ++it) {
    const double chi = a * (w.c * t - X - w.lambda);
    const double f = X - amp * (std::tanh(chi) + offset);
    const double df = 1.0 + (w.H / w.h) * sech2(chi);
    const double step = f / df;
    X -= step;
    if (std::fabs(step) <= 64.0 * kDblEps * amp) return X;
  }
  std::ostringstream msg;
  msg << "solitary paddle: Newton did not converge at t = " << t;
  throw std::runtime_error(msg.str());
}

double paddle_velocity(const SolitaryWave &w, double t) {
  if (t < 0.0) return 0.0;
  const double X = paddle_position(w, t);
  const double e = eta(w, X, t);
  return w.c * e / (w.h + e);
}

double stroke(const SolitaryWave &w) {
  return 2.0 * w.H / w.k;
}

double duration(const SolitaryWave &w) {
  // chi runs from -k lambda / h at t = 0 to +k lambda / h once c t = 2 lambda + X; the paddle
  // has then advanced by (almost) the full stroke, hence the S / c beyond 2 lambda / c.
  return (2.0 * w.lambda + stroke(w)) / w.c;
}

std::string validity_warning(const SolitaryWave &w) {
  const double ratio = w.H / w.h;
  if (!(ratio > kBreakingRatio)) return {};
  std::ostringstream msg;
  msg << "H/h = " << ratio << " exceeds the McCowan breaking limit " << kBreakingRatio
      << ": the solitary wave would break at this depth";
  return msg.str();
}

}  // namespace mpsflume
