#pragma once
// The one loop every MPS gradient form runs (eq. 3 and the forms built on it): for owned i,
//   s_i = sum_j d_ij r_ij w(r_ij) / r_ij^2
// over the neighbours j within re_density that carry pressure, then <grad phi>_i from s_i.
// A form is its pair difference d_ij (the PairTerm) and what it makes of s_i (the Scale),
// both types, so each form is its own instantiation of the loop with no test of the form
// inside it. Both are inlined: each sum's operations and their order are those written
// here and in the terms, which every output depends on bit for bit, so a term must keep
// its expression as it stands (d_ij * w / r2, then the products with rx and ry).

#include <cstddef>
#include <cstdint>

#include "core/particles.hpp"
#include "mps/kernels.hpp"
#include "mps/neighbor_grid.hpp"

namespace mpsflume {

// Calls visit(j, rx, ry, r2, w) for every neighbour j of owned i that carries pressure and
// has a non-zero weight at radius re (r = r_j - r_i): the neighbourhood a gradient sums over,
// and the one its corrective matrix is the moment of. A NaN distance is visited (its weight
// is NaN, not zero), so a broken state reaches the sums.
template <class Visit>
inline void for_each_pressure_neighbor(const Particles &p, const NeighborList &list, double re, KindMask kinds,
                                       std::size_t i, Visit &&visit) {
  const double xi = p.x[i], yi = p.y[i];
  for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
    const std::int32_t j = list.nbr[k];
    if (!in_mask(kinds, p.kind[j])) continue;
    const double rx = p.x[j] - xi, ry = p.y[j] - yi;
    const double r2 = rx * rx + ry * ry;
    const double w = weight_r2(r2, re);
    if (w == 0.0) continue;
    visit(j, rx, ry, r2, w);
  }
}

// A PairTerm has own(i), the part of d_ij that depends on i alone, computed once per
// particle, and operator()(own_i, j), d_ij from it. A Scale's operator()(i, sx, sy, gx, gy)
// writes <grad phi>_i from the sums.
template <class PairTerm, class Scale>
void gradient_sum(const Particles &p, const NeighborList &list, double re, KindMask kinds, const PairTerm &term,
                  const Scale &scale, double *gx, double *gy) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double own = term.own(i);
    double sx = 0.0, sy = 0.0;
    for_each_pressure_neighbor(p, list, re, kinds, i, [&](std::int32_t j, double rx, double ry, double r2, double w) {
      const double f = term(own, j) * w / r2;
      sx += f * rx;
      sy += f * ry;
    });
    scale(i, sx, sy, gx, gy);
  }
}

// d_ij = phi_j - phi_i: eq. 3 as written (plain), and the sum gc corrects.
struct DifferenceTerm {
  const double *phi;
  double own(std::size_t i) const { return phi[i]; }
  double operator()(double phi_i, std::int32_t j) const { return phi[j] - phi_i; }
};

// <grad phi>_i = (D0 / n0) s_i: eq. 3's coefficient.
struct Eq3Scale {
  double coef;
  void operator()(std::size_t i, double sx, double sy, double *gx, double *gy) const {
    gx[i] = coef * sx;
    gy[i] = coef * sy;
  }
};

}  // namespace mpsflume
