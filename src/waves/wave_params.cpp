#include "waves/wave_params.hpp"

#include <cmath>

#include "core/check_range.hpp"

namespace mpsflume {

PetscErrorCode read_wave_params(MPI_Comm comm, WaveParams &p) {
  PetscFunctionBeginUser;
  const char *types[] = {"none", "cnoidal", "solitary"};
  PetscInt which = p.type == "cnoidal" ? 1 : (p.type == "solitary" ? 2 : 0);
  PetscBool allow = p.allow_breaking ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Waves (flume case)", nullptr);
  PetscCall(PetscOptionsEList("-wave_type", "Piston wavemaker theory: none, cnoidal or solitary", nullptr, types, 3, types[which], &which, nullptr));
  PetscCall(PetscOptionsReal("-wave_height", "Local wave height at the wavemaker depth [m], >= 0 (0: from -wave_height_offshore)", nullptr, p.height, &p.height, nullptr));
  PetscCall(PetscOptionsReal("-wave_height_offshore", "Offshore (deep-water) wave height H0, shoaled to the wavemaker depth by linear theory [m], >= 0", nullptr, p.height_offshore, &p.height_offshore, nullptr));
  PetscCall(PetscOptionsReal("-wave_period", "Wave period (cnoidal) [s], > 0", nullptr, p.period, &p.period, nullptr));
  PetscCall(PetscOptionsReal("-wave_ramp_periods", "Smooth start of the paddle over this many periods [-], 0 to 10", nullptr, p.ramp_periods, &p.ramp_periods, nullptr));
  PetscCall(PetscOptionsBool("-wave_allow_breaking", "Allow a wave height above the breaking limit 0.78 h at the wavemaker", nullptr, allow, &allow, nullptr));
  PetscOptionsEnd();
  p.type = types[which];
  p.allow_breaking = allow == PETSC_TRUE;
  MPSFLUME_CHECK_RANGE(comm, p.height >= 0 && std::isfinite(p.height), "-wave_height", p.height, "wave_height >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.height_offshore >= 0 && std::isfinite(p.height_offshore), "-wave_height_offshore", p.height_offshore,
                       "wave_height_offshore >= 0");
  MPSFLUME_CHECK_RANGE(comm, p.period > 0 && std::isfinite(p.period), "-wave_period", p.period, "wave_period > 0");
  MPSFLUME_CHECK_RANGE(comm, p.ramp_periods >= 0 && p.ramp_periods <= 10, "-wave_ramp_periods", p.ramp_periods,
                       "0 <= wave_ramp_periods <= 10");
  PetscCheck(p.type == "none" || p.height > 0 || p.height_offshore > 0, comm, PETSC_ERR_ARG_WRONG, "Option -wave_type %s needs -wave_height or -wave_height_offshore > 0", p.type.c_str());
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
