#include "cases/standing_wave.hpp"

#include <cmath>
#include <cstdio>

#include "core/check_range.hpp"
#include "core/option_table.hpp"

namespace mpsflume {

StandingWaveTheory standing_wave_theory(double length, double depth, PetscInt mode, double gravity) {
  StandingWaveTheory t;
  t.k = mode * M_PI / length;
  t.omega = std::sqrt(gravity * t.k * std::tanh(t.k * depth));
  t.period = 2 * M_PI / t.omega;
  t.wavelength = 2 * length / mode;
  return t;
}

namespace {
const OptionRow<StandingWaveParams> kStandingWaveKeys[] = {
    // The bounds from the wave's length and the tank's freeboard need the theory: checked apart.
    {{"-standing_wave_amplitude",
      "Amplitude a of the standing wave at the walls, with 2 a / wavelength <= 0.142 tanh(k h) and a < tank_height - "
      "water_depth",
      "m", exclusive(0), kNoBound},
     &StandingWaveParams::amplitude},
    {{"-standing_wave_mode", "Mode of the standing wave: half wavelengths along the tank", "-", inclusive(1),
      inclusive(20)},
     &StandingWaveParams::mode},
};
}  // namespace

PetscErrorCode read_standing_wave_params(MPI_Comm comm, bool active, const TankParams &tank, double gravity,
                                         StandingWaveParams &p) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Standing wave (standing_wave case)", nullptr);
  PetscCall(read_options(PetscOptionsObject, kStandingWaveKeys, p));
  PetscOptionsEnd();
  PetscCall(check_option(comm, kStandingWaveKeys, &StandingWaveParams::mode, p));
  if (!active) PetscFunctionReturn(0);
  PetscCall(check_option(comm, kStandingWaveKeys, &StandingWaveParams::amplitude, p));
  PetscCheck(gravity > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Option -gravity = %g: the standing_wave case needs gravity > 0 (its restoring force)", gravity);
  const StandingWaveTheory t = standing_wave_theory(tank.tank_width, tank.water_depth, p.mode, gravity);
  const double limit = 0.142 * std::tanh(t.k * tank.water_depth) * t.wavelength / 2;
  MPSFLUME_CHECK_RANGE(comm, p.amplitude <= limit, "-standing_wave_amplitude", p.amplitude,
                       "standing_wave_amplitude <= 0.071 tanh(k h) wavelength = %g m (mode %d, wavelength %g m, "
                       "water_depth %g m: steeper than a wave of that length can be)",
                       limit, static_cast<int>(p.mode), t.wavelength, tank.water_depth);
  MPSFLUME_CHECK_RANGE(comm, p.amplitude < tank.tank_height - tank.water_depth, "-standing_wave_amplitude", p.amplitude,
                       "standing_wave_amplitude < tank_height - water_depth = %g m (the crest would top the walls)",
                       tank.tank_height - tank.water_depth);
  PetscFunctionReturn(0);
}

void start_standing_wave(Particles &p, const StandingWaveParams &wave, double length, double depth, double gravity) {
  const StandingWaveTheory t = standing_wave_theory(length, depth, wave.mode, gravity);
  const double scale = wave.amplitude * t.omega / std::sinh(t.k * depth);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double kx = t.k * p.x[i], ky = t.k * p.y[i];
    p.u[i] = -scale * std::sin(kx) * std::cosh(ky);
    p.v[i] = scale * std::cos(kx) * std::sinh(ky);
  }
}

std::string describe(const StandingWaveParams &wave, const StandingWaveTheory &t, double depth) {
  char line[320];
  const double ka = t.k * wave.amplitude;
  std::snprintf(line, sizeof line,
                "standing wave: mode %d, a = %.4g m, wavelength %.4g m, k h = %.3f, linear period %.5f s, k a = %.3f%s",
                static_cast<int>(wave.mode), wave.amplitude, t.wavelength, t.k * depth, t.period, ka,
                ka > 0.15 ? " (large: the amplitude moves the period by O((k a)^2) beyond linear theory)" : "");
  return line;
}

}  // namespace mpsflume
