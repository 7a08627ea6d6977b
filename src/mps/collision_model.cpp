#include "mps/collision_model.hpp"

#include "mps/operators.hpp"

namespace mpsflume {

void apply_collision_model(Particles &p, const NeighborList &list, double distance, double restitution, double dt,
                           double *u_new, double *v_new) {
  compute_collisions(p, list, distance, restitution, u_new, v_new);
  const std::size_t n = p.n_owned;
  // The explicit stage already moved the particle by dt u*: moving it on by dt times the
  // change makes the step's motion dt u_new, as if the collision had come before the move.
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.x[i] += dt * (u_new[i] - p.u[i]);
    p.y[i] += dt * (v_new[i] - p.v[i]);
    p.u[i] = u_new[i];
    p.v[i] = v_new[i];
  }
}

}  // namespace mpsflume
