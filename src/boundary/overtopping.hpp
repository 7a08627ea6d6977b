#pragma once
// Overtopping of a flume crest (-flume_crest_height): the volume per metre width of the
// water that crossed the crest's landward edge, which is where the domain ends. Each fluid
// particle stands for d0^2 of water per metre width (its lattice cell), so the volume is
// d0^2 times the particles removed past the edge (docs/user-guide.md, "Overtopping").

#include <cstdint>
#include <vector>

#include "boundary/escaped_particles.hpp"

namespace mpsflume {

struct OvertoppingState {
  std::int64_t particles = 0;  // fluid particles past the landward edge since t = 0
  double first_time = -1.0;    // end of the step of the first one (s); negative: none yet
  double sample_time = 0.0;    // the last sample written to overtopping.csv (s)
  std::int64_t sample_particles = 0;
};

class OvertoppingMeter {
 public:
  void setup(double x_edge, double d0) {
    x_edge_ = x_edge;
    cell_ = d0 * d0;
  }
  // This step's removals (the same list on every rank): those at or past the edge count.
  void add(const std::vector<EscapedParticle> &removed, double t);
  double volume_per_width() const { return cell_ * static_cast<double>(s_.particles); }
  // The mean discharge (m^3/s per m) since the previous sample, which then becomes `t`.
  double sample(double t);
  // q over [first overtopping, t] (m^3/s per m); 0 before any.
  double mean_discharge(double t) const;
  const OvertoppingState &state() const { return s_; }
  void restore(const OvertoppingState &s) { s_ = s; }

 private:
  double x_edge_ = 0.0, cell_ = 0.0;
  OvertoppingState s_;
};

}  // namespace mpsflume
