#pragma once
// The CMPS pressure gradient of Khayyer & Gotoh (2008): the pair term is symmetric in i and
// j, so the pressure forces of a pair are equal and opposite (linear momentum is conserved
// pair by pair), and it is never negative, so they always push the pair apart.

#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"
#include "mps/operators.hpp"

namespace mpsflume {

// phi_hat_i = min(phi_i, min_j phi_j) over the neighbours j within re of the kinds in `kinds`
// (MpsConstants::gradient_kinds: the same minimum as the `min` form), for owned i.
void compute_local_minimum(const Particles &p, const NeighborList &list, const double *phi, double re, double *phi_hat,
                           KindMask kinds = kPressureKinds);

// <grad phi>_i = (D0/n0) sum_j [(phi_i + phi_j) - (phi_hat_i + phi_hat_j)] r_ij w(r_ij) / r_ij^2
// over neighbours that carry pressure, at re_density, for owned i. phi_hat must hold the
// values of owned and ghost particles (a ghost's minimum is its owner's: its own neighbours
// are not all on this rank).
void compute_cmps_gradient(const Particles &p, const NeighborList &list, const double *phi, const double *phi_hat,
                           const MpsConstants &c, double *gx, double *gy);

}  // namespace mpsflume
