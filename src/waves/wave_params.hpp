#pragma once
// Wave keys: which theory drives the piston, and the height given either locally (at the
// wavemaker depth) or offshore (deep water, shoaled to the wavemaker depth); for an irregular
// sea, its spectrum (irregular_wave.hpp); for a regular wave, its order (regular_wave.hpp).

#include <petscsys.h>

#include <string>

#include "waves/regular_wave.hpp"

namespace mpsflume {

struct WaveParams {
  std::string type = "none";              // none, cnoidal, solitary, irregular, regular
  double height = 0.0;                    // local height at the wavemaker (m); 0: use height_offshore
  double height_offshore = 0.0;           // deep-water height H0 (m), shoaled by linear theory
  double period = 1.5;                    // s (cnoidal, regular)
  double ramp_periods = 1.0;              // smooth start over this many periods (cnoidal, regular)
  PetscInt order = kDefaultRegularOrder;  // regular: 1 Airy, 2 second-order Stokes (why 2: regular_wave.hpp)
  bool allow_breaking = false;            // permit H/h above the breaking limit at the wavemaker
  double paddle_gain = 1.0;               // stroke calibration: the paddle moves this times the theory's path
  // Irregular sea (type irregular); ramp_periods is then in units of tp.
  std::string spectrum = "jonswap";  // jonswap, pm
  double hm0 = 0.0;                  // target 4 sqrt(m0) at the wavemaker (m); required
  double tp = 1.5;                   // peak period (s)
  double gamma = 3.3;                // JONSWAP peak enhancement
  PetscInt seed = 0;                 // phases
  PetscInt components = 1000;        // number of frequency components
};

// Limits of the irregular sea at the wavemaker depth h: Hm0 / h up to this unless
// allow_breaking (the largest of ~200 waves is 1.6 to 1.8 Hm0, so at 0.6 h single waves
// already reach the breaking limit 0.78 h), and kp h within this range (below it the sea is too long for linear theory:
// the Ursell number of Hm0 ~ 0.06 h is already ~26; above it the waves no longer feel the
// depth the flume is built for).
constexpr double kIrregularMaxHm0OverDepth = 0.6;
constexpr double kIrregularMinKpH = 0.3;
constexpr double kIrregularMaxKpH = 6.0;

// Collective. Range-checked; the height is resolved against `depth` by the caller.
PetscErrorCode read_wave_params(MPI_Comm comm, WaveParams &p);

// Collective. The checks of an irregular sea that need the depth h at the wavemaker; kp_h is
// the peak wavenumber times h (IrregularWave::kp_h).
PetscErrorCode check_irregular_wave(MPI_Comm comm, const WaveParams &p, double h, double kp_h);

}  // namespace mpsflume
