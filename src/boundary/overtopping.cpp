#include "boundary/overtopping.hpp"

namespace mpsflume {

void OvertoppingMeter::add(const std::vector<EscapedParticle> &removed, double t) {
  std::int64_t n = 0;
  for (const auto &e : removed) n += e.x >= x_edge_ ? 1 : 0;
  if (n > 0 && s_.first_time < 0) s_.first_time = t;
  s_.particles += n;
}

double OvertoppingMeter::sample(double t) {
  const double dt = t - s_.sample_time;
  const double q = dt > 0 ? cell_ * static_cast<double>(s_.particles - s_.sample_particles) / dt : 0.0;
  s_.sample_time = t;
  s_.sample_particles = s_.particles;
  return q;
}

double OvertoppingMeter::mean_discharge(double t) const {
  if (s_.first_time < 0 || t <= s_.first_time) return 0.0;
  return volume_per_width() / (t - s_.first_time);
}

}  // namespace mpsflume
