#include "mps/corrector.hpp"

namespace mpsflume {

void apply_pressure_correction(Particles &p, const double *grad_x, const double *grad_y, double dt, double density) {
  const std::size_t n = p.n_owned;
  const double s = dt / density;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double du = -s * grad_x[i], dv = -s * grad_y[i];
    p.u[i] += du;
    p.v[i] += dv;
    p.x[i] += dt * du;
    p.y[i] += dt * dv;
  }
}

}  // namespace mpsflume
