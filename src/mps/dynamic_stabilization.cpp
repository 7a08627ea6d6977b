#include "mps/dynamic_stabilization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpsflume {

namespace {

// The one loop of both references; Threshold gives the d_DS of pair (i, j) and is
// resolved at compile time, so the fixed reference runs the arithmetic it always ran.
template <class Threshold>
void stabilize(const Particles &p, const NeighborList &list, double coefficient, double dt, Threshold threshold,
               double *u_new, double *v_new) {
  const double rate = coefficient / dt;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double ui = p.u[i], vi = p.v[i];
    if (is_fluid(p.kind[i])) {
      const double xi = p.x[i], yi = p.y[i];
      for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
        const std::int32_t j = list.nbr[k];
        const double rx = p.x[j] - xi, ry = p.y[j] - yi;
        const double r2 = rx * rx + ry * ry;
        const double d = threshold(i, static_cast<std::size_t>(j));
        const double d2 = d * d;
        if (r2 >= d2 || r2 <= 0.0) continue;
        const double r = std::sqrt(r2);
        const double ex = rx / r, ey = ry / r;
        const double opening = (p.u[j] - p.u[i]) * ex + (p.v[j] - p.v[i]) * ey;
        const double shortfall = rate * (d - r) - opening;
        if (shortfall <= 0.0) continue;
        const double share = is_fluid(p.kind[j]) ? 0.5 * shortfall : shortfall;
        ui -= share * ex;
        vi -= share * ey;
      }
    }
    u_new[i] = ui;
    v_new[i] = vi;
  }
}

}  // namespace

void compute_dynamic_stabilization(const Particles &p, const NeighborList &list, double distance, double coefficient,
                                   double dt, double *u_new, double *v_new) {
  stabilize(
      p, list, coefficient, dt, [distance](std::size_t, std::size_t) { return distance; }, u_new, v_new);
}

void compute_local_spacing(const Particles &p, const NeighborList &list, double cap, double *spacing) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double first = std::numeric_limits<double>::infinity(), second = first;
    const double xi = p.x[i], yi = p.y[i];
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      const double r2 = rx * rx + ry * ry;
      if (r2 <= 0.0) continue;
      if (r2 < first) {
        second = first;
        first = r2;
      } else if (r2 < second) {
        second = r2;
      }
    }
    spacing[i] = std::min(cap, std::sqrt(second));
  }
}

void compute_dynamic_stabilization_local(const Particles &p, const NeighborList &list, double distance_share,
                                         double coefficient, double dt, const double *spacing, double *u_new,
                                         double *v_new) {
  stabilize(
      p, list, coefficient, dt,
      [distance_share, spacing](std::size_t i, std::size_t j) {
        return distance_share * std::min(spacing[i], spacing[j]);
      },
      u_new, v_new);
}

}  // namespace mpsflume
