#pragma once
// Regular (periodic, sinusoidal-based) wave of a piston wavemaker: Airy theory (order 1) or
// second-order Stokes theory with the second-order paddle motion of Madsen (1971) (order 2).
//
// Dispersion (both orders; the second-order Stokes celerity equals the linear one, the
// amplitude correction to it is third order): omega^2 = g k tanh(kh), solved by Newton
// (linear_wavenumber, irregular_wave.hpp). L = 2 pi / k, C = omega / k.
//
// Surface, theta = k x - omega t, x from the paddle's rest position:
//     eta = (H/2) cos theta + a2 cos 2 theta,
//     a2  = (pi H^2 / (8 L)) cosh(kh) (2 + cosh 2kh) / sinh^3(kh)     (order 2; 0 for order 1)
// (Dean & Dalrymple, "Water wave mechanics for engineers and scientists", ch. 11; the same as
// (k H^2 / 16)(3 coth^3 kh - coth kh)).
//
// Paddle, steady state (after the ramp):
//     X(t) = (S/2) sin(omega t) + X2 sin(2 omega t),
//     H/S  = 4 sinh^2(kh) / (sinh 2kh + 2kh)                  (Biesel & Suquet 1951, piston),
//     X2   = (H^2 / (32 h)) (3 cosh kh / sinh^3 kh - 2 / (H/S))  (order 2; 0 for order 1),
// the second-order piston correction of Madsen (1971, "On the generation of long waves",
// J. Geophys. Res. 76(36), 8672-8683), in the form used for regular waves by DualSPHysics
// (Altomare et al. 2017, Coastal Eng. 127) and compared with the full second-order theory in
// Schaffer (1996, Ocean Eng. 23(1), 47-88). The phases go together: the paddle moves forward
// fastest (X' = (S/2) omega at t = 0) under the crest eta(0, 0) = H/2 + a2.
// Where X2 comes from (checked in tests/unit/test_regular_wave.cpp): the piston's volume flux
// h X' + eta X' must equal the wave's. The first term of X2 is the depth-integrated flux of the
// second-order Stokes velocity, (3/16) H^2 omega cosh kh / sinh^3 kh cos 2 omega t, divided by
// 2 omega h; the second removes the second harmonic of eta1 X1', (H S omega / 8) cos 2 omega t,
// which a sinusoidal piston adds at the moving surface. Without X2 the piston leaves the bound
// harmonic without its flux and radiates a free second harmonic at 2 omega, travelling at its
// own (slower) speed, so the wave shape changes along the flume with the beat length
// 2 pi / (k(2 omega) - 2k). Madsen's correction balances the progressive modes only; the
// second-order forcing by the first-order evanescent near field of the piston, which
// Schaffer (1996) includes, is left out. That part grows with kh (the uniform piston fits the
// cosh profile of the wave worse), so in intermediate depth a small free harmonic remains.
//
// Ramp: X(t) = r(t) (S/2) sin(omega t) + r(t)^2 X2 sin(2 omega t), with the cnoidal ramp
// r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r = n_ramp T, 1 afterwards. The ramp multiplies
// the displacement, not the velocity (as the cnoidal paddle does, whose motion is integrated
// from its velocity law): after the ramp X is then exactly the steady signal, of zero mean, for
// any n_ramp; a ramped velocity would leave the paddle oscillating about an offset
// -integral of r' X over the ramp, which for the first harmonic vanishes only when 2 n_ramp
// is a whole number (1.2 % of S at n_ramp = 2.3). X(0) = 0 and
// X'(0) = 0 since r(0) = r'(0) = 0. The second-order term is ramped with r^2 because it is
// quadratic in the first-order amplitude r H. With n_ramp = 0, X(0) = 0 still, but the paddle
// starts at the velocity (S/2) omega + 2 omega X2.
//
// Mean flux: the paddle has zero mean displacement, so it puts no net volume into the flume;
// the mass flux of the Stokes wave (its drift) is returned by a mean current below it, as in a
// closed laboratory flume.

#include <string>
#include <utility>

