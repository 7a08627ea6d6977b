#pragma once
// First-order cnoidal wave (USACE/ACES-style engineering formulation) and the linear-theory
// shoaling used to turn the offshore wave height of an experiment into the local height at
// the paddle.
//
// The elliptic parameter is fixed by the leading-order period relation
//     16 m K(m)^2 / 3 = g H T^2 / h^2,
// and the O(H/h) celerity correction enters only through C and L = C T. (The fully consistent
// KdV relation would carry the celerity factor into the period relation too; the two differ by
// O(H/h) in the Ursell number.)
//
// All quantities are SI; x is measured from the paddle's rest position in the direction of
// propagation, t from the start of the motion.

#include <string>

namespace mpsflume {

struct CnoidalWave {
  double H = 0.0;  // local wave height (m)
  double T = 0.0;  // period (s)
  double h = 0.0;  // still-water depth (m)
  double g = 0.0;  // gravity (m/s^2)
  double m = 0.0;  // elliptic parameter (modulus squared), 0 < m < 1
  // 1 - m, kept on its own because long waves have m = 1 - 1e-10 or closer, where m itself
  // has lost most of the digits that K depends on.
  double m1 = 0.0;
  double K = 0.0;           // complete elliptic integral of the first kind K(m)
  double E = 0.0;           // complete elliptic integral of the second kind E(m)
  double C = 0.0;           // celerity (m/s)
  double L = 0.0;           // wavelength C T (m)
  double eta_trough = 0.0;  // trough elevation relative to still water (m), negative
  double eta_crest = 0.0;   // crest elevation relative to still water (m)
  double ursell = 0.0;      // H L^2 / h^3
};

// Throws std::invalid_argument naming the offending quantity when an input is not positive and
// finite, or when no first-order cnoidal wave exists for it (m out of double range, trough
// below the bed, non-positive celerity in deep water).
CnoidalWave make_cnoidal_wave(double H, double T, double h, double g);

// Free-surface elevation above still water (m).
double eta(const CnoidalWave &w, double x, double t);
// Depth-uniform horizontal velocity C eta / (h + eta) (m/s): the value that makes the volume
// flux (h + eta) u equal to the flux C eta of a permanent-form wave, i.e. what a piston must do.
double velocity(const CnoidalWave &w, double x, double t);

// Empty when the wave is inside the usual range of cnoidal theory; otherwise a sentence for the
// caller to print (Ursell number below 26, or H/h above the 0.78 breaking limit).
std::string validity_warning(const CnoidalWave &w);

// Linear-dispersion wavelength 2 pi / k with omega^2 = g k tanh(k h) (m).
double linear_wavelength(double T, double h, double g);

// Linear-theory shoaling coefficient Ks = sqrt(cg0 / cg) from deep water to depth h.
// Linear shoaling is used because it is simple, standard and documented (CEM / SPM tables);
// it underestimates the height growth in very shallow water, where the wave is already
// nonlinear, so heights at h/L0 below about 0.05 are on the low side.
double shoaling_coefficient(double T, double h, double g);

// Local wave height Ks H0 at depth h for an offshore (deep-water) height H0 (m).
double shoal_offshore_height(double H0, double T, double h, double g);

}  // namespace mpsflume
