#pragma once
// Free-surface detection. The paper's rule (eq. 12) marks a particle whose number density is
// low; inside the fluid the number density of a disordered distribution dips below beta n0
// too, and such a particle gets p = 0 in the middle of the water. The auxiliary rule also
// asks that the neighbourhood be one-sided, measured by the asymmetry of the neighbour
// distribution as in Khayyer, Gotoh & Shao (2009).

#include <cstdint>
#include <vector>

#include "core/params.hpp"
#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"

namespace mpsflume {

// |F_i|, F_i = (1/n0) sum_j w(r_ij) (r_i - r_j) / r_ij over the neighbours of every kind
// within re (those the number density counts), for owned i: 0 for a full, symmetric
// neighbourhood, largest for a particle with all its neighbours on one side.
void compute_neighbor_asymmetry(const Particles &p, const NeighborList &list, double re, double n0, double *asymmetry);

// |F| of a particle on the flat top row of a perfect square lattice (its own row and the
// half-plane below it) at radius re_over_d0 d0; it does not depend on d0.
double flat_surface_asymmetry(double re_over_d0);

struct FreeSurfaceThresholds {
  double number_density;      // beta n0
  double number_density_min;  // beta_min n0: below it a particle is on the surface whatever its asymmetry
  double asymmetry;           // alpha |F| of a flat surface
};

// The paper's rule: surface where n_i < beta n0, for owned i.
void mark_surface_by_number_density(const Particles &p, double threshold, std::vector<std::uint8_t> &flags);

// Surface where n_i < beta_min n0, or where n_i < beta n0 and |F_i| >= alpha |F_flat|.
void mark_surface_auxiliary(const Particles &p, const double *asymmetry, const FreeSurfaceThresholds &t,
                            std::vector<std::uint8_t> &flags);

// The rule of -free_surface with what it reads, as one function chosen once at set-up
// (free_surface_rule): writes the flags of owned particles, from the number densities of
// owned particles and, for the auxiliary rule, their neighbours within re, whose
// asymmetry it keeps in `scratch`.
using FreeSurfaceRuleFunction = void (*)(const Particles &p, const NeighborList &list, double re, double n0,
                                         const FreeSurfaceThresholds &t, std::vector<double> &scratch,
                                         std::vector<std::uint8_t> &flags);
FreeSurfaceRuleFunction free_surface_rule(FreeSurfaceRule rule);

}  // namespace mpsflume
