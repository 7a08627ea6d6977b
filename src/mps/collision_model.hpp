#pragma once
// The collision model as the paper scheme's pairwise stabilisation applies it (-stabilization
// collision, -collision_distance, -collision_restitution; docs/theory.md section 3): after the
// explicit stage, fluid pairs closer than the distance that approach each other exchange
// momentum (compute_collisions, operators.hpp), and each fluid particle takes its new
// velocity and moves by dt times the change.

#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"

namespace mpsflume {

// For owned particles: (u_new, v_new) = compute_collisions(p, list, distance, restitution)
// (n_owned entries each, the caller's scratch; they keep the new velocities). Then for owned
// fluid i: x_i += dt (u_new_i - u_i), y_i += dt (v_new_i - v_i), u_i = u_new_i, v_i = v_new_i.
// Walls, dummies, the paddle and ghosts are left as they were.
void apply_collision_model(Particles &p, const NeighborList &list, double distance, double restitution, double dt,
                           double *u_new, double *v_new);

}  // namespace mpsflume
