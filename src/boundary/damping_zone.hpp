#pragma once
// The flume's absorbing zone (-damping_length, -damping_rate; docs/theory.md section 2,
// predict_explicit()): the velocity of fluid in the last stretch before the end wall is
// relaxed towards rest, so that what the end wall would reflect is damped before it gets
// back to the gauges.

#include "core/particles.hpp"

namespace mpsflume {

struct DampingZone {
  double start = 0.0;  // x where the zone begins (m)
  double end = 0.0;    // x of the end wall, where the rate is full (m)
  double rate = 0.0;   // relaxation rate at the end wall (1/s); 0: no zone
};

// For owned fluid i with x_i > start (and rate > 0): u_i, v_i *= 1 / (1 + dt rate s^2), with
// s = (x_i - start) / (end - start). Reads the positions, so call it between the explicit
// velocity update and the position update it feeds. Everything else is left as it was.
void apply_damping_zone(Particles &p, const DampingZone &zone, double dt);

}  // namespace mpsflume
