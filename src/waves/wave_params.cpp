#include "waves/wave_params.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "core/check_range.hpp"
#include "core/option_table.hpp"

namespace mpsflume {

namespace {
// PETSc 3.18's PetscOptionsEList overruns a heap buffer while it writes its own "Unknown
// option" message for -wave_type's list (AddressSanitizer, a fuzzed case file with
// wave_type: 2), so a value outside the list is refused here first, with the same message.
PetscErrorCode refuse_unlisted(MPI_Comm comm, const char *key, const char *const *list, int n) {
  PetscFunctionBeginUser;
  char value[256] = "";
  PetscBool set = PETSC_FALSE;
  PetscCall(PetscOptionsGetString(nullptr, nullptr, key, value, sizeof(value), &set));
  if (!set) PetscFunctionReturn(0);
  std::string names;
  for (int i = 0; i < n; ++i) {
    if (std::strcmp(value, list[i]) == 0) PetscFunctionReturn(0);
    names += (i ? " " : "") + std::string(list[i]);
  }
  SETERRQ(comm, PETSC_ERR_USER_INPUT, "Unknown option %s for %s. Available options: %s", value, key, names.c_str());
}

// The waves' real and integer keys, read among the choices and the flag (read_wave_params).
const OptionRow<WaveParams> kWaveKeys[] = {
    {{"-wave_height", "Local wave height at the wavemaker depth (0: from -wave_height_offshore)", "m", inclusive(0),
      kNoBound},
     &WaveParams::height},
    {{"-wave_height_offshore", "Offshore (deep-water) wave height H0, shoaled to the wavemaker depth by linear theory",
      "m", inclusive(0), kNoBound},
     &WaveParams::height_offshore},
    {{"-wave_period", "Wave period (cnoidal, regular)", "s", exclusive(0), kNoBound}, &WaveParams::period},
    {{"-wave_order",
      "Order of -wave_type regular: 1 (Airy wave, sinusoidal piston) or 2 (second-order Stokes wave, piston with "
      "Madsen's second-order correction)",
      "-", inclusive(1), inclusive(2)},
     &WaveParams::order},
    {{"-wave_ramp_periods", "Smooth start of the paddle over this many periods (irregular: peak periods)", "-",
      inclusive(0), inclusive(10)},
     &WaveParams::ramp_periods},
    // > 0 with -wave_type irregular and <= 0.6 flume_depth need the type and the depth: checked apart.
    {{"-wave_hm0",
      "Target spectral significant wave height 4 sqrt(m0) at the wavemaker (irregular: > 0 and <= 0.6 flume_depth)",
      "m", inclusive(0), kNoBound},
     &WaveParams::hm0},
    // kp flume_depth from 0.3 to 6 needs the depth: checked apart (check_irregular_wave).
    {{"-wave_tp", "Peak period (irregular), with kp flume_depth from 0.3 to 6", "s", exclusive(0), kNoBound},
     &WaveParams::tp},
    {{"-wave_gamma", "JONSWAP peak enhancement factor (irregular, jonswap)", "-", inclusive(1), inclusive(10)},
     &WaveParams::gamma},
    {{"-wave_seed",
      "Seed of the component phases (irregular); the same seed gives the same sea on any rank count and after a "
      "restart",
      "-", inclusive(0), kNoBound},
     &WaveParams::seed},
    {{"-wave_components", "Number of frequency components from 0.5 to 3 times the peak frequency (irregular)", "-",
      inclusive(1), inclusive(10000)},
     &WaveParams::components},
    {{"-wave_paddle_gain",
      "Stroke calibration: the paddle moves this times the theory's path, and an absorbing paddle aims at this times "
      "the theory's elevation",
      "-", inclusive(0.5), inclusive(2)},
     &WaveParams::paddle_gain},
};
}  // namespace

PetscErrorCode read_wave_params(MPI_Comm comm, WaveParams &p) {
  PetscFunctionBeginUser;
  // "regular" is appended, so the index of every older name is unchanged.
  const char *types[] = {"none", "cnoidal", "solitary", "irregular", "regular"};
  constexpr int n_types = 5;
  PetscInt which = 0;
  for (int i = 0; i < n_types; ++i)
    if (p.type == types[i]) which = i;
  const char *spectra[] = {"jonswap", "pm"};
  PetscInt spectrum = p.spectrum == "pm" ? 1 : 0;
  PetscBool allow = p.allow_breaking ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(refuse_unlisted(comm, "-wave_type", types, n_types));
  PetscCall(refuse_unlisted(comm, "-wave_spectrum", spectra, 2));
  PetscOptionsBegin(comm, nullptr, "Waves (flume case)", nullptr);
  PetscCall(PetscOptionsEList(
      "-wave_type",
      "Piston wavemaker theory: none, cnoidal, solitary, irregular (a random sea from -wave_spectrum) or regular (Airy or second-order Stokes, -wave_order)",
      nullptr, types, n_types, types[which], &which, nullptr));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::height, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::height_offshore, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::period, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::order, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::ramp_periods, p));
  PetscCall(PetscOptionsBool("-wave_allow_breaking",
                             "Allow a wave height above the breaking limit 0.78 h at the wavemaker", nullptr, allow,
                             &allow, nullptr));
  PetscCall(PetscOptionsEList("-wave_spectrum", "Spectrum of -wave_type irregular: jonswap or pm (Pierson-Moskowitz)",
                              nullptr, spectra, 2, spectra[spectrum], &spectrum, nullptr));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::hm0, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::tp, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::gamma, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::seed, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::components, p));
  PetscCall(read_option(PetscOptionsObject, kWaveKeys, &WaveParams::paddle_gain, p));
  PetscOptionsEnd();
  p.type = types[which];
  p.spectrum = spectra[spectrum];
  p.allow_breaking = allow == PETSC_TRUE;
  PetscCall(check_options(comm, kWaveKeys, p));
  PetscCheck(p.type != "irregular" || p.hm0 > 0, comm, PETSC_ERR_ARG_WRONG,
             "Option -wave_type irregular needs -wave_hm0 > 0");
  PetscCheck(p.type == "none" || p.type == "irregular" || p.height > 0 || p.height_offshore > 0, comm,
             PETSC_ERR_ARG_WRONG, "Option -wave_type %s needs -wave_height or -wave_height_offshore > 0",
             p.type.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode check_irregular_wave(MPI_Comm comm, const WaveParams &p, double h, double kp_h) {
  PetscFunctionBeginUser;
  MPSFLUME_CHECK_RANGE(comm, p.allow_breaking || p.hm0 <= kIrregularMaxHm0OverDepth * h, "-wave_hm0", p.hm0,
                       "wave_hm0 <= %g flume_depth = %g m (or -wave_allow_breaking)", kIrregularMaxHm0OverDepth,
                       kIrregularMaxHm0OverDepth * h);
  MPSFLUME_CHECK_RANGE(comm, kp_h >= kIrregularMinKpH && kp_h <= kIrregularMaxKpH, "-wave_tp", p.tp,
                       "%g <= kp h <= %g at flume_depth %g m (here kp h = %.3g)", kIrregularMinKpH, kIrregularMaxKpH, h,
                       kp_h);
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
