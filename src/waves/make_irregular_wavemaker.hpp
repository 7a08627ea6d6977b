#pragma once
// The irregular-sea wavemaker of the flume case (-wave_type irregular): its keys checked against
// the depth, so that an error names the key rather than the wave module's quantity, and the
// sea it makes printed. Unlike the permanent-form waves (make_wavemaker.hpp) it needs the run's
// length and the paddle's clearance: a random sea's stroke is known only by scanning its path.

#include <memory>

#include <mpi.h>
#include <petscsys.h>

#include "waves/piston_wavemaker.hpp"
#include "waves/wave_params.hpp"

namespace mpsflume {

// Collective: every rank builds the same wavemaker, and every rank raises the same error,
// naming the options. The sea of -wave_spectrum, -wave_hm0, -wave_tp, ... at the still-water
// `depth` of the paddle, calibrated by -wave_paddle_gain; it is an error if the paddle, up to
// `end_time` (or the scan's own limit), would move back further than `paddle_clearance` (m).
// *height_local is -wave_hm0. Both outputs are set only on success.
PetscErrorCode make_irregular_wavemaker(MPI_Comm comm, const WaveParams &wave, double depth, double gravity,
                                        double end_time, double paddle_clearance,
                                        std::unique_ptr<PistonWavemaker> *wavemaker, double *height_local);

}  // namespace mpsflume
