#include "mps/corrective_matrix.hpp"

#include <cmath>

#include "mps/gradient_sum.hpp"

namespace mpsflume {

namespace {

// <grad phi>_i = C_i s_i / n0.
struct CorrectedScale {
  double inv_n0;
  const CorrectiveMatrix *matrices;
  void operator()(std::size_t i, double sx, double sy, double *gx, double *gy) const {
    const CorrectiveMatrix &m = matrices[i];
    gx[i] = inv_n0 * (m.xx * sx + m.xy * sy);
    gy[i] = inv_n0 * (m.xy * sx + m.yy * sy);
  }
};

}  // namespace

std::size_t compute_corrective_matrices(const Particles &p, const NeighborList &list, const MpsConstants &c,
                                        double min_eigen_ratio, std::vector<CorrectiveMatrix> &matrices) {
  const double re = c.re_density;
  const double inv_n0 = 1.0 / c.n0_density;
  matrices.resize(p.n_owned);
  std::size_t fallbacks = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double axx = 0.0, axy = 0.0, ayy = 0.0;
    for_each_pressure_neighbor(p, list, re, c.gradient_kinds, i,
                               [&](std::int32_t, double rx, double ry, double r2, double w) {
                                 const double f = w / r2;
                                 axx += f * rx * rx;
                                 axy += f * rx * ry;
                                 ayy += f * ry * ry;
                               });
    axx *= inv_n0;
    axy *= inv_n0;
    ayy *= inv_n0;
    const double half_trace = 0.5 * (axx + ayy);
    const double radius = std::sqrt(0.25 * (axx - ayy) * (axx - ayy) + axy * axy);
    const double lambda_max = half_trace + radius, lambda_min = half_trace - radius;
    CorrectiveMatrix &m = matrices[i];
    if (!(lambda_max > 0.0) || lambda_min < min_eigen_ratio * lambda_max || !(lambda_min > 0.0)) {
      m.xx = m.yy = kDim;
      m.xy = 0.0;
      ++fallbacks;
      continue;
    }
    const double det = axx * ayy - axy * axy;
    m.xx = ayy / det;
    m.xy = -axy / det;
    m.yy = axx / det;
  }
  return fallbacks;
}

void compute_corrected_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                                const std::vector<CorrectiveMatrix> &matrices, double *gx, double *gy) {
  gradient_sum(p, list, c.re_density, c.gradient_kinds, DifferenceTerm{phi},
               CorrectedScale{1.0 / c.n0_density, matrices.data()}, gx, gy);
}

}  // namespace mpsflume
