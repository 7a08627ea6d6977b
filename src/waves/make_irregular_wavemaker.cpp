#include "waves/make_irregular_wavemaker.hpp"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <utility>

#include "waves/irregular_wave.hpp"

namespace mpsflume {

PetscErrorCode make_irregular_wavemaker(MPI_Comm comm, const WaveParams &wave, double depth, double gravity,
                                        double end_time, double paddle_clearance,
                                        std::unique_ptr<PistonWavemaker> *wavemaker, double *height_local) {
  PetscFunctionBeginUser;
  constexpr double kPi = 3.14159265358979323846;
  const double h = depth;
  IrregularWaveSpec spec;
  try {
    spec.spectrum = parse_wave_spectrum(wave.spectrum);
  } catch (const std::exception &e) {
    SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Option -wave_spectrum: %s", e.what());
  }
  spec.hm0 = wave.hm0;
  spec.tp = wave.tp;
  spec.gamma = wave.gamma;
  spec.seed = static_cast<std::uint64_t>(wave.seed);
  spec.components = static_cast<int>(wave.components);
  spec.ramp_periods = wave.ramp_periods;
  double kp_h = 0.0;
  try {
    kp_h = linear_wavenumber(2.0 * kPi / spec.tp, h, gravity) * h;
  } catch (const std::exception &e) {
    // Only a period far outside any flume's (1e-300 s, 1e300 s) gets here.
    SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Option -wave_tp = %g: no linear wavenumber at flume_depth %g m (%s)",
            spec.tp, h, e.what());
  }
  PetscCall(check_irregular_wave(comm, wave, h, kp_h));
  std::unique_ptr<PistonWavemaker> made;
  try {
    made = std::make_unique<PistonWavemaker>(spec, h, gravity);
    made->set_paddle_gain(wave.paddle_gain);
  } catch (const std::exception &e) {
    SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Wavemaker: %s", e.what());
  }
  const IrregularWave &iw = *made->irregular_wave();
  // The piston slides on the bed, which ends -flume_paddle_clearance behind x = 0: a back
  // stroke past it would leave the bed (flume_case.hpp). The scan costs N sines per sample,
  // every Tp / 200; it covers the run up to ~1e8 sines (a second), which for the default
  // 1000 components is 750 Tp.
  const double scan_end = std::min(end_time, 1.0e8 / (200.0 * spec.components) * spec.tp);
  const std::pair<double, double> bounds = made->displacement_bounds(scan_end);
  PetscCheck(-bounds.first <= paddle_clearance, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "The irregular paddle moves %g m behind its rest position by t = %g s, more than -flume_paddle_clearance "
             "%g m: raise the clearance (the significant stroke is %g m), or lower -wave_hm0",
             -bounds.first, scan_end, paddle_clearance, iw.significant_stroke());
  PetscCall(PetscPrintf(comm,
                        "  irregular wave: %s, Hm0 = %.4f m, Tp = %.3f s at h = %.4f m, kp h = %.3f, %d components "
                        "from %.3f to %.3f Hz (%.2f %% of m0 outside, dropped), seed %lld, significant stroke %.4f m, "
                        "paddle from %.4f to %.4f m up to t = %g s\n",
                        to_string(spec.spectrum), spec.hm0, spec.tp, h, iw.kp_h(), spec.components, kBandLow * iw.fp(),
                        kBandHigh * iw.fp(), 100.0 * iw.dropped_fraction(), (long long)wave.seed,
                        iw.significant_stroke(), bounds.first, bounds.second, scan_end));
  *height_local = spec.hm0;
  *wavemaker = std::move(made);
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
