#pragma once
// Advancing a periodic schedule (outputs, probes, checkpoints) past the current time.

#include <cmath>
#include <limits>

namespace mpsflume {

// The first time of the series next, next + interval, ... that lies above `limit`. One or a
// few additions per step, as the schedules always did, so that their times stay bit for bit
// those of earlier runs (restarts compare against them). Where the series lags far behind (an
// interval far below the time step, or below the resolution of `limit`, e.g. -end_time 1e300
// makes the tolerance huge), repeated addition would take forever or never advance: the
// series jumps instead, and always ends above `limit`.
inline double advance_schedule(double next, double interval, double limit) {
  for (int k = 0; k < 64 && next <= limit; ++k) next += interval;
  if (next <= limit) next += std::ceil((limit - next) / interval) * interval;
  if (!(next > limit)) next = std::nextafter(limit, std::numeric_limits<double>::infinity());
  return next;
}

}  // namespace mpsflume
