#pragma once
// Plunging-breaker detection from the distributed particles: when a jet leaves the crest
// (an overhang of the water body) and when it touches down (it closes a pocket of air).
//
// The water is seen through an occupancy grid of square cells of side `cell` (2 d0 by
// default: big enough that a cell inside the water always holds a particle, small enough
// to resolve a jet a few d0 thick). A cell is
//   solid     if its centre lies below bed_y(x) + d0/2 (the bed surface, the top of a
//             permeable layer; pore water is ignored), beyond the end wall, or in a
//             column up to one cell in front of the piston face;
//   water     if it holds at least one fluid particle and is not solid;
//   empty     otherwise.
// Water cells form components by 8-connectivity; the body is the component with the most
// cells (the wave and everything joined to it), the rest are splash. Empty cells form
// components by 4-connectivity; one that touches the top, the left or the right edge of
// the grid is open air, any other is an enclosed air pocket.
//
//   covered air   an open-air cell with a body cell somewhere above it in its column and
//                 a body or solid cell somewhere below it: air under an overhanging part
//                 of the body. A steep but single-valued surface has none.
//   jet emission  the first probe with at least `min_cells` covered-air cells. Its time,
//                 and the position of the body cell above the most shoreward covered-air
//                 cell (the jet tip), are recorded.
//   touchdown     a probe within `window` seconds after emission with an enclosed pocket
//                 whose shoreward edge is no more than five cells behind the emission point
//                 (the tip may curl back as it falls), either of at least `min_cells`
//                 cells, or of any size but seen in `pocket_probes` consecutive probes:
//                 the jet has closed onto the water ahead or the bed. Position: that edge
//                 (where the tip landed). A jet with no touchdown in its window lapses, and
//                 the next overhang is the candidate. The second route is there because
//                 at the paper's spacing the air a jet traps is one to three cells, for a
//                 tenth of a second: whether its largest probe reaches min_cells turns on
//                 round-off (docs/validation.md, "Slope"), its lasting presence does not.
//   plunging      both seen. A spilling breaker shows neither.
//
// The grid is reduced with one MPI_Allreduce (MAX) of one byte per cell, so every rank
// labels the same grid and gets the same answer; no particle is gathered.

#include <cstdint>
#include <vector>

#include <petscsys.h>

#include "cases/flume_case.hpp"
#include "core/particles.hpp"

namespace mpsflume {

struct BreakerObservation {
  double time = 0.0;
  std::int64_t covered_air_cells = 0;
  double tip_x = 0.0, tip_y = 0.0;              // jet tip (NaN without covered air)
  std::int64_t pocket_cells = 0;                // largest enclosed air pocket
  double pocket_front_x = 0.0, pocket_y = 0.0;  // its shoreward edge and mean height (NaN without)
  std::int64_t splash_particles = 0;            // fluid particles outside the body (above the bed)
  std::int64_t body_cells = 0;
};

struct BreakerEvents {
  // The jet whose touchdown was seen (or the live candidate), and the first overhang of
  // the run whatever followed it.
  bool jet = false, touchdown = false, first_jet = false;
  double first_jet_time = 0.0, first_jet_x = 0.0, first_jet_y = 0.0;
  double jet_time = 0.0, jet_x = 0.0, jet_y = 0.0;
  double touchdown_time = 0.0, touchdown_x = 0.0, touchdown_y = 0.0;
  std::int64_t max_splash_particles = 0;
  double max_splash_time = 0.0;
  // Consecutive probes so far, since the live candidate's emission, with an enclosed
  // pocket in the touchdown place (checkpointed: a restart continues the count).
  std::int64_t pocket_run = 0;
  // Every jet candidate in order (the first kMaxOverhangs): when and where an overhang
  // of at least min_cells appeared with no live candidate before it.
  static constexpr std::size_t kMaxOverhangs = 32;
  std::vector<double> overhang_time, overhang_x, overhang_y;
};

class BreakerDetector {
 public:
  // x range: paddle face to end wall; y range: the lowest bed point to `y_top`.
  // window: how long after its emission a jet may touch down (s).
  // pocket_probes: consecutive probes with a pocket that also count as touchdown (0: off).
  void setup(const FlumeLayout &layout, double y_top, double cell, std::int64_t min_cells, double window,
             std::int64_t pocket_probes);

  // Collective. Observes the owned fluid particles [0, n_owned) and updates the events;
  // paddle_x is the piston face's position now.
  PetscErrorCode observe(MPI_Comm comm, const Particles &p, double t, double paddle_x, BreakerObservation *obs);

  const BreakerEvents &events() const { return events_; }
  // A restart continues the record of the run it continues.
  void restore(const BreakerEvents &events) { events_ = events; }
  double cell() const { return h_; }
  std::int64_t min_cells() const { return min_cells_; }
  std::int64_t pocket_probes() const { return pocket_probes_; }

 private:
  FlumeLayout layout_;
  double x0_ = 0, y0_ = 0, h_ = 0;
  int nx_ = 0, ny_ = 0;
  std::int64_t min_cells_ = 3;
  std::int64_t pocket_probes_ = 0;
  double window_ = 1.0;
  std::vector<unsigned char> solid_, local_, occupied_;
  std::vector<int> water_label_, air_label_, stack_;
  BreakerEvents events_;
};

}  // namespace mpsflume
