#include "mps/operators.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mps/gradient_sum.hpp"

namespace mpsflume {

MpsConstants make_mps_constants(const MpsParams &params) {
  MpsConstants c;
  c.d0 = params.d0;
  c.re_density = params.re_density * params.d0;
  c.re_laplacian = params.re_laplacian * params.d0;
  c.n0_density = lattice_constants(params.re_density, params.d0).n0;
  const LatticeConstants lap = lattice_constants(params.re_laplacian, params.d0);
  c.n0_laplacian = lap.n0;
  c.lambda = lap.lambda;
  c.hl_n0 = lap.hl_n0;
  c.hl_r2 = lap.hl_r2;
  c.gradient_kinds = params.dummy_pressure == DummyPressure::kWall ? kPressureAndDummyKinds : kPressureKinds;
  return c;
}

LaplacianScale laplacian_scale(const MpsConstants &c, LaplacianForm form) {
  if (form == LaplacianForm::kHigherOrder) return {c.hl_laplacian_coefficient(), c.hl_n0};
  return {c.laplacian_coefficient(), c.n0_laplacian};
}

void compute_number_density(const Particles &p, const NeighborList &list, double re, std::vector<double> &n) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double sum = 0.0;
    const double xi = p.x[i], yi = p.y[i];
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      sum += weight_r2(rx * rx + ry * ry, re);
    }
    n[i] = sum;
  }
}

namespace {

template <class PairWeight>
void laplacian_loop(const Particles &p, const NeighborList &list, const double *phi, PairWeight weight, double coef,
                    double *lap) {
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double sum = 0.0;
    const double xi = p.x[i], yi = p.y[i], fi = phi[i];
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      sum += (phi[j] - fi) * weight(rx * rx + ry * ry);
    }
    lap[i] = coef * sum;
  }
}

template <class PairWeight>
void laplacian_pair_loop(const Particles &p, const NeighborList &list, const double *phi, const double *psi,
                         PairWeight weight, double coef, double *lap_phi, double *lap_psi) {
  // A particle's squared distances are gathered first, a block at a time, and the block's
  // weights computed by a loop over contiguous arrays, which the compiler vectorises; the
  // sums then run in neighbour order as before. The blocks live on the stack.
  constexpr std::size_t kBlock = 64;
  double r2[kBlock], w[kBlock];
  const double *px = p.x.data(), *py = p.y.data();
  const std::int32_t *nbr = list.nbr.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double xi = px[i], yi = py[i], fi = phi[i], gi = psi[i];
    double sum_phi = 0.0, sum_psi = 0.0;
    for (std::int64_t m0 = list.offset[i]; m0 < list.offset[i + 1]; m0 += kBlock) {
      const auto len = std::min<std::size_t>(kBlock, static_cast<std::size_t>(list.offset[i + 1] - m0));
      for (std::size_t m = 0; m < len; ++m) {
        const std::int32_t j = nbr[m0 + m];
        const double rx = px[j] - xi, ry = py[j] - yi;
        r2[m] = rx * rx + ry * ry;
      }
      for (std::size_t m = 0; m < len; ++m) w[m] = weight(r2[m]);
      for (std::size_t m = 0; m < len; ++m) {
        const std::int32_t j = nbr[m0 + m];
        sum_phi += (phi[j] - fi) * w[m];
        sum_psi += (psi[j] - gi) * w[m];
      }
    }
    lap_phi[i] = coef * sum_phi;
    lap_psi[i] = coef * sum_psi;
  }
}

}  // namespace

void compute_laplacian_pair(const Particles &p, const NeighborList &list, const double *phi, const double *psi,
                            const MpsConstants &c, double *lap_phi, double *lap_psi, LaplacianForm form) {
  const double coef = laplacian_scale(c, form).coefficient;
  if (form == LaplacianForm::kHigherOrder)
    laplacian_pair_loop(p, list, phi, psi, HigherOrderLaplacianWeight{c.re_laplacian}, coef, lap_phi, lap_psi);
  else
    laplacian_pair_loop(p, list, phi, psi, StandardLaplacianWeight{c.re_laplacian}, coef, lap_phi, lap_psi);
}

void compute_laplacian(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                       double *lap, LaplacianForm form) {
  const double coef = laplacian_scale(c, form).coefficient;
  if (form == LaplacianForm::kHigherOrder)
    laplacian_loop(p, list, phi, HigherOrderLaplacianWeight{c.re_laplacian}, coef, lap);
  else
    laplacian_loop(p, list, phi, StandardLaplacianWeight{c.re_laplacian}, coef, lap);
}

