#include "waves/irregular_wave.hpp"
#include "waves/wave_input_check.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "waves/cnoidal_wave.hpp"

namespace mpsflume {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Fine enough that the sampled maximum of the highest component (period Tp / 3, 67 samples)
// is within 0.1 % of its true crest.
constexpr int kBoundSamplesPerPeak = 200;
// Refuses a bound scan of more samples than this (a nonsensical end time) instead of hanging.
constexpr double kMaxBoundSamples = 1.0e8;

// Composite Simpson rule of spectrum_shape over [a, b] in units of fp (x = f / fp).
double simpson_shape(double a, double b, double gamma, int n) {
  const double h = (b - a) / n;
  double sum = spectrum_shape(a, 1.0, gamma) + spectrum_shape(b, 1.0, gamma);
  for (int j = 1; j < n; ++j) sum += (j % 2 ? 4.0 : 2.0) * spectrum_shape(a + j * h, 1.0, gamma);
  return sum * h / 3.0;
}

}  // namespace

WaveSpectrum parse_wave_spectrum(const std::string &name) {
  if (name == "jonswap") return WaveSpectrum::kJonswap;
  if (name == "pm") return WaveSpectrum::kPiersonMoskowitz;
  throw std::invalid_argument("wave spectrum must be \"jonswap\" or \"pm\", got \"" + name + "\"");
}

const char *to_string(WaveSpectrum spectrum) {
  switch (spectrum) {
    case WaveSpectrum::kJonswap:
      return "jonswap";
    case WaveSpectrum::kPiersonMoskowitz:
      return "pm";
  }
  return "unknown";
}

double spectrum_shape(double f, double fp, double gamma) {
  if (!(f > 0.0)) return 0.0;
  const double x = f / fp;
  const double x4 = x * x * x * x;
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double peak = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  return std::exp(-1.25 / x4) / (x4 * x) * std::pow(gamma, peak);
}

double linear_wavenumber(double omega, double h, double g) {
  require_positive(omega, "angular frequency omega");
  return 2.0 * kPi / linear_wavelength(2.0 * kPi / omega, h, g);
}

double piston_transfer(double kh) {
  require_positive(kh, "kh");
  // cosh 2kh - 1 = 2 sinh^2 kh keeps its digits in shallow water, where cosh 2kh - 1 would
  // cancel; in deep water both terms overflow together, and the limit is 2.
  if (kh > 300.0) return 2.0;
  const double s = std::sinh(kh);
  return 4.0 * s * s / (std::sinh(2.0 * kh) + 2.0 * kh);
}

