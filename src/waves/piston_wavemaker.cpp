#include "waves/piston_wavemaker.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpsflume {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Periods integrated to measure the drift: long enough that the part of one oscillation left
// over at the end (the phase slips by drift / L per period) is negligible against the sum.
constexpr int kDriftPeriods = 10;
// Refuses runs that would need more than this many stored nodes (400 MB) rather than
// exhausting memory on a nonsensical time.
constexpr double kMaxNodes = 5.0e7;
// Regular-wave bound scan: enough samples per period that the sampled extremes of the
// ramped motion are within (pi / 400)^2 / 2 = 3e-5 of the stroke, and a cap that refuses a
// nonsensical ramp instead of hanging.
constexpr int kRegularBoundSamplesPerPeriod = 400;
constexpr double kMaxRegularBoundSamples = 1.0e8;

void check_ramp_periods(double ramp_periods) {
  if (!(ramp_periods >= 0.0) || !std::isfinite(ramp_periods)) {
    std::ostringstream msg;
    msg << "wave_ramp_periods must be >= 0 and finite, got " << ramp_periods;
    throw std::invalid_argument(msg.str());
  }
}

template <class F>
double rk4(const F &f, double t0, double X0, double dt) {
  const double k1 = f(t0, X0);
  const double k2 = f(t0 + 0.5 * dt, X0 + 0.5 * dt * k1);
  const double k3 = f(t0 + 0.5 * dt, X0 + 0.5 * dt * k2);
  const double k4 = f(t0 + dt, X0 + dt * k3);
  return X0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

WaveTheory parse_wave_theory(const std::string &name) {
  if (name == "none") return WaveTheory::kNone;
  if (name == "cnoidal") return WaveTheory::kCnoidal;
  if (name == "solitary") return WaveTheory::kSolitary;
  if (name == "irregular") return WaveTheory::kIrregular;
  if (name == "regular") return WaveTheory::kRegular;
  throw std::invalid_argument(
      "wave theory must be \"none\", \"cnoidal\", \"solitary\", \"irregular\" or \"regular\", got \"" + name + "\"");
}

const char *to_string(WaveTheory theory) {
  switch (theory) {
    case WaveTheory::kNone:
      return "none";
    case WaveTheory::kCnoidal:
      return "cnoidal";
    case WaveTheory::kSolitary:
      return "solitary";
    case WaveTheory::kIrregular:
      return "irregular";
    case WaveTheory::kRegular:
      return "regular";
  }
  return "unknown";
}

PistonWavemaker::PistonWavemaker(WaveTheory theory, double H, double T, double h, double g, double ramp_periods,
                                 int substeps_per_period)
    : theory_(theory) {
  if (theory == WaveTheory::kNone) return;
  if (theory == WaveTheory::kSolitary) {
    solitary_ = make_solitary_wave(H, h, g);
    stroke_estimate_ = stroke(*solitary_);
    return;
  }
  // A random sea is not given by one height and period.
  if (theory == WaveTheory::kIrregular)
    throw std::invalid_argument("wave theory \"irregular\" needs the spectrum constructor");
  if (theory == WaveTheory::kRegular) {
    set_up_regular(make_regular_wave(H, T, h, g, kDefaultRegularOrder), ramp_periods);
    return;
  }

  cnoidal_ = make_cnoidal_wave(H, T, h, g);
  check_ramp_periods(ramp_periods);
  // Fewer substeps would not resolve the crest of a long cnoidal wave, whose width is ~T / K.
  if (substeps_per_period < 16) {
    std::ostringstream msg;
    msg << "wavemaker substeps per period must be at least 16, got " << substeps_per_period;
    throw std::invalid_argument(msg.str());
  }
  ramp_time_ = ramp_periods * T;
  dt_ = T / substeps_per_period;
  nodes_.assign(1, 0.0);

  // Both diagnostics use the unramped motion: the ramp only adds a one-off offset at the start.
  const CnoidalWave &w = *cnoidal_;
  const auto unramped = [&w](double t, double X) { return mpsflume::velocity(w, X, t); };
  double X = 0.0;
  const long n_steps = static_cast<long>(kDriftPeriods) * substeps_per_period;
  for (long n = 0; n < n_steps; ++n) X = rk4(unramped, static_cast<double>(n) * dt_, X, dt_);
  drift_per_period_ = X / kDriftPeriods;

  // The positive part has kinks where eta crosses zero, so the periodic trapezoid rule is only
  // second order here; at 2000 points per period that is ~1e-6 relative, far below what the
  // estimate is used for (sizing the flume, checking the integration).
  double forward = 0.0;
  for (int j = 0; j < substeps_per_period; ++j) {
    const double theta = static_cast<double>(j) / substeps_per_period;
    forward += std::fmax(eta(w, theta * w.L, 0.0), 0.0);
  }
  stroke_estimate_ = w.L / w.h * forward / substeps_per_period;
}

PistonWavemaker::PistonWavemaker(const IrregularWaveSpec &spec, double h, double g)
    : theory_(WaveTheory::kIrregular), irregular_(IrregularWave(spec, h, g)) {
  stroke_estimate_ = irregular_->significant_stroke();
}

PistonWavemaker::PistonWavemaker(const RegularWave &wave, double ramp_periods) : theory_(WaveTheory::kRegular) {
  set_up_regular(make_regular_wave(wave.H, wave.T, wave.h, wave.g, wave.order), ramp_periods);
}

void PistonWavemaker::set_up_regular(const RegularWave &wave, double ramp_periods) {
  check_ramp_periods(ramp_periods);
  regular_ = wave;
  ramp_time_ = ramp_periods * wave.T;
  const std::pair<double, double> e = paddle_extremes(wave);
  stroke_estimate_ = e.second - e.first;
  const double t0 = ramp_time_;
  const double t1 = t0 + kDriftPeriods * wave.T;
  drift_per_period_ = (paddle_position(wave, t1, ramp_time_) - paddle_position(wave, t0, ramp_time_)) / kDriftPeriods;
}

double PistonWavemaker::ramp(double t) const {
  if (t >= ramp_time_) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time_));
}

