#pragma once
// Round-off-sized nudges of the start positions (-perturb_positions, -perturb_seed): members
// of a validation ensemble that differ only in the last digits of the initial state. A
// criterion that one of them fails measures noise, not the method (docs/validation.md,
// "Ensembles").

#include <cstdint>

#include "core/particles.hpp"

namespace mpsflume {

// A number in [-1, 1) that depends only on (seed, id, component): the same particle gets the
// same nudge on any number of ranks and in any storage order.
double perturbation_unit(std::uint64_t seed, std::int64_t id, int component);

// Moves every owned fluid particle by up to `eps` (m) in x and in y, independently and
// uniformly. Walls, dummies and the wavemaker stay on their lattice: the geometry is the
// case's, only the water's start differs. eps = 0 leaves the positions bitwise unchanged.
void perturb_fluid_positions(Particles &p, double eps, std::uint64_t seed);

}  // namespace mpsflume