IrregularWave::IrregularWave(const IrregularWaveSpec &spec, double h, double g) : spec_(spec), h_(h) {
  require_positive(spec.hm0, "significant wave height Hm0");
  require_positive(spec.tp, "peak period Tp");
  require_positive(h, "water depth h");
  require_positive(g, "gravity g");
  if (!(spec.gamma >= 1.0 && spec.gamma <= 10.0)) {
    std::ostringstream msg;
    msg << "JONSWAP gamma must be in [1, 10], got " << spec.gamma;
    throw std::invalid_argument(msg.str());
  }
  if (spec.components < 1 || spec.components > 10000) {
    std::ostringstream msg;
    msg << "number of wave components must be in [1, 10000], got " << spec.components;
    throw std::invalid_argument(msg.str());
  }
  if (!(spec.ramp_periods >= 0.0) || !std::isfinite(spec.ramp_periods)) {
    std::ostringstream msg;
    msg << "ramp periods must be >= 0 and finite, got " << spec.ramp_periods;
    throw std::invalid_argument(msg.str());
  }
  const double fp = 1.0 / spec.tp;
  const int n = spec.components;
  kp_h_ = linear_wavenumber(2.0 * kPi * fp, h, g) * h;
  df_ = (kBandHigh - kBandLow) * fp / n;
  ramp_time_ = spec.ramp_periods * spec.tp;

  // Below 0.25 fp the shape is below exp(-320); above 50 fp it is f^-5 to 1e-300, whose
  // integral 50^-4 / 4 closes the tail. 20000 intervals per piece resolve the narrowest peak
  // (sigma = 0.07 fp) to ~1e-12.
  const double gam = gamma_used();
  const double below = simpson_shape(0.25, kBandLow, gam, 20000);
  const double band = simpson_shape(kBandLow, kBandHigh, gam, 20000);
  const double above = simpson_shape(kBandHigh, 50.0, gam, 20000) + std::pow(50.0, -4.0) / 4.0;
  dropped_fraction_ = (below + above) / (below + band + above);

  components_.resize(static_cast<std::size_t>(n));
  double shape_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    WaveComponent &c = components_[static_cast<std::size_t>(i)];
    c.f = kBandLow * fp + (i + 0.5) * df_;
    c.omega = 2.0 * kPi * c.f;
    c.k = linear_wavenumber(c.omega, h, g);
    c.transfer = piston_transfer(c.k * h);
    shape_sum += spectrum_shape(c.f, fp, gam);
  }
  scale_ = spec.hm0 * spec.hm0 / 16.0 / (shape_sum * df_);

  // One draw per component in index order: the 53 high bits of each 64-bit integer give a
  // uniform double in [0, 1) exactly, the same on every platform.
  std::mt19937_64 rng(spec.seed);
  double stroke_variance = 0.0;
  for (WaveComponent &c : components_) {
    c.amplitude = std::sqrt(2.0 * spectral_density(c.f) * df_);
    c.stroke = c.amplitude / c.transfer;
    c.phase = 2.0 * kPi * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
    stroke_variance += 0.5 * c.stroke * c.stroke;
  }
  significant_stroke_ = 4.0 * std::sqrt(stroke_variance);
  if (ramp_time_ == 0.0) start_offset_ = unramped(0.0);
}

double IrregularWave::ramp(double t) const {
  if (t >= ramp_time_) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time_));
}

double IrregularWave::unramped(double t) const {
  double s = 0.0;
  for (const WaveComponent &c : components_) s += c.stroke * std::sin(c.omega * t + c.phase);
  return s;
}

double IrregularWave::unramped_rate(double t) const {
  double s = 0.0;
  for (const WaveComponent &c : components_) s += c.stroke * c.omega * std::cos(c.omega * t + c.phase);
  return s;
}

double IrregularWave::position(double t) const {
  if (!(t > 0.0)) return 0.0;
  if (ramp_time_ == 0.0) return unramped(t) - start_offset_;
  return ramp(t) * unramped(t);
}

double IrregularWave::velocity(double t) const {
  if (t < 0.0) return 0.0;
  if (t >= ramp_time_) return unramped_rate(t);
  const double dr = 0.5 * kPi / ramp_time_ * std::sin(kPi * t / ramp_time_);
  return dr * unramped(t) + ramp(t) * unramped_rate(t);
}

double IrregularWave::elevation(double x, double t) const {
  double eta = 0.0;
  for (const WaveComponent &c : components_) eta += c.amplitude * std::cos(c.omega * t + c.phase - c.k * x);
  return eta;
}

std::pair<double, double> IrregularWave::displacement_bounds(double t_end) const {
  double lo = 0.0;
  double hi = 0.0;
  if (!(t_end > 0.0)) return {lo, hi};
  const double dt = spec_.tp / kBoundSamplesPerPeak;
  const double steps = std::floor(t_end / dt);
  if (!(steps < kMaxBoundSamples)) {
    std::ostringstream msg;
    msg << "irregular wavemaker: t_end = " << t_end << " s needs more than " << kMaxBoundSamples << " samples of " << dt
        << " s to bound the paddle";
    throw std::invalid_argument(msg.str());
  }
  const auto n_last = static_cast<long>(steps);
  for (long j = 0; j <= n_last; ++j) {
    const double X = position(static_cast<double>(j) * dt);
    lo = std::fmin(lo, X);
    hi = std::fmax(hi, X);
  }
  const double X_end = position(t_end);
  return {std::fmin(lo, X_end), std::fmax(hi, X_end)};
}

}  // namespace mpsflume
