#include "boundary/damping_zone.hpp"

namespace mpsflume {

void apply_damping_zone(Particles &p, const DampingZone &zone, double dt) {
  if (!(zone.rate > 0.0)) return;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!is_fluid(p.kind[i]) || !(p.x[i] > zone.start)) continue;
    // Absorbing zone: implicit relaxation of the velocity towards rest, its rate rising
    // as s^2 from 0 at the zone's start to damping_rate at the end wall, so the wave
    // meets no sudden change of medium to reflect from.
    const double s = (p.x[i] - zone.start) / (zone.end - zone.start);
    const double f = 1.0 / (1.0 + dt * zone.rate * s * s);
    p.u[i] *= f;
    p.v[i] *= f;
  }
}

}  // namespace mpsflume
