#pragma once
// The flume's piston wavemaker for a permanent-form wave (-wave_type cnoidal, solitary or
// regular), built from its options at the still-water depth of the paddle. The irregular sea
// has its own set-up, which needs the run's length and the paddle's clearance.

#include <memory>

#include <mpi.h>
#include <petscsys.h>

#include "waves/piston_wavemaker.hpp"
#include "waves/wave_params.hpp"

namespace mpsflume {

// Collective: every rank builds the same wavemaker, and every rank raises the same error,
// naming the options. The height at the paddle, *height_local, is -wave_height, or else
// -wave_height_offshore shoaled by linear theory to `depth`; above the breaking limit 0.78 h
// it is an error unless -wave_allow_breaking. The wavemaker follows the theory of -wave_type,
// calibrated by -wave_paddle_gain, and what it makes is printed, with the theory's warning
// where the wave lies outside the theory's range.
PetscErrorCode make_flume_wavemaker(MPI_Comm comm, const WaveParams &wave, double depth, double gravity,
                                    std::unique_ptr<PistonWavemaker> *wavemaker, double *height_local);

}  // namespace mpsflume
