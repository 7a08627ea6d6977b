#include "waves/make_wavemaker.hpp"

#include <exception>
#include <string>

#include "waves/cnoidal_wave.hpp"
#include "waves/regular_wave.hpp"
#include "waves/solitary_wave.hpp"

namespace mpsflume {

PetscErrorCode make_flume_wavemaker(MPI_Comm comm, const WaveParams &wave, double depth, double gravity,
                                    std::unique_ptr<PistonWavemaker> *wavemaker, double *height_local) {
  PetscFunctionBeginUser;
  const double h = depth;
  const double H = wave.height > 0 ? wave.height : shoal_offshore_height(wave.height_offshore, wave.period, h, gravity);
  *height_local = H;
  PetscCheck(wave.allow_breaking || H < 0.78 * h, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The wave height at the wavemaker, %g m, is above the breaking limit 0.78 h = %g m for -flume_depth %g m; "
             "lower -wave_height(_offshore), deepen the flume, or add -wave_allow_breaking",
             H, 0.78 * h, h);
  std::unique_ptr<PistonWavemaker> made;
  try {
    const WaveTheory theory = parse_wave_theory(wave.type);
    if (theory == WaveTheory::kRegular)
      made = std::make_unique<PistonWavemaker>(
          make_regular_wave(H, wave.period, h, gravity, static_cast<int>(wave.order)), wave.ramp_periods);
    else
      made = std::make_unique<PistonWavemaker>(theory, H, wave.period, h, gravity, wave.ramp_periods);
    made->set_paddle_gain(wave.paddle_gain);
  } catch (const std::exception &e) {
    SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Wavemaker: %s", e.what());
  }
  if (wave.paddle_gain != 1.0)
    PetscCall(PetscPrintf(comm, "  paddle gain %.4g: the paddle moves %.4g times the theory's path\n", wave.paddle_gain,
                          wave.paddle_gain));
  std::string warning;
  if (const CnoidalWave *cw = made->cnoidal_wave()) {
    warning = validity_warning(*cw);
    PetscCall(PetscPrintf(
        comm,
        "  cnoidal wave: H = %.4f m at h = %.4f m, T = %.3f s, L = %.4f m, C = %.4f m/s, Ursell %.1f, m = 1 - %.3e\n",
        cw->H, cw->h, cw->T, cw->L, cw->C, cw->ursell, cw->m1));
  } else if (const SolitaryWave *sw = made->solitary_wave()) {
    warning = validity_warning(*sw);
    PetscCall(
        PetscPrintf(comm, "  solitary wave: H = %.4f m at h = %.4f m, stroke %.4f m\n", sw->H, sw->h, stroke(*sw)));
  } else if (const RegularWave *rw = made->regular_wave()) {
    warning = validity_warning(*rw);
    PetscCall(PetscPrintf(
        comm,
        "  regular wave (order %d, %s): H = %.4f m at h = %.4f m, T = %.3f s, L = %.4f m, C = %.4f m/s, kh = %.3f, H/L = %.4f (Miche limit %.4f), Ursell %.1f, stroke S = %.4f m, second-order paddle term %.3e m\n",
        rw->order, rw->order == 1 ? "Airy" : "second-order Stokes", rw->H, rw->h, rw->T, rw->L, rw->C, rw->kh,
        rw->steepness, rw->breaking_steepness, rw->ursell, rw->stroke, rw->paddle_second));
  }
  if (!warning.empty()) PetscCall(PetscPrintf(comm, "  WARNING: %s\n", warning.c_str()));
  *wavemaker = std::move(made);
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
