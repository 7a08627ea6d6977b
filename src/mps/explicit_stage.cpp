#include "mps/explicit_stage.hpp"

namespace mpsflume {

void apply_explicit_forces(Particles &p, const double *lap_u, const double *lap_v, const double *drag_x,
                           const double *drag_y, double nu, double gravity, double dt) {
  const std::size_t n = p.n_owned;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.u[i] += dt * (nu * lap_u[i] + drag_x[i]);
    p.v[i] += dt * (nu * lap_v[i] - gravity + drag_y[i]);
  }
}

void move_fluid_by_velocity(Particles &p, double dt) {
  const std::size_t n = p.n_owned;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.x[i] += dt * p.u[i];
    p.y[i] += dt * p.v[i];
  }
}

}  // namespace mpsflume
