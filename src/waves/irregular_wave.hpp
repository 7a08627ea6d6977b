#pragma once
// First-order irregular (random) sea for a piston wavemaker.
//
// Target spectrum: JONSWAP, S(f) = A f^-5 exp(-5/4 (fp/f)^4) gamma^exp(-(f - fp)^2 / (2 sigma^2 fp^2)),
// sigma = 0.07 for f <= fp and 0.09 above; Pierson-Moskowitz is gamma = 1. The constant A is not
// taken from a formula: it is fixed so that the N discrete components carry exactly
// m0 = sum a_i^2 / 2 = Hm0^2 / 16.
//
// Components: N equal bins over [kBandLow fp, kBandHigh fp], f_i at the bin centres, amplitude
// a_i = sqrt(2 S(f_i) df) (deterministic; random-phase method), phase phi_i in [0, 2 pi) from
// std::mt19937_64 seeded by the user's seed. The generator's integer sequence is fixed by the
// C++ standard and the integer is turned into a phase here (std::uniform_real_distribution is
// not specified bit for bit), so every rank, compiler and restart builds the same sea.
// Deterministic amplitudes make the variance of one record equal to the target, so one short
// run has Hm0 on target; random (Rayleigh) amplitudes would scatter Hm0 from run to run, as a
// real sea does, at the cost of needing an ensemble of runs.
//
// Paddle motion: the linear piston transfer function (Biesel) H/S = 2 (cosh 2kh - 1) /
// (sinh 2kh + 2kh) per component, k from omega^2 = g k tanh(kh) at the paddle depth, so
//     S(t) = sum_i (a_i / TF_i) sin(omega_i t + phi_i),
//     X(t) = r(t) S(t),  r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r = ramp_periods Tp, 1 after,
// which has X(0) = 0 and dX/dt(0) = 0. With no ramp, X(t) = S(t) - S(0): X(0) = 0 but the
// paddle starts with the velocity S'(0).
// Far from the paddle (past the evanescent modes) the surface is
//     eta(x, t) = sum_i a_i cos(omega_i t + phi_i - k_i x),
// x from the paddle's rest position; elevation() returns it without the ramp.
//
// Limits: first order only. The second-order bound long wave under wave groups and the spurious
// free long and short waves a first-order paddle radiates are not corrected; evanescent modes
// are accounted for only through the transfer function.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mpsflume {

enum class WaveSpectrum { kJonswap, kPiersonMoskowitz };

// "jonswap" or "pm"; throws std::invalid_argument for anything else.
WaveSpectrum parse_wave_spectrum(const std::string &name);
const char *to_string(WaveSpectrum spectrum);

// Band of the components in units of fp. The low end drops a share ~1e-9 of m0; the high end
// drops the tail above 3 fp, 1.5 % of m0 for PM, 1.0 % for JONSWAP gamma = 3.3 and 0.7 % for
// gamma = 7
// (dropped_fraction() computes it for the actual spectrum).
constexpr double kBandLow = 0.5;
constexpr double kBandHigh = 3.0;

struct IrregularWaveSpec {
  WaveSpectrum spectrum = WaveSpectrum::kJonswap;
  double hm0 = 0.0;           // target spectral significant height 4 sqrt(m0) (m)
  double tp = 0.0;            // peak period (s)
  double gamma = 3.3;         // JONSWAP peak enhancement (ignored for PM)
  std::uint64_t seed = 0;     // phases
  int components = 1000;      // N
  double ramp_periods = 1.0;  // smooth start, in units of Tp
};

struct WaveComponent {
  double f = 0.0;          // frequency (Hz)
  double omega = 0.0;      // 2 pi f (rad/s)
  double k = 0.0;          // wavenumber at the paddle depth (rad/m)
  double amplitude = 0.0;  // surface amplitude a_i (m)
  double transfer = 0.0;   // piston transfer function H/S at k h
  double stroke = 0.0;     // paddle amplitude a_i / transfer (m)
  double phase = 0.0;      // phi_i (rad)
};

// Unnormalised JONSWAP shape f^-5 exp(-5/4 (fp/f)^4) gamma^exp(...) (gamma = 1: PM), in
// units with fp^-5 factored out so the peak value is O(1). 0 for f <= 0.
double spectrum_shape(double f, double fp, double gamma);

// Wavenumber k with omega^2 = g k tanh(k h) (Newton, linear_wavelength in cnoidal_wave.hpp).
double linear_wavenumber(double omega, double h, double g);

// Linear piston transfer function H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).
double piston_transfer(double kh);

class IrregularWave {
 public:
  // Throws std::invalid_argument naming the quantity for inputs out of range.
  IrregularWave(const IrregularWaveSpec &spec, double h, double g);

  const IrregularWaveSpec &spec() const { return spec_; }
  double depth() const { return h_; }
  double fp() const { return 1.0 / spec_.tp; }
  double df() const { return df_; }
  // k at the peak frequency times the depth.
  double kp_h() const { return kp_h_; }
  const std::vector<WaveComponent> &components() const { return components_; }

  // Target density S(f) (m^2/Hz): the shape times the constant that puts Hm0 on the discrete
  // components; 0 outside the band is not applied (the curve continues past it).
  double spectral_density(double f) const { return scale_ * spectrum_shape(f, fp(), gamma_used()); }
  // The constant of spectral_density (m^2/Hz); gamma() is the gamma the shape used (1 for PM).
  double density_scale() const { return scale_; }
  double gamma() const { return gamma_used(); }
  // Share of the continuous spectrum's m0 that lies outside the component band.
  double dropped_fraction() const { return dropped_fraction_; }
  // 4 sqrt(variance of S(t)) (m): the paddle's "significant stroke". Over a long record the
  // largest excursion is about twice this; displacement_bounds gives the actual one.
  double significant_stroke() const { return significant_stroke_; }

  double ramp(double t) const;
  // Paddle displacement from rest (m) and velocity (m/s); 0 before the start.
  double position(double t) const;
  double velocity(double t) const;
  // Linear target surface elevation (m) at x from the paddle's rest position, unramped.
  double elevation(double x, double t) const;
  // Smallest and largest X over [0, t_end], sampled every Tp / 200 and at t_end.
  std::pair<double, double> displacement_bounds(double t_end) const;

 private:
  double gamma_used() const { return spec_.spectrum == WaveSpectrum::kJonswap ? spec_.gamma : 1.0; }
  double unramped(double t) const;
  double unramped_rate(double t) const;

  IrregularWaveSpec spec_;
  double h_ = 0.0;
  double df_ = 0.0;
  double kp_h_ = 0.0;
  double scale_ = 0.0;
  double dropped_fraction_ = 0.0;
  double significant_stroke_ = 0.0;
  double ramp_time_ = 0.0;
  double start_offset_ = 0.0;  // S(0), subtracted when there is no ramp
  std::vector<WaveComponent> components_;
};

}  // namespace mpsflume