namespace mpsflume {

// -wave_order default: 2. A sinusoidal piston sends a spurious free second harmonic of the same
// order as the bound one, so a first-order paddle makes a wave whose shape and crest height
// beat along the flume; the correction costs nothing, and as X2 is O(H^2) it vanishes for the
// small waves where order 1 would do.
constexpr int kDefaultRegularOrder = 2;

// Miche (1944) limiting steepness H/L = 0.142 tanh(kh) (CEM II-1); steeper waves break.
constexpr double kMicheSteepness = 0.142;
// Madsen's (1971) validity limit of the second-order paddle motion, Ursell H L^2 / h^3 below
// 8 pi^2 / 3 = 26.3. In shallow water a2 / (H/2) = 3 Ursell / (32 pi^2), so this is also where
// the bound harmonic reaches a quarter of the first: the number near 26 that SPM / CEM give for
// the change from Stokes to cnoidal theory.
constexpr double kMadsenMaxUrsell = 8.0 * 3.14159265358979323846 * 3.14159265358979323846 / 3.0;
// a2 / (H/2) above 1/4 puts a secondary crest into the trough (d^2 eta / d theta^2 changes sign
// at theta = pi): the Stokes expansion no longer describes a real wave.
constexpr double kMaxSecondHarmonicRatio = 0.25;

struct RegularWave {
  int order = kDefaultRegularOrder;  // 1: Airy, 2: second-order Stokes with Madsen's paddle
  double H = 0.0;                    // wave height (m)
  double T = 0.0;                    // period (s)
  double h = 0.0;                    // still-water depth at the paddle (m)
  double g = 0.0;                    // gravity (m/s^2)
  double omega = 0.0;                // 2 pi / T (rad/s)
  double k = 0.0;                    // wavenumber (rad/m)
  double kh = 0.0;
  double L = 0.0;                   // wavelength 2 pi / k (m)
  double C = 0.0;                   // celerity omega / k (m/s)
  double transfer = 0.0;            // piston transfer function H/S (Biesel)
  double stroke = 0.0;              // first-order stroke S = H / transfer (m)
  double a2 = 0.0;                  // second-harmonic amplitude of eta (m); 0 for order 1
  double paddle_second = 0.0;       // X2, amplitude of the sin(2 omega t) paddle term (m); 0 for order 1
  double ursell = 0.0;              // H L^2 / h^3
  double steepness = 0.0;           // H / L
  double breaking_steepness = 0.0;  // Miche limit 0.142 tanh(kh)
};

// Throws std::invalid_argument naming the quantity (and its -wave_* key) when H or T is not
// positive and finite, h or g is not, the order is not 1 or 2, or the wave is steeper than the
// Miche breaking limit.
RegularWave make_regular_wave(double H, double T, double h, double g, int order = kDefaultRegularOrder);

// Bound second-harmonic ratio a2 / (H/2) of second-order Stokes theory for this wave, whatever
// its order (the measure of how nonlinear it is).
double second_harmonic_ratio(const RegularWave &w);

// Unramped surface elevation above still water (m).
double eta(const RegularWave &w, double x, double t);
// The elevation the ramped paddle aims at: r(t) times the first harmonic plus r(t)^2 times the
// second, 0 for t <= 0.
double ramped_eta(const RegularWave &w, double x, double t, double ramp_time);

// Paddle displacement from rest (m), 0 for t <= 0, and its exact derivative (m/s), 0 for t < 0.
double paddle_position(const RegularWave &w, double t, double ramp_time);
double paddle_velocity(const RegularWave &w, double t, double ramp_time);

// Smallest and largest X of the steady motion (m), exact (the roots of X' = 0 in cos omega t).
// X is odd in t, so the two are opposite; for order 1 they are -S/2 and S/2.
std::pair<double, double> paddle_extremes(const RegularWave &w);

// Empty, or a sentence for the caller to print: Ursell number above Madsen's limit (Stokes
// theory poor, cnoidal recommended) and, for order 2, a2 / (H/2) above 1/4.
std::string validity_warning(const RegularWave &w);

}  // namespace mpsflume