double PistonWavemaker::rhs(double t, double X) const {
  return ramp(t) * mpsflume::velocity(*cnoidal_, X, t);
}

double PistonWavemaker::rk4_step(double t0, double X0, double dt) const {
  return rk4([this](double t, double X) { return rhs(t, X); }, t0, X0, dt);
}

void PistonWavemaker::extend_to(std::size_t n) {
  while (nodes_.size() <= n) {
    const std::size_t j = nodes_.size() - 1;
    // t_j = j dt rather than an accumulated sum, so node times do not depend on the path.
    nodes_.push_back(rk4_step(static_cast<double>(j) * dt_, nodes_[j], dt_));
  }
}

void PistonWavemaker::set_paddle_gain(double gain) {
  if (!(gain > 0.0 && gain <= 10.0)) {
    std::ostringstream msg;
    msg << "wavemaker: paddle gain must be in (0, 10], got " << gain;
    throw std::invalid_argument(msg.str());
  }
  gain_ = gain;
}

double PistonWavemaker::position(double t) {
  return gain_ * theory_position(t);
}

double PistonWavemaker::theory_position(double t) {
  // A NaN time would otherwise read as "before the start" and silently park the paddle.
  if (std::isnan(t)) throw std::invalid_argument("wavemaker: time is NaN");
  switch (theory_) {
    case WaveTheory::kNone:
      return 0.0;
    case WaveTheory::kSolitary:
      return paddle_position(*solitary_, t);
    case WaveTheory::kIrregular:
      return irregular_->position(t);
    case WaveTheory::kRegular:
      return paddle_position(*regular_, t, ramp_time_);
    case WaveTheory::kCnoidal:
      break;
  }
  if (!(t > 0.0)) return 0.0;
  const double steps = std::floor(t / dt_);
  if (!(steps < kMaxNodes)) {
    std::ostringstream msg;
    msg << "wavemaker: t = " << t << " s is beyond the " << kMaxNodes << " substeps of " << dt_
        << " s the paddle history is allowed to store";
    throw std::invalid_argument(msg.str());
  }
  const auto n = static_cast<std::size_t>(steps);
  extend_to(n);
  const double tn = static_cast<double>(n) * dt_;
  const double tau = t - tn;
  if (!(tau > 0.0)) return nodes_[n];
  return rk4_step(tn, nodes_[n], tau);
}

