#include "cases/perturb_positions.hpp"

namespace mpsflume {

namespace {

// SplitMix64's finaliser: consecutive ids map to unrelated 64-bit patterns, with no state
// to carry between calls (a generator stream would tie the nudge to the storage order).
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double perturbation_unit(std::uint64_t seed, std::int64_t id, int component) {
  const std::uint64_t h =
      mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(id)) + static_cast<std::uint64_t>(component));
  // The top 53 bits give every double in [0, 1) on a grid of 2^-53.
  const double unit = static_cast<double>(h >> 11) * 0x1.0p-53;
  return 2.0 * unit - 1.0;
}

void perturb_fluid_positions(Particles &p, double eps, std::uint64_t seed) {
  if (eps == 0.0) return;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.x[i] += eps * perturbation_unit(seed, p.id[i], 0);
    p.y[i] += eps * perturbation_unit(seed, p.id[i], 1);
  }
}

}  // namespace mpsflume
