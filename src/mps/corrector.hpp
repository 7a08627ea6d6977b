#pragma once
// The corrector of section 2.3 of the paper (docs/theory.md, "Correction step"): after the
// Poisson solve, the pressure gradient takes the intermediate velocity u* to u^{k+1}, and the
// particle, already moved by dt u* in the explicit stage, moves on by dt times the change.

#include "core/particles.hpp"

namespace mpsflume {

// For owned fluid i, with du_i = -(dt / density) grad_x[i] and dv_i likewise from grad_y:
//   u_i += du_i, v_i += dv_i, x_i += dt du_i, y_i += dt dv_i.
// grad_x, grad_y hold <grad p> of the owned particles (n_owned entries). Walls, dummies and
// the paddle are left as they were, and so are ghosts.
void apply_pressure_correction(Particles &p, const double *grad_x, const double *grad_y, double dt, double density);

}  // namespace mpsflume