double PistonWavemaker::velocity(double t) {
  if (std::isnan(t)) throw std::invalid_argument("wavemaker: time is NaN");
  switch (theory_) {
    case WaveTheory::kNone:
      return 0.0;
    case WaveTheory::kSolitary:
      return gain_ * paddle_velocity(*solitary_, t);
    case WaveTheory::kIrregular:
      return gain_ * irregular_->velocity(t);
    case WaveTheory::kRegular:
      return gain_ * paddle_velocity(*regular_, t, ramp_time_);
    case WaveTheory::kCnoidal:
      break;
  }
  if (t < 0.0) return 0.0;
  // The theory's law at the theory's position, scaled: the calibrated paddle keeps its phase.
  return gain_ * rhs(t, theory_position(t));
}

double PistonWavemaker::target_elevation(double t, double dx) {
  if (std::isnan(t)) throw std::invalid_argument("wavemaker: time is NaN");
  switch (theory_) {
    case WaveTheory::kNone:
      return 0.0;
    case WaveTheory::kSolitary:
      return gain_ * eta(*solitary_, position(t) + dx, t);
    case WaveTheory::kCnoidal:
      return t > 0.0 ? gain_ * ramp(t) * eta(*cnoidal_, position(t) + dx, t) : 0.0;
    // The linear sea past the evanescent near field, ramped as the paddle's stroke is.
    case WaveTheory::kIrregular:
      return t > 0.0 ? gain_ * irregular_->ramp(t) * irregular_->elevation(position(t) + dx, t) : 0.0;
    case WaveTheory::kRegular:
      return gain_ * ramped_eta(*regular_, position(t) + dx, t, ramp_time_);
  }
  return 0.0;
}

std::pair<double, double> PistonWavemaker::displacement_bounds(double t_end) {
  double lo = 0.0;
  double hi = 0.0;
  if (theory_ == WaveTheory::kNone || !(t_end > 0.0)) return {lo, hi};
  // Goring's paddle only ever moves forward (its velocity is c eta / (h + eta) with eta > 0).
  if (theory_ == WaveTheory::kSolitary) return {0.0, gain_ * paddle_position(*solitary_, t_end)};
  if (theory_ == WaveTheory::kIrregular) {
    const std::pair<double, double> b = irregular_->displacement_bounds(t_end);
    return {gain_ * b.first, gain_ * b.second};
  }
  if (theory_ == WaveTheory::kRegular) {
    const std::pair<double, double> b = regular_bounds(t_end);
    return {gain_ * b.first, gain_ * b.second};
  }
  theory_position(t_end);  // extends the stored nodes up to t_end and validates it
  const auto n_last = static_cast<std::size_t>(std::floor(t_end / dt_));
  for (std::size_t n = 0; n <= n_last; ++n) {
    lo = std::fmin(lo, nodes_[n]);
    hi = std::fmax(hi, nodes_[n]);
  }
  const double X_end = theory_position(t_end);
  return {gain_ * std::fmin(lo, X_end), gain_ * std::fmax(hi, X_end)};
}

std::pair<double, double> PistonWavemaker::regular_bounds(double t_end) const {
  const RegularWave &w = *regular_;
  // Once the ramp is over, one more period passes through every steady extreme; later periods
  // repeat it exactly.
  const double t_steady = ramp_time_ + w.T;
  const double t_scan = std::fmin(t_end, t_steady);
  const double dt = w.T / kRegularBoundSamplesPerPeriod;
  const double samples = std::floor(t_scan / dt);
  if (!(samples < kMaxRegularBoundSamples)) {
    std::ostringstream msg;
    msg << "wavemaker: the regular-wave bound scan up to t = " << t_scan << " s would need more than "
        << kMaxRegularBoundSamples << " samples";
    throw std::invalid_argument(msg.str());
  }
  double lo = 0.0;
  double hi = 0.0;
  const auto n_last = static_cast<long>(samples);
  for (long n = 1; n <= n_last; ++n) {
    const double X = paddle_position(w, static_cast<double>(n) * dt, ramp_time_);
    lo = std::fmin(lo, X);
    hi = std::fmax(hi, X);
  }
  const double X_end = paddle_position(w, t_scan, ramp_time_);
  lo = std::fmin(lo, X_end);
  hi = std::fmax(hi, X_end);
  if (t_end >= t_steady) {
    const std::pair<double, double> e = paddle_extremes(w);
    lo = std::fmin(lo, e.first);
    hi = std::fmax(hi, e.second);
  }
  return {lo, hi};
}

}  // namespace mpsflume
