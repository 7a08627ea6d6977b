#include "mps/conservative_gradient.hpp"

#include <algorithm>

#include "mps/gradient_sum.hpp"

namespace mpsflume {

namespace {

// d_ij = (phi_i - phi_hat_i) + (phi_j - phi_hat_j), the sum of the two excesses over the
// local minima, so that the pair term of (i, j) and of (j, i) are the same number bit for bit.
struct ExcessSumTerm {
  const double *phi, *phi_hat;
  double own(std::size_t i) const { return phi[i] - phi_hat[i]; }
  double operator()(double excess_i, std::int32_t j) const { return excess_i + (phi[j] - phi_hat[j]); }
};

}  // namespace

void compute_local_minimum(const Particles &p, const NeighborList &list, const double *phi, double re, double *phi_hat,
                           KindMask kinds) {
  const double re2 = re * re;
  for (std::size_t i = 0; i < p.n_owned; ++i) phi_hat[i] = local_minimum(p, list, phi, re2, kinds, i);
}

void compute_cmps_gradient(const Particles &p, const NeighborList &list, const double *phi, const double *phi_hat,
                           const MpsConstants &c, double *gx, double *gy) {
  gradient_sum(p, list, c.re_density, c.gradient_kinds, ExcessSumTerm{phi, phi_hat}, Eq3Scale{kDim / c.n0_density}, gx,
               gy);
}

}  // namespace mpsflume
