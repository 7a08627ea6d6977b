#pragma once
// Plain struct of arrays for the particles one rank holds.
// Owned particles are [0, n_owned); ghosts (copies of other ranks' particles that lie
// within the interaction radius of an owned one) are [n_owned, n_owned + n_ghost).

#include <cstdint>
#include <vector>

#include <petscsys.h>

namespace mpsflume {

// Values are the `kind` dataset of the output contract (GUIDE section 5).
enum Kind : std::int32_t {
  kFluid = 0,
  kWall = 1,            // fixed wall row in contact with fluid: a Poisson unknown
  kDummy = 2,           // fixed rows behind the wall: number density only
  kWavemakerWall = 3,   // moving piston, Poisson unknown
  kWavemakerDummy = 4,  // moving piston, number density only
};

inline bool is_fluid(std::int32_t k) {
  return k == kFluid;
}
// Particles that carry a pressure (rows of the Poisson matrix).
inline bool has_pressure(std::int32_t k) {
  return k == kFluid || k == kWall || k == kWavemakerWall;
}
// A set of kinds as bits (1 << kind): which neighbours a pressure gradient sums over.
using KindMask = std::uint32_t;
constexpr KindMask kind_bit(std::int32_t k) {
  return KindMask{1} << static_cast<unsigned>(k);
}
// The kinds that carry a pressure in the Poisson solve: what a gradient sees by default.
constexpr KindMask kPressureKinds = kind_bit(kFluid) | kind_bit(kWall) | kind_bit(kWavemakerWall);
// With -dummy_pressure wall the dummy rows carry one too (boundary/dummy_pressure.hpp).
constexpr KindMask kPressureAndDummyKinds = kPressureKinds | kind_bit(kDummy) | kind_bit(kWavemakerDummy);
inline bool in_mask(KindMask m, std::int32_t k) {
  return (m >> static_cast<unsigned>(k)) & 1u;
}
inline bool is_moving_wall(std::int32_t k) {
  return k == kWavemakerWall || k == kWavemakerDummy;
}
constexpr int kNumKinds = 5;

// Reusable buffers for Particles::permute_owned, one per element type.
struct PermuteScratch {
  std::vector<double> real;
  std::vector<std::int64_t> int64;
  std::vector<std::int32_t> int32;
  std::vector<std::uint8_t> byte;
  std::vector<PetscInt> row;
};

struct Particles {
  // State carried from step to step (migrated with the particle, written to checkpoints).
  std::vector<double> x, y;        // position (m)
  std::vector<double> u, v;        // velocity (m/s)
  std::vector<double> p;           // pressure (Pa)
  std::vector<std::int32_t> kind;  // Kind
  std::vector<std::int64_t> id;    // stable global id

  // Per-step quantities (recomputed each step; ghosts receive them where needed).
  std::vector<double> n;  // number density at re_density
  std::vector<std::uint8_t> free_surface;
  std::vector<std::uint8_t> permeable;
  std::vector<PetscInt> row;  // global Poisson row, -1 where no unknown

  std::size_t n_owned = 0;
  std::size_t n_ghost = 0;

  std::size_t size() const { return n_owned + n_ghost; }

  // Resize every array to `total` entries (new entries zeroed).
  void resize(std::size_t total);
  // Append one owned particle; only valid while there are no ghosts.
  void push_back(double x, double y, double u, double v, std::int32_t kind, std::int64_t id);
  // Drop all ghosts.
  void clear_ghosts();
  // Copy entry `from` to slot `to` (all arrays).
  void copy_entry(std::size_t from, std::size_t to);
  // Reorder the owned entries: new entry k is old entry order[k] (all arrays). `order`
  // is a permutation of [0, n_owned); only valid while there are no ghosts.
  void permute_owned(const std::vector<std::size_t> &order, PermuteScratch &scratch);
};

}  // namespace mpsflume
