#include "mps/free_surface.hpp"

#include <cmath>

#include "mps/kernels.hpp"

namespace mpsflume {

void compute_neighbor_asymmetry(const Particles &p, const NeighborList &list, double re, double n0, double *asymmetry) {
  const double re2 = re * re;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double xi = p.x[i], yi = p.y[i];
    double fx = 0.0, fy = 0.0;
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = xi - p.x[j], ry = yi - p.y[j];
      const double r2 = rx * rx + ry * ry;
      if (r2 >= re2 || r2 <= 0.0) continue;
      const double r = std::sqrt(r2);
      const double w = re / r - 1.0;
      fx += w * rx / r;
      fy += w * ry / r;
    }
    asymmetry[i] = std::hypot(fx, fy) / n0;
  }
}

double flat_surface_asymmetry(double re_over_d0) {
  const int reach = static_cast<int>(std::ceil(re_over_d0)) + 1;
  double fy = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= 0; ++b) {
      if (a == 0 && b == 0) continue;
      const double r2 = static_cast<double>(a * a + b * b);
      const double w = weight_r2(r2, re_over_d0);
      if (w > 0.0) fy += w * (-b) / std::sqrt(r2);
    }
  return fy / lattice_constants(re_over_d0, 1.0).n0;
}

void mark_surface_by_number_density(const Particles &p, double threshold, std::vector<std::uint8_t> &flags) {
  for (std::size_t i = 0; i < p.n_owned; ++i) flags[i] = p.n[i] < threshold ? 1 : 0;
}

void mark_surface_auxiliary(const Particles &p, const double *asymmetry, const FreeSurfaceThresholds &t,
                            std::vector<std::uint8_t> &flags) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double n = p.n[i];
    flags[i] = (n < t.number_density_min || (n < t.number_density && asymmetry[i] >= t.asymmetry)) ? 1 : 0;
  }
}

namespace {

void mark_by_number_density(const Particles &p, const NeighborList &, double, double, const FreeSurfaceThresholds &t,
                            std::vector<double> &, std::vector<std::uint8_t> &flags) {
  mark_surface_by_number_density(p, t.number_density, flags);
}

void mark_by_number_density_and_asymmetry(const Particles &p, const NeighborList &list, double re, double n0,
                                          const FreeSurfaceThresholds &t, std::vector<double> &asymmetry,
                                          std::vector<std::uint8_t> &flags) {
  asymmetry.resize(p.n_owned);
  compute_neighbor_asymmetry(p, list, re, n0, asymmetry.data());
  mark_surface_auxiliary(p, asymmetry.data(), t, flags);
}

}  // namespace

FreeSurfaceRuleFunction free_surface_rule(FreeSurfaceRule rule) {
  switch (rule) {
    case FreeSurfaceRule::kAuxiliary:
      return mark_by_number_density_and_asymmetry;
    case FreeSurfaceRule::kNumberDensity:
      break;
  }
  return mark_by_number_density;
}

}  // namespace mpsflume
