#pragma once
// -dummy_pressure wall: a pressure for the dummy rows behind the walls, so that a pressure
// gradient next to a wall sums over a full neighbourhood. Without it the dummies carry none
// and are left out of the sums (the paper): a fluid particle within re of a dummy then sees a
// neighbourhood cut off on the wall side, which the forms that carry p_i (symmetric, cmps)
// turn into a vertical error of a quarter of rho g at 0.2 m depth (docs/theory.md, "Dummy
// pressure").

#include "core/particles.hpp"
#include "mps/neighbor_grid.hpp"

namespace mpsflume {

// For each owned dummy d (kDummy, kWavemakerDummy):
//   p_d = sum_w w(r_dw) (p_w + rho g (y_w - y_d)) / sum_w w(r_dw)
// over the wall particles w (kWall, kWavemakerWall, owned or ghost) within re of d: the wall
// row's pressure carried down (or across) hydrostatically. A dummy with no wall particle in
// reach gets 0, and with `clip` a negative value becomes 0, as the solve's own do. Fluid and
// wall pressures are not touched; ghost dummies are their owners' to set.
void extrapolate_dummy_pressure(Particles &p, const NeighborList &list, double re, double density, double gravity,
                                bool clip);

}  // namespace mpsflume