namespace {

// d_ij = phi_j - phi_hat_i, phi_hat_i the local minimum: the `min` form.
struct LocalMinimumTerm {
  const Particles &p;
  const NeighborList &list;
  const double *phi;
  double re2;
  KindMask kinds;
  double own(std::size_t i) const { return local_minimum(p, list, phi, re2, kinds, i); }
  double operator()(double phi_hat_i, std::int32_t j) const { return phi[j] - phi_hat_i; }
};

// d_ij = phi_j + phi_i: the symmetric form.
struct SumTerm {
  const double *phi;
  double own(std::size_t i) const { return phi[i]; }
  double operator()(double phi_i, std::int32_t j) const { return phi[j] + phi_i; }
};

void local_minimum_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                            double *gx, double *gy) {
  const double re = c.re_density;
  gradient_sum(p, list, re, c.gradient_kinds, LocalMinimumTerm{p, list, phi, re * re, c.gradient_kinds},
               Eq3Scale{kDim / c.n0_density}, gx, gy);
}

void plain_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c, double *gx,
                    double *gy) {
  gradient_sum(p, list, c.re_density, c.gradient_kinds, DifferenceTerm{phi}, Eq3Scale{kDim / c.n0_density}, gx, gy);
}

void symmetric_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                        double *gx, double *gy) {
  gradient_sum(p, list, c.re_density, c.gradient_kinds, SumTerm{phi}, Eq3Scale{kDim / c.n0_density}, gx, gy);
}

}  // namespace

Eq3GradientFunction eq3_gradient_function(GradientForm form) {
  switch (form) {
    case GradientForm::kLocalMinimum:
      return local_minimum_gradient;
    case GradientForm::kSymmetric:
      return symmetric_gradient;
    case GradientForm::kPlain:
    case GradientForm::kCmps:
    case GradientForm::kCorrected:
      break;
  }
  return plain_gradient;
}

void compute_pressure_gradient(const Particles &p, const NeighborList &list, const double *phi, const MpsConstants &c,
                               GradientForm form, double *gx, double *gy) {
  eq3_gradient_function(form)(p, list, phi, c, gx, gy);
}

}  // namespace mpsflume

namespace mpsflume {

void compute_collisions(const Particles &p, const NeighborList &list, double distance, double restitution,
                        double *u_new, double *v_new) {
  const double d2 = distance * distance;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double ui = p.u[i], vi = p.v[i];
    if (is_fluid(p.kind[i])) {
      const double xi = p.x[i], yi = p.y[i];
      for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
        const std::int32_t j = list.nbr[k];
        const double rx = p.x[j] - xi, ry = p.y[j] - yi;
        const double r2 = rx * rx + ry * ry;
        if (r2 >= d2 || r2 <= 0.0) continue;
        const double r = std::sqrt(r2);
        // Approach speed along the line of centres, from the velocities before any
        // collision this step so the result does not depend on the visiting order.
        const double approach = ((p.u[i] - p.u[j]) * rx + (p.v[i] - p.v[j]) * ry) / r;
        if (approach <= 0.0) continue;
        const double impulse = 0.5 * (1.0 + restitution) * approach;
        ui -= impulse * rx / r;
        vi -= impulse * ry / r;
      }
    }
    u_new[i] = ui;
    v_new[i] = vi;
  }
}

}  // namespace mpsflume

namespace mpsflume {

void compute_divergence(const Particles &p, const NeighborList &list, const MpsConstants &c, double *div) {
  const double re = c.re_density;
  const double coef = kDim / c.n0_density;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double xi = p.x[i], yi = p.y[i], ui = p.u[i], vi = p.v[i];
    double sum = 0.0;
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      const double r2 = rx * rx + ry * ry;
      const double w = weight_r2(r2, re);
      if (w == 0.0) continue;
      sum += ((p.u[j] - ui) * rx + (p.v[j] - vi) * ry) * w / r2;
    }
    div[i] = coef * sum;
  }
}

}  // namespace mpsflume

namespace mpsflume {

void compute_number_density_rate(const Particles &p, const NeighborList &list, double re, double *rate) {
  const double re2 = re * re;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double xi = p.x[i], yi = p.y[i], ui = p.u[i], vi = p.v[i];
    double sum = 0.0;
    for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::int32_t j = list.nbr[k];
      const double rx = p.x[j] - xi, ry = p.y[j] - yi;
      const double r2 = rx * rx + ry * ry;
      if (r2 >= re2 || r2 <= 0.0) continue;
      // dw/dr dr/dt = (-re / r^2) (r_ij . u_ij) / r
      sum += ((p.u[j] - ui) * rx + (p.v[j] - vi) * ry) / (r2 * std::sqrt(r2));
    }
    rate[i] = -re * sum;
  }
}

}  // namespace mpsflume
